import { describe, expect, it } from 'vitest';
import { DISSOLVE_TICKS } from '../../../src/game/rules/gameRules';
import { FORWARD, NONE, floor, level, withSim } from './harness';
import { TICK_RATE } from '../../../src/core/constants';

/** The rules as the player meets them: Havok moves the ball, the rules react, the simulation applies. */
describe('GameSimulation rules with physics', () => {
  it('rolling off the edge costs a life and respawns at the checkpoint with its material', async () => {
    const data = level(
      [
        floor(-2, 12, 4),
        { type: 'switcher', position: [0, 0.5, 3], material: 'rock' },
        { type: 'checkpoint', id: 'cp-1', position: [0, 0.5, 6] },
      ],
      { position: [0, 0.5, 0] },
    );
    await withSim(data, ({ tick, events }) => {
      let s = tick(FORWARD);
      for (let i = 0; i < 20 * TICK_RATE && !events.some((e) => e.type === 'lifeLost'); i++)
        s = tick(FORWARD);
      expect(events.map((e) => e.type)).toEqual(['materialChanged', 'checkpoint', 'lifeLost', 'respawn']);
      expect(events[2]).toMatchObject({ cause: 'fall', livesLeft: 2 });
      expect(s.lives).toBe(2);
      expect(s.activeCheckpoint).toBe('cp-1');
      expect(s.ball.material).toBe('rock');
      // Respawned exactly at the checkpoint, at rest (within one step of gravity: g/120² ≈ 0.7 mm).
      expect(s.ball.position[2]).toBeCloseTo(6, 6);
      expect(Math.abs(s.ball.position[1] - 0.5)).toBeLessThan(2e-3);
      expect(Math.hypot(...s.ball.velocity)).toBeLessThan(0.1);
    });
  });

  it('paper rolling into water fades out for a second, then loses a life', async () => {
    const data = level([floor(-2, 4, 4), { type: 'water', position: [0, -1.1, 8], size: [4, 2, 8] }], {
      position: [0, 0.5, 0],
      material: 'paper',
    });
    await withSim(data, ({ tick, events }) => {
      let s = tick(FORWARD);
      for (let i = 0; i < 5 * TICK_RATE && s.status === 'playing'; i++) s = tick(FORWARD);
      expect(s.status).toBe('dying');
      const start = events.find((e) => e.type === 'dissolving')!.tick;
      s = tick(NONE, DISSOLVE_TICKS / 2);
      expect(s.ball.opacity).toBeCloseTo(0.5, 1);
      // Bounded: the dissolve takes DISSOLVE_TICKS; twice that is a hang, not a slow death.
      for (let i = 0; s.status === 'dying'; i++) {
        if (i === 2 * DISSOLVE_TICKS) throw new Error(`still dying ${i} ticks after half the dissolve`);
        s = tick(NONE);
      }
      const lost = events.find((e) => e.type === 'lifeLost')!;
      expect(lost).toMatchObject({ cause: 'water', livesLeft: 2 });
      expect((lost.tick - start) / TICK_RATE).toBeCloseTo(1, 1);
      expect(s.ball.position).toEqual([0, 0.5, 0]);
      expect(s.ball.opacity).toBe(1);
    });
  });

  it('wood floats at its density ratio; rock sinks and is lost', async () => {
    const pool = { type: 'water', position: [0, -2, 0], size: [10, 4, 10] }; // surface at y = 0
    const wood = level([pool], { position: [0, 1, 0], material: 'wood' }, -10);
    await withSim(wood, ({ tick, events }) => {
      const s = tick(NONE, 8 * TICK_RATE);
      expect(events).toEqual([]);
      // Submerged depth h of a 0.5 m ball holding 70 % of its volume is 0.64 m: centre at y = 0.5 - 0.64 ≈ -0.14.
      expect(s.ball.position[1]).toBeGreaterThan(-0.2);
      expect(s.ball.position[1]).toBeLessThan(-0.08);
    });
    const rock = level([pool], { position: [0, 1, 0], material: 'rock' }, -10);
    await withSim(rock, ({ tick, events }) => {
      tick(NONE, 8 * TICK_RATE);
      expect(events[0]).toMatchObject({ type: 'lifeLost', cause: 'fall' });
    });
  });

  it('a geyser lifts the ball above its column height', async () => {
    const data = level(
      [floor(-3, 3), { type: 'geyser', position: [0, 0, 0], radius: 1.5, height: 5, acceleration: 18 }],
      { position: [0, 0.5, 0] },
    );
    await withSim(data, ({ tick }) => {
      let top = 0;
      for (let i = 0; i < 4 * TICK_RATE; i++) top = Math.max(top, tick(NONE).ball.position[1]);
      expect(top).toBeGreaterThan(5);
      expect(top).toBeLessThan(12);
    });
  });

  it('the view turns in quarter turns and the push follows it', async () => {
    await withSim(level([floor(-20, 20, 40)], { position: [0, 0.5, 0] }), ({ tick }) => {
      tick({ ...NONE, rotateView: 1 });
      const s = tick(FORWARD, TICK_RATE);
      expect(s.viewHeading).toBe(1);
      expect(s.ball.velocity[0]).toBeGreaterThan(2); // forward is now +x
      expect(Math.abs(s.ball.velocity[2])).toBeLessThan(0.05);
      expect(tick({ ...NONE, rotateView: -1 }).viewHeading).toBe(0);
      expect(tick({ ...NONE, rotateView: -1 }).viewHeading).toBe(3);
    });
  });

  it('a rock ball breaks a plank bridge; a wood ball crosses it', async () => {
    const bridge = {
      type: 'bridge',
      id: 'b',
      from: [0, 0, 4],
      to: [0, 0, 14],
      width: 2,
      planks: 8,
      maxLoad: 800,
    };
    const run = (material: 'wood' | 'rock') =>
      withSim(
        level([floor(-2, 4, 4), bridge, floor(14, 30, 4)], { position: [0, 0.5, 0], material }),
        ({ tick, events }) => {
          const s = tick(FORWARD, 5 * TICK_RATE);
          return { s, types: events.map((e) => e.type) };
        },
      );
    const wood = await run('wood');
    expect(wood.types).toEqual([]);
    expect(wood.s.ball.position[2]).toBeGreaterThan(14);
    const rock = await run('rock');
    expect(rock.types.slice(0, 2)).toEqual(['bridgeCollapsed', 'lifeLost']);
  });
  it('a heavy crate pushed onto a plate opens its gate: rock can push it, wood cannot', async () => {
    const elements = [
      floor(-2, 30, 4),
      { type: 'pushBox', id: 'crate', position: [0, 0.5, 3], size: [1.6, 1, 1], mass: 300, friction: 0.6 },
      {
        type: 'gate',
        id: 'gate',
        position: [0, 1, 14],
        size: [4, 2, 0.5],
        trigger: { position: [0, 0.5, 7], size: [4, 1, 2], by: 'block', blockId: 'crate' },
      },
    ];
    // Rock pushes harder (4300 N against wood's 3000 N). Havok resists more than μ·m·g = 1770 N (the ball
    // rubs on the crate's face as it tries to roll): measured over 8 s, wood moves this crate 0.9 m, rock 7 m,
    // so only rock gets it onto the plate 3–5 m ahead.
    const run = (material: 'wood' | 'rock') =>
      withSim(level(elements, { position: [0, 0.5, 1], material }), ({ tick, events }) => {
        tick(FORWARD, 8 * TICK_RATE);
        return events.map((e) => e.type);
      });
    expect(await run('wood')).not.toContain('gateOpened');
    expect(await run('rock')).toContain('gateOpened');
  });

  it('a moving platform drags a resting ball along at most 2/7 of its own travel', async () => {
    const elements = [
      // 12 m long, so the lagging ball stays on it.
      {
        type: 'movingPlatform',
        id: 'p',
        from: [0, -0.25, 3],
        to: [0, -0.25, 9],
        size: [4, 0.5, 12],
        period: 6,
      },
    ];
    await withSim(level(elements, { position: [0, 0.5, 3] }), ({ sim, tick }) => {
      const platform = sim.levelRoot.getChildMeshes().find((m) => m.name === 'p')!;
      const s = tick(NONE, TICK_RATE * 1.5); // a quarter period: the platform is halfway, 3 m on
      expect(platform.position.z).toBeCloseTo(6, 1);
      // A rolling solid sphere on a surface accelerating at a moves at 2/7·a (friction also spins it up);
      // damping only lowers that, so the ball lags behind the platform's centre.
      const moved = s.ball.position[2] - 3;
      expect(moved).toBeGreaterThan(0.1 * 3);
      expect(moved).toBeLessThan((2 / 7) * 3 * 1.05);
      expect(s.ball.position[1]).toBeGreaterThan(0.45); // still on top
    });
  });
});
