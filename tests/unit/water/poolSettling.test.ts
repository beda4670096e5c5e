import { describe, expect, it } from 'vitest';
import { kineticEnergy } from '../../../src/fluid/diagnostics';
import { POOL_RELAX_SECONDS, type CpuFluidPool } from '../../../src/game/water/fluidPool';
import { levelWith, withFluidSim } from './pools';
import { TICK_RATE } from '../../../src/core/constants';

/**
 * A pool settles at its start while nobody is near (GameSimulation, CPU fluid): seeded, it rang;
 * settled, it is at rest by the time the ball arrives, and the ball never meets damped water.
 */
describe('a new pool settles while no body is within its reach', () => {
  const pool = (ballAt: [number, number, number], extra: unknown[] = []) =>
    levelWith(
      [
        ...extra,
        { type: 'box', position: [0, -1.75, 0], size: [3.5, 0.5, 2.5] },
        // 2.5 × 0.85 × 1.5 m at d = 0.1: not whole spacings (the fitted lattice fills it).
        { type: 'water', position: [0, -1.075, 0], size: [2.55, 0.85, 1.45], spacing: 0.1 },
        { type: 'box', position: [0, -0.5, 8], size: [2, 1, 2] }, // dry land, far away
      ],
      { position: ballAt, material: 'wood' },
    );

  const kineticPerKg = (p: CpuFluidPool) => kineticEnergy(p.solver, 1) / p.solver.count;

  it('with the ball away, the pool is at rest after settling and runs undamped from then on', async () => {
    await withFluidSim(pool([0, 0.5, 8]), ({ sim, tick }) => {
      const p = sim.fluidPools[0] as CpuFluidPool;
      tick();
      const seeded = kineticPerKg(p);
      let peak = 0;
      for (let t = 1; t < POOL_RELAX_SECONDS * TICK_RATE; t++) {
        tick();
        peak = Math.max(peak, kineticPerKg(p));
      }
      expect(p.solver.relaxation).not.toBeNull();
      tick();
      expect(p.solver.relaxation).toBeNull();
      let after = 0;
      for (let t = 0; t < TICK_RATE / 2; t++) {
        tick();
        after = Math.max(after, kineticPerKg(p));
      }
      console.log(
        `pool settling: kinetic energy ${seeded.toExponential(1)} J/kg after one tick, peak ${peak.toExponential(1)} while settling, at most ${after.toExponential(1)} in the 0.5 s after`,
      );
      // Left to itself (no settling) this pool still held 2.6e-2 J/kg then, 84% of its seeding
      // transient (and a pool of whole spacings grew from 3.8e-3 to 1.4e-2); settled, 2.5e-3.
      expect(after).toBeLessThan(0.25 * seeded);
    });
  }, 120_000);

  it('a box floating in it from the start settles with it: the pool and the box are at rest when the ball arrives', async () => {
    // 500 kg/m³, half its height under the surface (y = −0.65).
    const raft = { type: 'pushBox', id: 'raft', position: [0, -0.65, 0], size: [0.8, 0.3, 0.8], mass: 96 };
    await withFluidSim(pool([0, 0.5, 8], [raft]), ({ sim, tick }) => {
      const p = sim.fluidPools[0] as CpuFluidPool;
      tick();
      expect(sim.fluidPools[0].relaxingResidents).toEqual([1]);
      const seeded = kineticPerKg(p);
      for (let t = 1; t < POOL_RELAX_SECONDS * TICK_RATE; t++) tick();
      expect(p.solver.relaxation).not.toBeNull();
      tick();
      expect(p.solver.relaxation).toBeNull();
      expect(sim.fluidPools[0].relaxingResidents).toEqual([]);
      let after = 0;
      let boxSpeed = 0;
      for (let t = 0; t < TICK_RATE / 2; t++) {
        tick();
        after = Math.max(after, kineticPerKg(p));
        boxSpeed = Math.max(boxSpeed, Math.hypot(...sim.floatingBodyStates()[0].velocity));
      }
      console.log(
        `pool settling with a resident box: ${seeded.toExponential(1)} J/kg after one tick, at most ${after.toExponential(1)} in the 0.5 s after; the box at most ${boxSpeed.toFixed(3)} m/s`,
      );
      // Settled: 2.3e-3 J/kg and 0.065 m/s (the lagged coupling's bobbing). With the box left out of
      // the settling the pool kept on ringing: 1.2e-2 J/kg, and the box reached 0.31 m/s.
      expect(after).toBeLessThan(5e-3); // rms 0.1 m/s
      expect(boxSpeed).toBeLessThan(0.15);
    });
  }, 120_000);

  it('a ball dropped in at the start meets undamped water: the pool does not settle', async () => {
    await withFluidSim(pool([0, 0.2, 0]), ({ sim, tick }) => {
      tick();
      expect((sim.fluidPools[0] as CpuFluidPool).solver.relaxation).toBeNull();
    });
  }, 120_000);
});
