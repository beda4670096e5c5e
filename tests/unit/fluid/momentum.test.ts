import { describe, expect, it } from 'vitest';
import { CpuSolver } from '../../../src/fluid/cpuSolver';
import { totalMomentum } from '../../../src/fluid/diagnostics';
import { buildScene, parseScene } from '../../../src/fluid/scene';

describe('momentum conservation', () => {
  it('with no gravity and no wall contact, total linear momentum is conserved to 1e-5 relative over 500 steps', () => {
    const scene = parseScene({
      // Room for the jittered blob to burst outward without reaching a wall.
      domain: { min: [-3, -3, -3], max: [5, 5, 5] },
      spacing: 0.05,
      fluid: [{ min: [0.8, 0.8, 0.8], max: [1.2, 1.1, 1.25] }],
      jitter: 0.3, // disordered, so pressure forces are far from zero
      initialVelocity: [0.05, -0.02, 0.01],
      params: { gravity: [0, 0, 0], stiffness: 400, timeStep: 4e-4 },
      duration: 1,
      recordEvery: 1,
    });
    const solver = new CpuSolver(buildScene(scene));
    const m = solver.params.particleMass;
    const start = totalMomentum(solver, m);
    const h = solver.params.smoothingRadius;
    let maxForce = 0;
    let closestToWall = Infinity;
    for (let s = 0; s < 500; s++) {
      solver.step();
      for (let i = 0; i < solver.count; i++) {
        maxForce = Math.max(maxForce, Math.abs(solver.accelerations[4 * i]));
        for (let a = 0; a < 3; a++) {
          const x = solver.positions[4 * i + a];
          closestToWall = Math.min(closestToWall, x + 3, 5 - x);
        }
      }
    }
    expect(closestToWall, 'no particle comes within h of a wall').toBeGreaterThan(h);
    const end = totalMomentum(solver, m);
    const scale = Math.hypot(...start);
    const drift = Math.hypot(end[0] - start[0], end[1] - start[1], end[2] - start[2]);
    expect(drift / scale).toBeLessThan(1e-5);
    // The test means something only if the particles pushed each other hard.
    expect(maxForce).toBeGreaterThan(1);
  });
});
