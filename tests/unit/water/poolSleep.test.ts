import { describe, expect, it } from 'vitest';
import { TICK_RATE } from '../../../src/core/constants';
import { kineticEnergy } from '../../../src/fluid/diagnostics';
import {
  POOL_RELAX_SECONDS,
  PoolSleep,
  SLEEP_AFTER_TICKS,
  SLEEP_KINETIC_ENERGY,
  type CpuFluidPool,
} from '../../../src/game/water/fluidPool';
import { levelWith, withFluidSim } from './pools';

describe('PoolSleep', () => {
  it('sleeps after SLEEP_AFTER_TICKS quiet ticks of still water, and wakes the tick anything stirs', () => {
    const sleep = new PoolSleep();
    for (let t = 1; t < SLEEP_AFTER_TICKS; t++)
      expect(sleep.update(true, () => 0.5 * SLEEP_KINETIC_ENERGY)).toBe(false);
    expect(sleep.update(true, () => 0.5 * SLEEP_KINETIC_ENERGY)).toBe(true);
    // Asleep, the water does not move: the energy it fell asleep with is no reason to wake.
    expect(sleep.update(true, () => 2 * SLEEP_KINETIC_ENERGY)).toBe(true);
    expect(sleep.update(false, () => 0)).toBe(false);
    // Moving water restarts the count.
    for (let t = 0; t < SLEEP_AFTER_TICKS - 1; t++) sleep.update(true, () => 0);
    expect(sleep.update(true, () => 2 * SLEEP_KINETIC_ENERGY)).toBe(false);
    expect(sleep.update(true, () => 0)).toBe(false);
  });
});

describe('a pool at rest with nobody near sleeps (GameSimulation, CPU fluid)', () => {
  const level = levelWith(
    [
      { type: 'box', position: [0, -1.75, 0], size: [3.5, 0.5, 2.5] },
      { type: 'water', position: [0, -1.075, 0], size: [2.55, 0.85, 1.45], spacing: 0.1 },
      { type: 'box', position: [0, -0.5, 8], size: [2, 1, 2] }, // dry land, far away
    ],
    { position: [0, 0.5, 8], material: 'wood' },
  );

  it('falls asleep once relaxed, holds its state exactly, and wakes the tick the ball comes near', async () => {
    await withFluidSim(level, ({ sim, tick }) => {
      const pool = sim.fluidPools[0] as CpuFluidPool;
      const s = pool.solver;
      const limit = (POOL_RELAX_SECONDS + 3) * TICK_RATE;
      let t = 0;
      while (!pool.info().sleeping && t < limit) {
        tick();
        t++;
      }
      const kinetic = kineticEnergy(s, 1) / s.count;
      console.log(`pool asleep after ${(t / TICK_RATE).toFixed(2)} s at ${kinetic.toExponential(1)} J/kg`);
      expect(pool.info().sleeping, `still awake after ${limit} ticks`).toBe(true);
      expect(t).toBeGreaterThan(POOL_RELAX_SECONDS * TICK_RATE);
      const positions = s.positions.slice();
      const clock = s.time;
      for (let k = 0; k < TICK_RATE; k++) tick();
      expect(pool.info().subSteps).toBe(0);
      expect(s.positions).toEqual(positions);
      expect(s.time - clock).toBeCloseTo(1, 6);
      // The ball 1 m above the middle of the pool: within its reach.
      sim.placeBall([0, 0.5, 0]);
      tick();
      expect(pool.info().sleeping).toBe(false);
      expect(pool.info().subSteps).toBeGreaterThan(0);
      // Waking has no start-up transient: the first stepped tick keeps the water as still as it slept.
      expect(kineticEnergy(s, 1) / s.count).toBeLessThan(2 * Math.max(kinetic, 1e-6));
    });
  }, 120_000);
});
