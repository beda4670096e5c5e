import { describe, expect, it } from 'vitest';
import { kineticEnergy } from '../../../src/fluid/diagnostics';
import { BALL_MATERIALS } from '../../../src/game/rules/materials';
import { createHeadlessSimulation } from '../../../src/game/simulation/headless';
import { POOL_RELAX_SECONDS } from '../../../src/game/water/fluidPool';
import { GpuFluidPool } from '../../../src/game/water/gpuFluidPool';
import { loadHavokNode } from '../../../src/physics/havokNode';
import { TICK_RATE } from '../../../src/core/constants';
import { testGpu } from '../fluid/gpu/gpuContext';
import { NONE, POOL_SURFACE, poolLevel } from './pools';

const R = BALL_MATERIALS.wood.radius;

/**
 * The energy test of coupling.test.ts (2 × 2 × 1 m, d = 0.125 m) on the GPU pool the page runs,
 * here on Dawn with SwiftShader in Node (the page's pool on Babylon's device is the same class;
 * in the browser this took 8 minutes of SwiftShader and the page). Spray, foam and bubbles are
 * off: they do not act on the water, and would only cost SwiftShader time.
 */
describe('GPU coupling energy (Dawn, SwiftShader)', () => {
  it('a GPU pool at rest falls asleep and submits nothing; a wood ball set down wakes it, and water and ball come to rest, the ball afloat', async () => {
    const gpu = await testGpu();
    const { sim, dispose } = await createHeadlessSimulation(
      poolLevel('wood', 30, { spacing: 0.125 }),
      await loadHavokNode(),
      {},
      { water: (pool) => GpuFluidPool.create(gpu, pool, undefined, { diffuse: false }) },
    );
    const step = async (ticks: number, hold?: [number, number, number]) => {
      for (let t = 0; t < ticks; t++) {
        await sim.awaitWaterForces();
        if (hold) sim.placeBall(hold);
        sim.tick(NONE);
      }
      await sim.awaitWaterForces();
      return sim.snapshot();
    };
    try {
      const pool = sim.fluidPools[0];
      if (!(pool instanceof GpuFluidPool)) throw new Error('the pool did not start on the GPU');
      // The ball held far above while the pool relaxes; the still pool then falls asleep (PoolSleep
      // on the GPU: its energy from velocity read-backs) and submits nothing while it sleeps.
      await step(POOL_RELAX_SECONDS * TICK_RATE, [0, 30, 0]);
      const limit = 3 * TICK_RATE;
      let t = 0;
      while (!pool.info().sleeping && t < limit) {
        await step(1, [0, 30, 0]);
        t++;
      }
      console.log(`GPU pool asleep ${(t / TICK_RATE).toFixed(2)} s after its relaxation`);
      expect(pool.info().sleeping, `still awake ${limit} ticks after relaxing`).toBe(true);
      const before = await pool.solver.readState();
      const clock = pool.solver.time;
      await step(30, [0, 30, 0]);
      const after = await pool.solver.readState();
      expect(pool.info()).toMatchObject({ sleeping: true, subSteps: 0 });
      expect(after.positions).toEqual(before.positions);
      expect(pool.solver.time - clock).toBeCloseTo(30 / TICK_RATE, 6);
      // Set down 5 cm above the water: the pool wakes the same tick, and the ball floats as below.
      sim.placeBall([0, POOL_SURFACE + R + 0.05, 0]);
      await step(1);
      expect(pool.info().sleeping).toBe(false);
      expect(pool.info().subSteps).toBeGreaterThan(0);
      // Every quarter second: the water's energy per kg and the ball's speed; means per second.
      const energy: number[] = [];
      const speeds: number[] = [];
      let last = sim.snapshot().ball.position;
      for (let second = 0; second < 3; second++) {
        let e = 0;
        let v2 = 0;
        for (let quarter = 0; quarter < 4; quarter++) {
          const before = (await step(29)).ball.position;
          const now = (await step(1)).ball.position;
          v2 += now.reduce((sum, x, a) => sum + ((x - before[a]) * TICK_RATE) ** 2, 0) / 4;
          const fluid = await pool.solver.readState();
          e += kineticEnergy(fluid, 1) / fluid.count / 4;
          last = now;
        }
        energy.push(e);
        speeds.push(Math.sqrt(v2));
      }
      console.log(
        `GPU set-down: water energy per second ${energy.map((e) => e.toExponential(1)).join(' ')} J/kg; ball speed ${speeds.map((v) => v.toExponential(1)).join(' ')} m/s; at y = ${last[1].toFixed(3)}; ${JSON.stringify(pool.info())}`,
      );
      expect(pool.info().heldTicks).toBe(0);
      // It decays, second by second, water and ball. By the third second it holds a tenth of the
      // 2.4e-2–5.0e-2 J/kg, rising, that the plain two-tick lag kept in this pool on the GPU
      // (docs/water-coupling.md); the CPU path had 1.8e-3 J/kg at 3 s.
      expect(energy[1]).toBeLessThan(energy[0]);
      expect(energy[2]).toBeLessThan(energy[1]);
      expect(energy[2]).toBeLessThan(3e-3);
      expect(speeds[2]).toBeLessThan(speeds[1]);
      // Afloat, not sunk: the centre within a radius of the surface.
      expect(Math.abs(last[1] - POOL_SURFACE)).toBeLessThan(R);
    } finally {
      dispose();
    }
  }, 900_000);
});
