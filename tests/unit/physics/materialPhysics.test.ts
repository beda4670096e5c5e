import { describe, expect, it } from 'vitest';
import { FORWARD, NONE, floor, level, withSim } from './harness';
import { TICK_RATE } from '../../../src/core/constants';
import type { BallMaterialName } from '../../../src/game/levels/ballMaterialNames';

/** Material feel measured through the whole game simulation (Havok + our forces), not assumed. */
async function topSpeed(material: BallMaterialName): Promise<{ speed: number; drift: number }> {
  return withSim(level([floor(-10, 400)], { position: [0, 0.5, 0], material }), ({ tick }) => {
    tick(FORWARD, 11 * TICK_RATE);
    const before = Math.hypot(...tick(FORWARD).ball.velocity);
    const after = Math.hypot(...tick(FORWARD, TICK_RATE).ball.velocity);
    return { speed: after, drift: Math.abs(after - before) / after };
  });
}

/** Highest point of the ball's bottom after its first bounce, dropped with its bottom 4 m above the floor. */
async function reboundHeight(material: BallMaterialName): Promise<number> {
  return withSim(level([floor(-10, 10)], { position: [0, 4.5, 0], material }), ({ tick }) => {
    let bounced = false;
    let peak = 0;
    for (let i = 0; i < 4 * TICK_RATE; i++) {
      const s = tick(NONE);
      if (!bounced && s.ball.velocity[1] > 0.05) bounced = true;
      if (bounced && s.ball.velocity[1] < 0) break;
      if (bounced) peak = Math.max(peak, s.ball.position[1] - 0.5);
    }
    return peak;
  });
}

/** Seconds to fall 20 m from rest through open air. */
async function fallTime(material: BallMaterialName): Promise<number> {
  return withSim(level([floor(-2, 2)], { position: [50, 40, 0], material }, -100), ({ tick }) => {
    for (let i = 1; i < 20 * TICK_RATE; i++) if (tick(NONE).ball.position[1] <= 20) return i / TICK_RATE;
    return Infinity;
  });
}

describe('ball materials in the simulation', () => {
  it('top speed on flat ground: rock < wood < paper', async () => {
    const rock = await topSpeed('rock');
    const wood = await topSpeed('wood');
    const paper = await topSpeed('paper');
    // Terminal: after 11 s the speed changes by under 1% per second (rock's time constant 1/c = 2 s).
    for (const m of [rock, wood, paper]) expect(m.drift).toBeLessThan(0.01);
    expect(rock.speed).toBeLessThan(wood.speed * 0.9);
    expect(wood.speed).toBeLessThan(paper.speed * 0.95);
    // The table's comment quotes ≈ 5.7 / 8.3 / 10 m/s; keep them within ±15 %.
    expect(rock.speed).toBeGreaterThan(4.8);
    expect(paper.speed).toBeLessThan(11.5);
  });

  it('rubber rebounds higher than wood from the same 4 m drop, and never above it', async () => {
    const rubber = await reboundHeight('rubber');
    const wood = await reboundHeight('wood');
    // Restitution e returns a ball to e²·h without drag: rubber 0.9² = 0.81, wood 0.2² = 0.04. Linear
    // damping over ~1.4 s of flight takes a good part of that (measured: rubber ≈ 0.47·h, wood ≈ 0.02·h).
    expect(rubber).toBeGreaterThan(10 * wood);
    expect(rubber).toBeGreaterThan(0.35 * 4);
    expect(rubber).toBeLessThan(4);
    expect(wood).toBeLessThan(0.1 * 4);
  });

  it('paper falls slower than wood from the same height', async () => {
    const paper = await fallTime('paper');
    const wood = await fallTime('wood');
    const freeFall = Math.sqrt((2 * 20) / 9.81); // 2.02 s: drag can only make a fall slower
    expect(wood).toBeGreaterThanOrEqual(freeFall - 1 / TICK_RATE);
    expect(paper).toBeGreaterThan(wood * 1.2);
  });
});
