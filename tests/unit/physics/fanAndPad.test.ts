import { describe, expect, it } from 'vitest';
import { NONE, floor, level, withSim } from './harness';
import { TICK_RATE, GRAVITY, AIR_DENSITY } from '../../../src/core/constants';
import { BALL_MATERIALS, ballMass } from '../../../src/game/rules/materials';
import { SPHERE_DRAG_COEFFICIENT } from '../../../src/game/rules/airFlow';
import type { BallMaterialName } from '../../../src/game/levels/ballMaterialNames';

/**
 * Fans and bounce pads through the whole game simulation (Havok + our forces), on the elements as a
 * level file gives them.
 */
const AIR_SPEED = 60;
const COLUMN = 6;
/** An upward fan whose housing is the floor: its grille at y = 0, the ball resting on it. */
const upFan = {
  type: 'fan',
  position: [0, 0, 0],
  direction: 'up',
  width: 3,
  length: COLUMN,
  airSpeed: AIR_SPEED,
};
/** ½·ρ·C_d·πr²: the drag force per (m/s)² on a ball of radius 0.5 m. */
const DRAG_PER_SPEED2 = 0.5 * AIR_DENSITY * SPHERE_DRAG_COEFFICIENT * Math.PI * 0.25;

async function onUpFan(material: BallMaterialName): Promise<{ rise: number; drift: number; hover: number }> {
  return withSim(level([upFan], { position: [0, 0.5, 0], material }), ({ tick }) => {
    let rise = 0;
    let drift = 0;
    let hoverSum = 0;
    const seconds = 6;
    for (let i = 0; i < seconds * TICK_RATE; i++) {
      const p = tick(NONE).ball.position;
      rise = Math.max(rise, p[1] - 0.5);
      drift = Math.max(drift, Math.hypot(p[0], p[1] - 0.5, p[2]));
      // The last second: where it hovers (or rests).
      if (i >= (seconds - 1) * TICK_RATE) hoverSum += p[1];
    }
    return { rise, drift, hover: hoverSum / TICK_RATE };
  });
}

/** The horizontal acceleration (m/s²) a '+z' fan gives a ball resting on the floor in front of its grille, over the first 0.1 s. */
async function sideFanAcceleration(material: BallMaterialName): Promise<number> {
  const sideFan = { ...upFan, position: [0, 1.5, -0.5], direction: '+z' };
  return withSim(level([floor(-5, 20), sideFan], { position: [0, 0.5, 0.2], material }), ({ tick }) => {
    tick(NONE, 2); // settle the contact
    const v0 = tick(NONE).ball.velocity[2];
    const ticks = 12;
    const v1 = tick(NONE, ticks).ball.velocity[2];
    return (v1 - v0) / (ticks / TICK_RATE);
  });
}

describe('fan: air drag ½·ρ·C_d·A·u², so the push per kilogram follows 1/m', () => {
  it('lifts paper to where lift equals weight, and leaves rock (and wood) on the grille', async () => {
    const paper = await onUpFan('paper');
    const wood = await onUpFan('wood');
    const rock = await onUpFan('rock');
    // Paper hovers where ½ρC_dA·u₀²·(1 − s/L) = m·g (the column's linear pressure profile).
    const m = ballMass(BALL_MATERIALS.paper);
    const hoverS = COLUMN * (1 - (m * GRAVITY) / (DRAG_PER_SPEED2 * AIR_SPEED ** 2));
    console.log(
      `up fan ${AIR_SPEED} m/s: paper rose ${paper.rise.toFixed(2)} m, hovers at ${paper.hover.toFixed(2)} m (predicted ${hoverS.toFixed(2)}); wood moved ${wood.drift.toExponential(1)} m, rock ${rock.drift.toExponential(1)} m`,
    );
    expect(paper.rise).toBeGreaterThan(1);
    // Within 10% of the column: the hover is stable, but paper's damping lets it bob a little.
    expect(Math.abs(paper.hover - hoverS)).toBeLessThan(0.1 * COLUMN);
    // Rock feels F/m = 0.6 m/s² upward against 9.81 down: it stays on the grille (Havok's resting jitter is sub-mm).
    expect(rock.drift).toBeLessThan(0.01);
    expect(wood.drift).toBeLessThan(0.01);
  });

  it('pushes a rolling ball sideways at 5/7·F/m: paper 7× as hard as wood, rock barely', async () => {
    const a: Partial<Record<BallMaterialName, number>> = {};
    for (const material of ['paper', 'wood', 'rock'] as const)
      a[material] = await sideFanAcceleration(material);
    // The ball's centre is 0.7 m in front of the grille: u² = u₀²·(1 − 0.7/6).
    const force = DRAG_PER_SPEED2 * AIR_SPEED ** 2 * (1 - 0.7 / COLUMN);
    const expected = (name: BallMaterialName) => ((5 / 7) * force) / ballMass(BALL_MATERIALS[name]);
    console.log(
      (['paper', 'wood', 'rock'] as const)
        .map((n) => `${n} ${a[n]!.toFixed(3)} m/s² (rolling 5/7·F/m: ${expected(n).toFixed(3)})`)
        .join(', '),
    );
    for (const name of ['paper', 'wood'] as const) {
      // Havok's damping (c·v, with v up to 1 m/s by 0.1 s) and the falling relative air speed take
      // 10–15% off (measured paper 0.86, wood 0.86 of the formula).
      expect(a[name]!, name).toBeGreaterThan(0.75 * expected(name));
      expect(a[name]!, name).toBeLessThan(1.1 * expected(name));
    }
    // Rock gets 0.38 m/s² at most (Havok's contact holds it back further at first: 0.16 measured).
    expect(a.rock!).toBeLessThan(1.1 * expected('rock'));
    expect(a.paper!).toBeGreaterThan(20 * a.rock!);
  });
});

