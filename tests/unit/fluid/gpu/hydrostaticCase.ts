import { afterAll, describe, expect, it } from 'vitest';
import { CpuSolver } from '../../../../src/fluid/cpuSolver';
import { probePressure } from '../../../../src/fluid/diagnostics';
import { GpuSolver } from '../../../../src/fluid/gpu/gpuSolver';
import { buildScene } from '../../../../src/fluid/scene';
import { hydrostaticTank } from '../tanks';
import { testGpu } from './gpuContext';

/**
 * The CPU suite's hydrostatic tanks (hydrostaticWidths.test.ts) on the GPU solver, each beside its
 * CPU twin. The 40-column tank takes most of the time, so it has a file of its own
 * (hydrostaticWide.test.ts) that the second test worker runs beside the rest.
 */
export function describeGpuHydrostatics(widths: readonly number[]): void {
  describe('GPU solver hydrostatics', () => {
    const solvers: GpuSolver[] = [];
    afterAll(() => solvers.forEach((s) => s.dispose()));

    // The CPU suite's tanks (hydrostaticWidths.test.ts) at 6, 10 and 40 spacings across, shortened
    // for SwiftShader: 15 spacings deep, 6 thick (4 thick is itself a narrow tank and read 7–11% low),
    // d = 0.02 m, averaged over 0.35 s after 0.4 s.
    for (const columns of widths) {
      it(`${columns} spacings wide: probe pressures match the CPU twin's within 5% (and ρ0·g·depth within 6%)`, async () => {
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
          // Two runs whose sums round differently (f32 and atomic order on the GPU, f64 on the CPU)
          // drift apart in these sloshing tanks: over so short an average they differed by up to
          // 4% at 6 columns and 3.1% at 40 (GPU +2.3%, CPU −0.8% of ρgh), hence 5%.
          expect(Math.abs(gpuMean - cpuMean) / cpuMean, label).toBeLessThan(0.05);
        });
      }, 300_000);
    }
  });
}
