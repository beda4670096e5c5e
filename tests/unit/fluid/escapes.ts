import type { FluidSetup } from '../../../src/fluid/cpuSolver';
import { buildScene } from '../../../src/fluid/scene';

/**
 * Ten lone particles resting on the safety net's floor, with no wall particles to hold them and
 * 2h apart (no neighbours): gravity pushes each through the floor every step and the net puts it
 * back, as a body pinning a particle against the net does in a pool. The dam break's water and
 * domain, otherwise.
 */
export function pinnedParticlesSetup(): FluidSetup {
  const base = buildScene({
    name: 'pinned',
    domain: { min: [0, 0, 0], max: [1, 0.3, 0.1] },
    spacing: 0.02,
    fluid: [{ min: [0, 0, 0], max: [0.1, 0.1, 0.1] }],
    duration: 1,
    recordEvery: 1,
  });
  const h = base.params.smoothingRadius;
  const positions = new Float32Array(4 * 10);
  for (let i = 0; i < 10; i++) positions.set([0.05 + 2 * h * i, 1e-4, 0.05, 0], 4 * i);
  return { ...base, positions, velocities: undefined, boundary: new Float32Array(0) };
}
