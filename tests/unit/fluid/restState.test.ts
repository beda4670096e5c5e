import { describe, expect, it } from 'vitest';
import { CpuSolver } from '../../../src/fluid/cpuSolver';
import { buildScene } from '../../../src/fluid/scene';
import { loadScene } from './helpers';

describe('rest state of a lattice block', () => {
  it('has interior density within 1% of ρ0, and so do particles beside one wall, min- or max-side', () => {
    const scene = loadScene('block-into-pool', {
      fluid: [{ min: [0, 0, 0], max: [0.8, 0.3, 0.4] }],
      obstacles: [],
    });
    const setup = buildScene(scene);
    const solver = new CpuSolver(setup);
    solver.updateForces();
    const h = solver.params.smoothingRadius;
    const rho0 = solver.params.restDensity;
    let interior = 0;
    let besideOneWall = 0;
    let top = -Infinity;
    for (let i = 0; i < solver.count; i++) top = Math.max(top, solver.positions[4 * i + 1]);
    for (let i = 0; i < solver.count; i++) {
      const p = [0, 1, 2].map((a) => solver.positions[4 * i + a]);
      if (top - p[1] < h) continue; // the free surface has incomplete neighbourhoods
      // The lattice starts d/2 from every wall and each sheet is set back to match, so walls on
      // both sides of each axis start at rest.
      const nearWalls = [0, 1, 2].filter(
        (a) => p[a] - scene.domain.min[a] < h || scene.domain.max[a] - p[a] < h,
      ).length;
      const error = Math.abs(solver.densities[i] - rho0) / rho0;
      if (nearWalls === 0) {
        interior++;
        expect(error).toBeLessThan(0.01);
      } else if (nearWalls === 1) {
        besideOneWall++;
        expect(error).toBeLessThan(0.01);
      }
    }
    expect(interior).toBeGreaterThan(500);
    expect(besideOneWall).toBeGreaterThan(100);
  });
});
