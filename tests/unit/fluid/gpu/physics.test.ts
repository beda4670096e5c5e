import { describe, expect, it } from 'vitest';
import { runSceneOnGpu } from '../../../../src/fluid/gpu/run';
import { loadScene } from '../helpers';
import { testGpu } from './gpuContext';
import { describeGpuHydrostatics } from './hydrostaticCase';

describeGpuHydrostatics([6, 10]);

/** The CPU suite's hydrostatic (hydrostaticCase.ts) and stability checks (stability.test.ts) on the GPU solver. */
describe('GPU solver physics', () => {
  it('a dam break runs 1.5 s of simulated time with no non-finite value and no escaped particle', async () => {
    // The shipped scene at 0.05 m spacing (the CPU suite uses 0.04 m; SwiftShader is slower). The
    // surge hits the far wall near 0.5 s (Martin & Moyce: Z/a = 4 at T ≈ 3.3), runs up it and falls
    // back: 1.5 s holds the violent part; the CPU suite runs the full 3 s.
    const result = await runSceneOnGpu(
      loadScene('dam-break', { spacing: 0.05, recordEvery: 0.1, duration: 1.5 }),
      { context: await testGpu() },
    );
    expect(result.solver).toBe('gpu');
    expect(result.simulatedSeconds).toBeCloseTo(1.5, 6);
    expect(result.error).toBeUndefined();
    expect(result.nonFinite).toBe(0);
    expect(result.escaped).toBe(0);
    expect(Math.max(...result.series.frontX)).toBeGreaterThan(1.4);
  }, 300_000);
});
