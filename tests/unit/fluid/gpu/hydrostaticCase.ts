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

    // The CPU suite's tanks (hydrostaticWidths.test.ts) at 6, 10 and 40 spacings across: 24 spacings
    // deep, 6 thick (4 thick is itself a narrow tank and read 7–11% low), at d = 0.02 m for
    // SwiftShader, settled before t = 0, averaged over 0.35 s after 0.1 s. Shortened to 15 deep, as
    // they were for Müller's kernel pair, both solvers read 4–9% low with the spiky density (the
    // probes then 3.75·d and 7.5·d up): 24 deep, within 2% (docs/water-coupling.md).
    for (const columns of widths) {
      it(`${columns} spacings wide: probe pressures match the CPU twin's within 1% (and ρ0·g·depth within 3%)`, async () => {
        const { scene, probes, depth } = hydrostaticTank(columns, 0.02, 24, 6);
        // The scene settles before t = 0 (on the CPU, both twins start from it): averaged from 0.1 s.
        const settle = 0.1;
        const end = 0.45;
        // One build for both twins: the scene's settling runs once, on the CPU.
        const setup = buildScene(scene);
        const solver = await GpuSolver.create(await testGpu(), setup);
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
        const cpu = new CpuSolver(setup);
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
          console.log(
            `${columns} columns, probe ${k}: GPU ${((gpuMean / expected - 1) * 100).toFixed(1)}%, CPU ${((cpuMean / expected - 1) * 100).toFixed(1)}% of ρgh`,
          );
          const label = `probe ${(p[1] / scene.spacing).toFixed(1)}·d up: GPU ${gpuMean.toFixed(0)}, CPU ${cpuMean.toFixed(0)}, ρgh ${expected.toFixed(0)} Pa`;
          expect(Math.abs(gpuMean - expected) / expected, label).toBeLessThan(0.03);
          // Sums that round differently (f32 and atomic order on the GPU, f64 on the CPU) drifted
          // apart by up to 4% while these tanks rang; settled, they differ by 0.2% of ρgh at most.
          expect(Math.abs(gpuMean - cpuMean) / cpuMean, label).toBeLessThan(0.01);
        });
      }, 600_000);
    }
  });
}
