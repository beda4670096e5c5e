import { describe, expect, it } from 'vitest';
import { CpuSolver } from '../../../src/fluid/cpuSolver';
import { kineticEnergy, probePressure } from '../../../src/fluid/diagnostics';
import { buildScene } from '../../../src/fluid/scene';
import { loadScene } from './helpers';
import type { Vec3 } from '../../../src/core/vec';

describe('hydrostatics (CPU reference)', () => {
  it('a 1 m tank, relaxed, stays at rest; time-averaged pressure at the bottom and mid-depth is ρ0·g·depth within 5%', () => {
    // Relaxed first, as every game pool is. Started from the raw lattice instead, this narrow tank
    // (8 columns) rings at its acoustic period with ~1.5e-3 J/kg for seconds (an e-folding of ~4 s):
    // the spiky density conserves energy, and only α damps that mode. Müller's poly6 density took it
    // below 5% of its peak within 2 s, damping coherent modes while it fed noise
    // (docs/water-coupling.md, "The fix").
    const scene = { ...loadScene('resting-tank'), relaxSeconds: 0.5 };
    const solver = new CpuSolver(buildScene(scene));
    const { restDensity: rho0, particleMass } = solver.params;
    const g = 9.81;
    const probes = scene.probes!.pressure! as Vec3[];
    const sums = probes.map(() => 0);
    let samples = 0;
    let peakKinetic = 0;
    let topSum = 0;
    const settle = 1.5;
    const end = 2.0;
    while (solver.time < end - 1e-9) {
      solver.advance(0.01);
      solver.updateForces();
      peakKinetic = Math.max(peakKinetic, kineticEnergy(solver, particleMass));
      if (solver.time > settle) {
        probes.forEach((p, k) => (sums[k] += probePressure(solver, solver.grid, solver.kernels.h2, p)));
        let top = -Infinity;
        for (let i = 0; i < solver.count; i++) top = Math.max(top, solver.positions[4 * i + 1]);
        topSum += top;
        samples++;
      }
    }
    // The free surface: the density level set ρ0/2, which on a lattice lies half a spacing above the top layer.
    const surface = topSum / samples + scene.spacing / 2;
    probes.forEach((p, k) => {
      const expected = rho0 * g * (surface - p[1]);
      const measured = sums[k] / samples;
      expect(
        Math.abs(measured - expected) / expected,
        `probe at y = ${p[1]}: ${measured.toFixed(0)} Pa vs ${expected.toFixed(0)} Pa`,
      ).toBeLessThan(0.05);
    });
    expect(solver.escaped).toBe(0);
    // Kinetic energy decays towards zero: at the end it is a tiny fraction of its peak and of the
    // column's potential energy scale M·g·H.
    const finalKinetic = kineticEnergy(solver, particleMass);
    const potentialScale = solver.count * particleMass * g * surface;
    expect(finalKinetic).toBeLessThan(0.05 * peakKinetic);
    expect(finalKinetic / potentialScale).toBeLessThan(1e-4);
  });
});
