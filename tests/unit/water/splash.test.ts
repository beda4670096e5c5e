import { describe, expect, it } from 'vitest';
import { BALL_MATERIALS } from '../../../src/game/rules/materials';
import { createHeadlessSimulation } from '../../../src/game/simulation/headless';
import { COUPLING_LAG_TICKS, CpuFluidPool, POOL_RELAX_SECONDS } from '../../../src/game/water/fluidPool';
import { loadHavokNode } from '../../../src/physics/havokNode';
import { waterLevel } from '../fluid/tanks';
import { NONE, POOL_SURFACE, capFraction, poolLevel } from './pools';
import { TICK_RATE, WATER_DENSITY } from '../../../src/core/constants';

/**
 * Dropped (issue 17): the wood ball of the energy test (coupling.test.ts: 2 × 2 × 1 m, d = 0.125 m,
 * CPU fluid, the game's coupling) dropped with its bottom 1.5 m above the water instead of set down.
 * It lands at √(2·g·1.5) = 5.4 m/s. It must make a splash: spray born (fluid/diffuse), and a crown,
 * water thrown up around the ball. Then it must settle as a set-down ball does, within 6 s.
 */
const R = BALL_MATERIALS.wood.radius;
const SPACING = 0.125;
const DROP = 1.5;

describe('a wood ball dropped from 1.5 m splashes, then floats at rest (CPU fluid, the game coupling)', () => {
  it('spray is born and a crown rises around it; within 6 s it rests at its Archimedes depth', async () => {
    const { sim, dispose } = await createHeadlessSimulation(
      poolLevel('wood', 30, { spacing: SPACING }),
      await loadHavokNode(),
      {},
      {
        water: (pool) => Promise.resolve(new CpuFluidPool(pool, COUPLING_LAG_TICKS, true, { diffuse: true })),
      },
    );
    try {
      const pool = sim.fluidPools[0] as CpuFluidPool;
      const { solver } = pool;
      // The highest water in the ring where the crown will rise (the ball centred at x = z = 0).
      const ringTop = (x: number, z: number): number => {
        let top = -Infinity;
        for (let i = 0; i < solver.count; i++) {
          const r = Math.hypot(solver.positions[4 * i] - x, solver.positions[4 * i + 2] - z);
          if (r > R && r < R + 0.5) top = Math.max(top, solver.positions[4 * i + 1] - POOL_SURFACE);
        }
        return top;
      };
      let still = -Infinity;
      for (let t = 0; t < (POOL_RELAX_SECONDS + 0.1) * TICK_RATE; t++) {
        sim.placeBall([0, 30, 0]);
        sim.tick(NONE);
        if (t >= 1.1 * TICK_RATE) still = Math.max(still, ringTop(0, 0));
      }
      const before = pool.diffuseCounts()!;
      sim.placeBall([0, POOL_SURFACE + R + DROP, 0]);
      let spray = 0;
      let crown = -Infinity;
      const speeds2: number[] = [];
      let last = sim.snapshot().ball.position;
      let submerged = 0;
      for (let t = 1; t <= 7 * TICK_RATE; t++) {
        sim.tick(NONE);
        const ball = sim.snapshot().ball.position;
        speeds2.push(ball.reduce((sum, x, a) => sum + ((x - last[a]) * TICK_RATE) ** 2, 0));
        last = ball;
        if (t <= TICK_RATE) {
          spray = Math.max(spray, pool.diffuseCounts()!.spray);
          // The crown: the highest water in a ring just outside the ball (not the ball's own wake).
          crown = Math.max(crown, ringTop(ball[0], ball[2]));
        }
        if (t > 6 * TICK_RATE && t % 12 === 0) {
          const level = waterLevel(solver, SPACING, (x, z) => Math.hypot(x - ball[0], z - ball[2]) > R + 0.3);
          submerged += capFraction(R, level - (ball[1] - R)) / 10;
        }
      }
      // Settled: the last quarter second in which the ball moved at 0.02 m/s rms or more ends by 6 s.
      const window = TICK_RATE / 4;
      let moving = 0;
      for (let t = window; t <= speeds2.length; t++) {
        const rms = Math.sqrt(speeds2.slice(t - window, t).reduce((a, b) => a + b, 0) / window);
        if (rms >= 0.02) moving = t / TICK_RATE;
      }
      const ratio = BALL_MATERIALS.wood.density / WATER_DENSITY;
      console.log(
        `dropped ${DROP} m: spray at most ${spray} (none before: ${before.spray}), ${pool.diffuseCounts()!.spawned - before.spawned} diffuse born; crown ${crown.toFixed(2)} m above the water (still water: ${still.toFixed(2)} m); moving until ${moving.toFixed(2)} s; submerged ${submerged.toFixed(3)} (Archimedes ${ratio})`,
      );
      // Still water made none; the splash makes thousands, spray among them (a live spray count:
      // most of the splash's diffuse particles are born inside its sheet, where they are foam).
      expect(before.spawned).toBe(0);
      expect(pool.diffuseCounts()!.spawned - before.spawned).toBeGreaterThan(1000);
      expect(spray).toBeGreaterThan(0);
      // A crown: water 0.2 m (1.6 spacings) above the highest the same ring held in the still pool.
      expect(crown - still).toBeGreaterThan(0.2);
      expect(moving).toBeLessThan(6);
      expect(Math.abs(submerged - ratio) / ratio).toBeLessThan(0.05);
    } finally {
      dispose();
    }
  });
});
