import { describe, expect, it } from 'vitest';
import * as fluid from '../../../src/fluid';
import * as gpu from '../../../src/fluid/gpu';

// The fluid engine's two entry points for reuse outside the game (docs/gpu-solver.md): nothing in
// the game imports them, so this is what keeps them whole.
describe('the fluid engine’s public entry points', () => {
  it('export the CPU solver, the scene format and the GPU solver', () => {
    for (const name of ['CpuSolver', 'SphKernels', 'buildScene', 'parseScene', 'createBoundaryParticles'])
      expect(typeof (fluid as Record<string, unknown>)[name], name).toBe('function');
    for (const name of ['GpuSolver', 'GpuDiffuse', 'gpuContextFromDevice', 'requestGpuContext'])
      expect(typeof (gpu as Record<string, unknown>)[name], name).toBe('function');
    expect(Object.keys(gpu.browserShaderFiles).length).toBeGreaterThan(10);
  });
});
