import { describe, expect, it } from 'vitest';
import { CpuSolver } from '../../../src/fluid/cpuSolver';
import { kineticEnergy, probePressure } from '../../../src/fluid/diagnostics';
import { buildScene } from '../../../src/fluid/scene';
import { hydrostaticTank } from './tanks';

describe('hydrostatics in narrow and wide tanks (CPU reference)', () => {
  for (const columns of [6, 10, 40]) {
    it(`${columns} spacings wide: time-averaged pressure ≥ h from the walls is ρ0·g·depth within 3%`, () => {
      const { scene, probes, depth } = hydrostaticTank(columns);
      const tolerance = 0.03;
      const solver = new CpuSolver(buildScene(scene));
      const h = solver.params.smoothingRadius;
      for (const p of probes) {
        expect(Math.min(p[0], p[1], p[2], scene.domain.max[2] - p[2])).toBeGreaterThanOrEqual(h);
      }
      const sums = probes.map(() => 0);
      let samples = 0;
      // Settled before t = 0, the tank stays at rest (unsettled, it rang at ~1e-3 J/kg).
      let kineticPerKg = 0;
      while (solver.time < scene.duration - 1e-9) {
        solver.advance(scene.recordEvery);
        if (solver.time < 0.1) continue;
        kineticPerKg += kineticEnergy(solver, 1) / solver.count;
        solver.updateForces();
        probes.forEach((p, k) => (sums[k] += probePressure(solver, solver.grid, solver.kernels.h2, p)));
        samples++;
      }
      probes.forEach((p, k) => {
        const expected = solver.params.restDensity * 9.81 * (depth - p[1]);
        const measured = sums[k] / samples;
        console.log(
          `${columns} columns, probe ${(p[1] / scene.spacing).toFixed(0)}·d up: ${measured.toFixed(0)} Pa against ρ0·g·depth ${expected.toFixed(0)} (${(((measured - expected) / expected) * 100).toFixed(1)}%)`,
        );
        expect(
          Math.abs(measured - expected) / expected,
          `probe ${(p[1] / scene.spacing).toFixed(0)}·d above the floor: ${measured.toFixed(0)} vs ${expected.toFixed(0)} Pa`,
        ).toBeLessThan(tolerance);
      });
      kineticPerKg /= samples;
      console.log(`${columns} columns: mean kinetic energy ${kineticPerKg.toExponential(1)} J/kg`);
      expect(kineticPerKg).toBeLessThan(1e-4 * 9.81 * depth);
      expect(solver.escaped).toBe(0);
    });
  }
});
