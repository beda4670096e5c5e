import { describe, expect, it } from 'vitest';
import { CpuSolver } from '../../../src/fluid/cpuSolver';
import { probePressure } from '../../../src/fluid/diagnostics';
import { buildScene } from '../../../src/fluid/scene';
import { hydrostaticTank } from './tanks';

describe('hydrostatics in narrow and wide tanks (CPU reference)', () => {
  for (const columns of [6, 10, 40]) {
    it(`${columns} spacings wide: time-averaged pressure ≥ h from the walls is ρ0·g·depth within ${columns === 6 ? 5 : 3}%`, () => {
      const { scene, probes, depth } = hydrostaticTank(columns);
      // 6 columns still ring at α = 0.05 (kinetic energy ~1e-4 of M·g·H): a 0.5 s average read
      // +1% to +4.3% across runs and settings, so that tank is held to 5%, the others to 3%.
      const tolerance = columns === 6 ? 0.05 : 0.03;
      const solver = new CpuSolver(buildScene(scene));
      const h = solver.params.smoothingRadius;
      for (const p of probes) {
        expect(Math.min(p[0], p[1], p[2], scene.domain.max[2] - p[2])).toBeGreaterThanOrEqual(h);
      }
      const sums = probes.map(() => 0);
      let samples = 0;
      while (solver.time < scene.duration - 1e-9) {
        solver.advance(scene.recordEvery);
        if (solver.time < 0.6) continue;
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
      expect(solver.escaped).toBe(0);
    });
  }
});