const PAD_SPEED = 3;
const DROP = 3;

/** The ball dropped with its bottom DROP m above a pad's plate (or the floor): speed leaving it and apex of its first rebound (bottom above the plate). */
async function bounce(
  material: BallMaterialName,
  onPad: boolean,
): Promise<{ apex: number; out: number; impact: number }> {
  const pad = {
    type: 'bouncePad',
    position: [0, -0.2, 0],
    size: [4, 0.4, 4],
    launchSpeed: PAD_SPEED,
    maxSpeed: 25,
  };
  const ground = onPad ? [pad] : [floor(-2, 2, 4)];
  return withSim(level(ground, { position: [0, DROP + 0.5, 0], material }, -20), ({ tick }) => {
    let impact = 0;
    let out = 0;
    let apex = 0;
    let previous = 0;
    for (let i = 0; i < 8 * TICK_RATE; i++) {
      const s = tick(NONE);
      const vy = s.ball.velocity[1];
      if (out === 0 && vy > 0.05) {
        out = vy;
        impact = -previous;
      }
      if (out > 0 && vy < 0) break;
      if (out > 0) apex = Math.max(apex, s.ball.position[1] - 0.5);
      previous = vy;
    }
    return { apex, out, impact };
  });
}

describe('bounce pad: a plate snapping up at V, Newton restitution in its frame', () => {
  it('sends rubber higher than wood, and both far higher than the same floor without the pad', async () => {
    const rubber = await bounce('rubber', true);
    const wood = await bounce('wood', true);
    const rubberFloor = await bounce('rubber', false);
    const woodFloor = await bounce('wood', false);
    console.log(
      `pad: rubber leaves at ${rubber.out.toFixed(2)} m/s (hit at ${rubber.impact.toFixed(2)}), apex ${rubber.apex.toFixed(2)} m; wood ${wood.out.toFixed(2)} m/s, apex ${wood.apex.toFixed(2)} m; floor: rubber apex ${rubberFloor.apex.toFixed(2)} m, wood ${woodFloor.apex.toFixed(2)} m`,
    );
    // v_out = e·v_in + (1 + e)·V, within 3% (Havok's first step after the launch adds g·dt = 0.08 m/s down).
    for (const [run, name] of [
      [rubber, 'rubber'],
      [wood, 'wood'],
    ] as const) {
      const e = BALL_MATERIALS[name].restitution;
      expect(Math.abs(run.out - (e * run.impact + (1 + e) * PAD_SPEED)) / run.out, name).toBeLessThan(0.03);
    }
    // Rubber: 0.9·7.6 + 1.9·3 ≈ 12.6 m/s against wood's 0.2·7.6 + 1.2·3 ≈ 5.1 m/s: apex ∝ v², ~6×.
    expect(rubber.apex).toBeGreaterThan(3 * wood.apex);
    // The pad matters: a plain floor returns rubber 0.9·v_in and wood 0.2·v_in.
    expect(rubber.apex).toBeGreaterThan(2 * rubberFloor.apex);
    expect(wood.apex).toBeGreaterThan(5 * woodFloor.apex);
    // A ball never climbs past its free-flight apex v²/2g (damping only takes height away).
    expect(rubber.apex).toBeLessThan(rubber.out ** 2 / (2 * GRAVITY));
  });
});
