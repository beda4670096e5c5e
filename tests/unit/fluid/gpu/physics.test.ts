import { afterAll, describe, expect, it } from 'vitest';
import { CpuSolver } from '../../../../src/fluid/cpuSolver';
import { probePressure } from '../../../../src/fluid/diagnostics';
import { GpuSolver } from '../../../../src/fluid/gpu/gpuSolver';
import { runSceneOnGpu } from '../../../../src/fluid/gpu/run';
import { buildScene } from '../../../../src/fluid/scene';
import { loadScene } from '../helpers';
import { hydrostaticTank } from '../tanks';
import { testGpu } from './gpuContext';

/** The CPU suite's hydrostatic and stability checks (hydrostatics.test.ts, stability.test.ts) on the GPU solver. */
describe('GPU solver physics', () => {
  const solvers: GpuSolver[] = [];
  afterAll(() => solvers.forEach((s) => s.dispose()));

  // The CPU suite's tanks (hydrostaticWidths.test.ts) at 6, 10 and 40 spacings across, shortened
  // for SwiftShader: 15 spacings deep, 6 thick (4 thick is itself a narrow tank and read 7–11% low),
  // d = 0.02 m, averaged over 0.35 s after 0.4 s.
  for (const columns of [6, 10, 40]) {
    it(`${columns} spacings wide: probe pressures match the CPU twin's within ${columns === 6 ? 5 : 3}% (and ρ0·g·depth within 6%)`, async () => {
      const { scene, probes, depth } = hydrostaticTank(columns, 0.02, 15, 6);
      const settle = 0.4;
      const end = 0.75;
      const solver = await GpuSolver.create(await testGpu(), buildScene(scene));
      solvers.push(solver);
      const sums = probes.map(() => 0);
      let samples = 0;
      while (solver.time < end - 1e-9) {
        await solver.advance(0.02);
        if (solver.time < settle) continue;
        solver.updateForces();
        const state = await solver.readState();
        probes.forEach((p, k) => (sums[k] += probePressure(state, solver.grid, solver.kernels.h2, p)));
        samples++;
      }
      const state = await solver.readState();
      expect(state.stats.escaped).toBe(0);
      expect(state.stats.nonFinite).toBe(0);
      const cpu = new CpuSolver(buildScene(scene));
      const cpuSums = probes.map(() => 0);
      let cpuSamples = 0;
      while (cpu.time < end - 1e-9) {
        cpu.advance(0.02);
        if (cpu.time < settle) continue;
        cpu.updateForces();
        probes.forEach((p, k) => (cpuSums[k] += probePressure(cpu, cpu.grid, cpu.kernels.h2, p)));
        cpuSamples++;
      }
      probes.forEach((p, k) => {
        const expected = solver.params.restDensity * 9.81 * (depth - p[1]);
        const gpuMean = sums[k] / samples;
        const cpuMean = cpuSums[k] / cpuSamples;
        const label = `probe ${(p[1] / scene.spacing).toFixed(1)}·d up: GPU ${gpuMean.toFixed(0)}, CPU ${cpuMean.toFixed(0)}, ρgh ${expected.toFixed(0)} Pa`;
        // Short, coarse tanks (15·d deep, 0.4 s averaged) are noisier than the CPU suite's 24·d ones,
        // which meet 3%; the twin check is the GPU's test here.
        expect(Math.abs(gpuMean - expected) / expected, label).toBeLessThan(0.06);
        // The 6-column tank still rings (as on the CPU, where it is held to 5%): two runs of it, whose
        // counting sorts round differently, drift apart by up to 4% over so short an average.
        expect(Math.abs(gpuMean - cpuMean) / cpuMean, label).toBeLessThan(columns === 6 ? 0.05 : 0.03);
      });
    }, 300_000);
  }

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
