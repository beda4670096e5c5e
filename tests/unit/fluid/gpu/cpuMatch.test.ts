import { afterAll, describe, expect, it } from 'vitest';
import { CpuSolver } from '../../../../src/fluid/cpuSolver';
import { kineticEnergy } from '../../../../src/fluid/diagnostics';
import { FireRelaxation } from '../../../../src/fluid/relaxation';
import { GpuSolver } from '../../../../src/fluid/gpu/gpuSolver';
import { buildScene } from '../../../../src/fluid/scene';
import { compareForces, slotsById, testGpu } from './gpuContext';
import { damBreakScene } from './scenes';

/** GPU against the CPU reference from the same FluidSetup, matched by particle id. */
describe('GpuSolver matches CpuSolver', () => {
  const solvers: GpuSolver[] = [];
  afterAll(() => solvers.forEach((s) => s.dispose()));

  for (const sort of ['counting', 'bitonic'] as const) {
    it(`densities within 1e-4 and accelerations within 1e-3 relative, at step 0 and after one step (${sort})`, async () => {
      const setup = buildScene({ ...damBreakScene(0.02), jitter: 0.1 });
      const cpu = new CpuSolver(setup);
      const gpu = await GpuSolver.create(await testGpu(), setup, { sort });
      solvers.push(gpu);
      for (let step = 0; step < 2; step++) {
        cpu.updateForces();
        gpu.updateForces();
        const diff = compareForces(cpu, await gpu.readState());
        expect(diff.density, `densities, step ${step}`).toBeLessThan(1e-4);
        expect(diff.acceleration, `accelerations, step ${step}`).toBeLessThan(1e-3);
        const dt = cpu.step();
        gpu.step(dt);
      }
    });
  }

  it('every particle has the same neighbour count at step 0', async () => {
    const setup = buildScene({ ...damBreakScene(0.02), jitter: 0.2 });
    const cpu = new CpuSolver(setup);
    cpu.updateForces();
    const expected = cpu.neighbourCounts();
    const cpuSlot = slotsById(cpu.ids);
    const gpu = await GpuSolver.create(await testGpu(), setup);
    solvers.push(gpu);
    const { counts, ids } = await gpu.readNeighbourCounts();
    let mismatches = 0;
    for (let k = 0; k < gpu.count; k++) if (counts[k] !== expected[cpuSlot[ids[k]]]) mismatches++;
    expect(mismatches).toBe(0);
    expect(counts.reduce((a, b) => a + b, 0) / gpu.count).toBeGreaterThan(10);
  });

  it('relaxation (FIRE) steers velocities alike: after 40 relaxing steps both keep the same kinetic energy, within 1%', async () => {
    const setup = buildScene({ ...damBreakScene(0.02), params: { timeStep: 5e-4 } });
    const cpu = new CpuSolver(setup);
    const gpu = await GpuSolver.create(await testGpu(), setup);
    solvers.push(gpu);
    const free = new CpuSolver(setup);
    cpu.relaxation = new FireRelaxation();
    gpu.setRelaxing(true);
    for (let s = 0; s < 40; s++) {
      cpu.step();
      gpu.step();
      free.step();
    }
    const state = await gpu.readState();
    const [relaxed, onGpu, unrelaxed] = [cpu, state, free].map((s) => kineticEnergy(s, 1));
    console.log(
      `FIRE on a dam break, 40 steps: CPU ${relaxed.toExponential(3)} J, GPU ${onGpu.toExponential(3)} J, free ${unrelaxed.toExponential(3)} J; CPU stops ${cpu.relaxation.stops}`,
    );
    // FIRE stopped the collapsing column (every velocity zeroed once P = Σ a·v turned negative) and
    // steered it since: it keeps 10% less than a free one. The GPU must take the same decisions.
    expect(cpu.relaxation.stops).toBeGreaterThan(0);
    expect(relaxed).toBeLessThan(0.95 * unrelaxed);
    expect(Math.abs(onGpu - relaxed) / relaxed).toBeLessThan(0.01);
  });

  it('a dam break after 50 steps: mean position difference under 0.1 × spacing', async () => {
    const spacing = 0.02;
    const scene = damBreakScene(spacing);
    const setup = buildScene({ ...scene, params: { timeStep: 5e-4 } });
    const cpu = new CpuSolver(setup);
    const gpu = await GpuSolver.create(await testGpu(), setup);
    solvers.push(gpu);
    for (let s = 0; s < 50; s++) {
      cpu.step();
      gpu.step();
    }
    const state = await gpu.readState();
    const cpuSlot = slotsById(cpu.ids);
    let sum = 0;
    let moved = 0;
    for (let k = 0; k < gpu.count; k++) {
      const j = cpuSlot[state.ids[k]];
      const id = state.ids[k];
      let d2 = 0;
      let m2 = 0;
      for (let a = 0; a < 3; a++) {
        d2 += (state.positions[4 * k + a] - cpu.positions[4 * j + a]) ** 2;
        m2 += (cpu.positions[4 * j + a] - setup.positions[4 * id + a]) ** 2;
      }
      sum += Math.sqrt(d2);
      moved += Math.sqrt(m2);
    }
    expect(sum / gpu.count).toBeLessThan(0.1 * spacing);
    // The comparison means something only if the fluid has moved far more than the tolerance.
    expect(moved / gpu.count).toBeGreaterThan(0.1 * spacing);
  });
});
