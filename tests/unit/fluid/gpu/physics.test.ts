import { afterAll, describe, expect, it } from 'vitest';
import { CpuSolver } from '../../../../src/fluid/cpuSolver';
import { kineticEnergy, probePressure } from '../../../../src/fluid/diagnostics';
import { GpuSolver } from '../../../../src/fluid/gpu/gpuSolver';
import { runSceneOnGpu } from '../../../../src/fluid/gpu/run';
import { buildScene } from '../../../../src/fluid/scene';
import type { Vec3 } from '../../../../src/fluid/vec';
import { loadScene } from '../helpers';
import { testGpu } from './gpuContext';

/** The CPU suite's hydrostatic and stability checks (hydrostatics.test.ts, stability.test.ts) on the GPU solver. */
describe('GPU solver physics', () => {
  const solvers: GpuSolver[] = [];
  afterAll(() => solvers.forEach((s) => s.dispose()));

  it('a 0.5 m tank settles; time-averaged pressure at the bottom and mid-depth is ρ0·g·depth within 5%', async () => {
    // The shipped resting tank (1 m deep, d = 0.025 m: 4,650 steps) takes minutes on SwiftShader;
    // this one is half as deep at twice the spacing (1,700 steps). The width keeps the lattice at
    // the walls' rest offset (2·1.1206·d + 5·d), as the shipped scene's does; narrower tanks
    // (3 columns) read 15–20% low on the CPU reference too.
    const d = 0.05;
    const width = 2 * 1.1206 * d + 5 * d;
    const scene = loadScene('resting-tank', {
      spacing: d,
      domain: { min: [0, 0, 0], max: [width, 0.6, width] },
      fluid: [{ min: [0, 0, 0], max: [width, 0.5, width] }],
      probes: {
        pressure: [
          [width / 2, 0.1, width / 2],
          [width / 2, 0.25, width / 2],
        ],
      },
    });
    const solver = await GpuSolver.create(await testGpu(), buildScene(scene));
    solvers.push(solver);
    const { restDensity: rho0, particleMass } = solver.params;
    const g = 9.81;
    const probes = scene.probes!.pressure! as Vec3[];
    const sums = probes.map(() => 0);
    let samples = 0;
    let peakKinetic = 0;
    let topSum = 0;
    let finalKinetic = 0;
    const settle = 1.5;
    const end = 2.0;
    while (solver.time < end - 1e-9) {
      await solver.advance(0.02);
      solver.updateForces();
      const state = await solver.readState();
      finalKinetic = kineticEnergy(state, particleMass);
      peakKinetic = Math.max(peakKinetic, finalKinetic);
      if (solver.time > settle) {
        probes.forEach((p, k) => (sums[k] += probePressure(state, solver.grid, solver.kernels.h2, p)));
        let top = -Infinity;
        for (let i = 0; i < state.count; i++) top = Math.max(top, state.positions[4 * i + 1]);
        topSum += top;
        samples++;
      }
    }
    const surface = topSum / samples + scene.spacing / 2;
    probes.forEach((p, k) => {
      const expected = rho0 * g * (surface - p[1]);
      const measured = sums[k] / samples;
      expect(
        Math.abs(measured - expected) / expected,
        `probe at y = ${p[1]}: ${measured.toFixed(0)} Pa vs ${expected.toFixed(0)} Pa`,
      ).toBeLessThan(0.05);
    });
    const state = await solver.readState();
    expect(state.stats.escaped).toBe(0);
    expect(state.stats.nonFinite).toBe(0);
    // Kinetic energy decays. At this coarse size the CPU reference itself ends at 0.12 of its peak
    // and 2.7e-4 of M·g·H after 2 s (the shipped scene meets 0.05 and 1e-4), so the bounds are
    // looser than the CPU suite's; the CPU comparison below keeps them honest.
    const potentialScale = solver.count * particleMass * g * surface;
    expect(finalKinetic).toBeLessThan(0.25 * peakKinetic);
    expect(finalKinetic / potentialScale).toBeLessThan(1e-3);
    // The same scene on the CPU reference: the time-averaged probe pressures agree within 2%.
    const cpu = new CpuSolver(buildScene(scene));
    const cpuSums = probes.map(() => 0);
    let cpuSamples = 0;
    while (cpu.time < end - 1e-9) {
      cpu.advance(0.02);
      cpu.updateForces();
      if (cpu.time > settle) {
        probes.forEach((p, k) => (cpuSums[k] += probePressure(cpu, cpu.grid, cpu.kernels.h2, p)));
        cpuSamples++;
      }
    }
    probes.forEach((p, k) => {
      const gpuMean = sums[k] / samples;
      const cpuMean = cpuSums[k] / cpuSamples;
      expect(Math.abs(gpuMean - cpuMean) / cpuMean, `probe at y = ${p[1]}: GPU vs CPU`).toBeLessThan(0.02);
    });
  });

  it('a dam break runs 3 s of simulated time with no non-finite value and no escaped particle', async () => {
    // The shipped scene at 0.05 m spacing (the CPU suite uses 0.04 m; SwiftShader is slower).
    const result = await runSceneOnGpu(loadScene('dam-break', { spacing: 0.05, recordEvery: 0.1 }), {
      context: await testGpu(),
    });
    expect(result.solver).toBe('gpu');
    expect(result.simulatedSeconds).toBeCloseTo(3, 6);
    expect(result.error).toBeUndefined();
    expect(result.nonFinite).toBe(0);
    expect(result.escaped).toBe(0);
    expect(Math.max(...result.series.frontX)).toBeGreaterThan(1.4);
  }, 300_000);
});
