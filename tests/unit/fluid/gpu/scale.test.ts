import { afterAll, describe, expect, it } from 'vitest';
import { countNonFinite } from '../../../../src/fluid/diagnostics';
import { GpuSolver } from '../../../../src/fluid/gpu/gpuSolver';
import { resolveParams } from '../../../../src/fluid/params';
import { buildScene } from '../../../../src/fluid/scene';
import { loadScene } from '../helpers';
import { testGpu } from './gpuContext';
import type { Box } from '../../../../src/core/box';

describe('GPU solver beyond the seed’s 65,535-particle cap', () => {
  let solver: GpuSolver | undefined;
  afterAll(() => solver?.dispose());

  it('a 100,000-particle dam break runs 20 steps with no non-finite value and no escaped particle', async () => {
    const setup = buildScene(loadScene('dam-break', { spacing: 0.0075 }));
    solver = await GpuSolver.create(await testGpu(), setup);
    expect(solver.count).toBeGreaterThanOrEqual(100_000);
    const steps = await solver.advance(20 * solver.stableTimeStep());
    await solver.finish();
    const state = await solver.readState();
    expect(steps).toBeGreaterThanOrEqual(20);
    expect(countNonFinite(state)).toBe(0);
    expect(state.stats.nonFinite).toBe(0);
    expect(state.stats.escaped).toBe(0);
    expect(state.stats.maxSpeed).toBeGreaterThan(0);
  }, 300_000); // about 40 s alone on SwiftShader, twice that beside the other test files

  for (const sort of ['counting', 'bitonic'] as const) {
    it(`allocates 4,000,000 particles with the ${sort} sort where the limits allow`, async () => {
      const ctx = await testGpu();
      const n = 4_000_000;
      // A 200 × 100 × 200 lattice at 1 cm; only allocation and upload are checked (a step of 4 M
      // particles takes minutes on SwiftShader).
      const d = 0.01;
      const positions = new Float32Array(4 * n);
      for (let i = 0; i < n; i++) {
        positions[4 * i] = (0.5 + (i % 200)) * d;
        positions[4 * i + 1] = (0.5 + (Math.floor(i / 200) % 100)) * d;
        positions[4 * i + 2] = (0.5 + Math.floor(i / 20_000)) * d;
      }
      const params = resolveParams({}, { spacing: d, fluidHeight: 1 });
      const domain: Box = { min: [0, 0, 0], max: [2, 1.2, 2] };
      const setup = { domain, params, positions, boundary: new Float32Array(0) };
      if (GpuSolver.maxParticles(ctx.device.limits, sort) < n) {
        // A device whose limits are too small must say so, not fail later.
        await expect(GpuSolver.create(ctx, setup, { sort })).rejects.toThrow(/exceed this device/);
        return;
      }
      ctx.device.pushErrorScope('out-of-memory');
      ctx.device.pushErrorScope('validation');
      const big = await GpuSolver.create(ctx, setup, { sort });
      try {
        expect(big.count).toBe(n);
        expect(big.memoryBytes).toBeGreaterThan(100 * n);
        await ctx.device.queue.onSubmittedWorkDone();
        expect(await ctx.device.popErrorScope(), 'validation error').toBeNull();
        expect(await ctx.device.popErrorScope(), 'out of memory').toBeNull();
      } finally {
        big.dispose();
      }
    }, 120_000);
  }

  it('reports a particle limit of at least 4,000,000 from this device’s buffer limits', async () => {
    const { device } = await testGpu();
    const limit = Math.min(device.limits.maxStorageBufferBindingSize, device.limits.maxBufferSize);
    expect(GpuSolver.maxParticles(device.limits)).toBe(Math.floor(limit / 16));
    if (limit >= 64_000_000)
      expect(GpuSolver.maxParticles(device.limits, 'bitonic')).toBeGreaterThanOrEqual(4_000_000);
  });
});
