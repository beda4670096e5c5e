import { afterAll, describe, expect, it } from 'vitest';
import { countNonFinite } from '../../../../src/fluid/diagnostics';
import { GpuSolver } from '../../../../src/fluid/gpu/gpuSolver';
import { buildScene } from '../../../../src/fluid/scene';
import { loadScene } from '../helpers';
import { testGpu } from './gpuContext';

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

  it('reports a particle limit of at least 4,000,000 from this device’s buffer limits', async () => {
    const { device } = await testGpu();
    const limit = Math.min(device.limits.maxStorageBufferBindingSize, device.limits.maxBufferSize);
    expect(GpuSolver.maxParticles(device.limits)).toBe(Math.floor(limit / 16));
    if (limit >= 64_000_000)
      expect(GpuSolver.maxParticles(device.limits, 'bitonic')).toBeGreaterThanOrEqual(4_000_000);
  });
});
