import { describe, expect, it } from 'vitest';
import { TICK_RATE } from '../../../src/core/constants';
import { loadFluidKernels } from '../../../src/fluid/wasm/wasmKernels';
import {
  AUTO_BUDGET_MS,
  AUTO_COARSEST_SCALE,
  AUTO_FINEST_SCALE,
  AUTO_SAMPLE_TICKS,
  AUTO_WARMUP_TICKS,
  AutoQualityProbe,
  chooseSpacingScale,
} from '../../../src/game/water/autoQuality';
import { CpuFluidPool } from '../../../src/game/water/fluidPool';
import type { PoolFactory } from '../../../src/game/water/levelWater';
import { withSim } from '../physics/harness';
import { levelWith } from './pools';

describe('auto water quality: the spacing follows the machine (pure)', () => {
  it('a tick at the budget keeps medium; faster goes finer, slower coarser, as cost ∝ spacing⁻⁴', () => {
    expect(chooseSpacingScale(AUTO_BUDGET_MS).spacingScale).toBeCloseTo(1, 12);
    // Twice the budget: 2^(1/4) = 1.19× the spacing, 0.59× the particles.
    expect(chooseSpacingScale(2 * AUTO_BUDGET_MS).spacingScale).toBeCloseTo(2 ** 0.25, 12);
    expect(chooseSpacingScale(AUTO_BUDGET_MS / 2).spacingScale).toBeCloseTo(2 ** -0.25, 12);
    // Measured at another spacing: the prediction starts from there.
    expect(chooseSpacingScale(AUTO_BUDGET_MS, 1.2).spacingScale).toBeCloseTo(1.2, 12);
    const costs = [0.01, 0.3, 1, 2, 4, 8, 16, 64, 500];
    const scales = costs.map((ms) => chooseSpacingScale(ms).spacingScale);
    for (let i = 1; i < scales.length; i++) expect(scales[i]).toBeGreaterThanOrEqual(scales[i - 1]);
  });

  it('never past the cap (4× medium’s particles) however fast, nor past the coarsest however slow', () => {
    const fast = chooseSpacingScale(0.001);
    expect(fast.spacingScale).toBe(AUTO_FINEST_SCALE);
    expect(fast.particleFactor).toBeCloseTo(4, 9);
    expect(fast.reason).toMatch(/capped at 4× medium's particles/);
    const slow = chooseSpacingScale(1000);
    expect(slow.spacingScale).toBe(AUTO_COARSEST_SCALE);
    expect(slow.reason).toMatch(/over the 4 ms budget/);
    expect(() => chooseSpacingScale(Number.NaN)).toThrow(/finite/);
  });

  it('the probe skips the warm-up and takes the median, so a stall now and then is not the machine', () => {
    const probe = new AutoQualityProbe();
    let choice = null;
    let ticks = 0;
    while (!choice) {
      ticks++;
      // The warm-up is slow (compiling); then 2 ms with every fifth tick a 50 ms stall.
      choice = probe.record(ticks <= AUTO_WARMUP_TICKS ? 90 : ticks % 5 === 0 ? 50 : 2);
    }
    expect(ticks).toBe(AUTO_WARMUP_TICKS + AUTO_SAMPLE_TICKS);
    expect(choice.measuredMs).toBe(2);
    expect(choice.spacingScale).toBeCloseTo(0.5 ** 0.25, 12);
    expect(probe.record(1)).toBeNull(); // decided once
  });
});

/** A CPU pool whose measured cost is what the test says: a machine of any speed. */
const poolsCosting =
  (ms: number): PoolFactory =>
  async (scene) => {
    await loadFluidKernels();
    const pool = new CpuFluidPool(scene);
    // Its own timing still runs (tick() writes it); the reading is the injected one.
    Object.defineProperty(pool, 'fluidMs', { get: () => ms, set: () => undefined });
    return pool;
  };

async function autoRun(ms: number) {
  const level = levelWith(
    [
      { type: 'box', position: [0, -1.25, 0], size: [3, 0.5, 3] },
      { type: 'water', position: [0, -0.5, 0], size: [1.6, 1, 1.6], spacing: 0.2 },
    ],
    { position: [0, 20, 0], material: 'wood' },
  );
  return withSim(
    level,
    async ({ sim, tick, events }) => {
      const before = sim.fluidPools[0].info().particles;
      const generation = sim.waterGeneration;
      for (let t = 0; t < AUTO_WARMUP_TICKS + AUTO_SAMPLE_TICKS + 5; t++) tick();
      const chosen = events.find((e) => e.type === 'waterQualityChosen');
      // The rebuild is asynchronous (a GPU pool's creation is); the old pools run until it lands.
      for (let i = 0; i < 200 && sim.waterGeneration === generation && chosen; i++) {
        await new Promise((resolve) => setTimeout(resolve, 5));
        tick();
      }
      for (let t = 0; t < TICK_RATE / 4; t++) tick(); // the new pools step
      const info = sim.snapshot().water[0];
      return { before, after: info.particles, chosen, info, rebuilt: sim.waterGeneration !== generation };
    },
    { water: poolsCosting(ms), waterQuality: 'auto' },
  );
}

describe('auto water quality in a level (GameSimulation, CPU pools with injected costs)', () => {
  it('a fast machine gets a finer pool, a slow one a coarser, and state().water says why', async () => {
    const fast = await autoRun(0.2);
    const slow = await autoRun(40);
    const exact = await autoRun(AUTO_BUDGET_MS);
    console.log(
      `particles at medium ${fast.before}; fast (0.2 ms) → ${fast.after}; slow (40 ms) → ${slow.after}; at the budget → ${exact.after}`,
    );
    expect(fast.chosen).toMatchObject({ spacingScale: AUTO_FINEST_SCALE });
    expect(fast.rebuilt).toBe(true);
    // 4× the particles, within the lattice's rounding of a 1.6 × 1 × 1.6 m box.
    expect(fast.after / fast.before).toBeGreaterThan(3);
    expect(fast.after / fast.before).toBeLessThan(5);
    expect(fast.info.auto?.reason).toMatch(/capped/);
    expect(slow.rebuilt).toBe(true);
    expect(slow.after).toBeLessThan(0.5 * slow.before);
    expect(slow.info.auto?.spacingScale).toBe(AUTO_COARSEST_SCALE);
    // At the budget: chosen, kept at medium, no rebuild.
    expect(exact.chosen).toMatchObject({ spacingScale: 1 });
    expect(exact.rebuilt).toBe(false);
    expect(exact.after).toBe(exact.before);
  });
});
