import { afterAll, describe, expect, it } from 'vitest';
import { CpuSolver, FluidUnstableError } from '../../../../src/fluid/cpuSolver';
import { GpuSolver } from '../../../../src/fluid/gpu/gpuSolver';
import { buildScene } from '../../../../src/fluid/scene';
import { testGpu } from './gpuContext';
import { pinnedParticlesSetup } from '../escapes';
import { damBreakScene } from './scenes';

function maxNorm(v: Float32Array): number {
  let max = 0;
  for (let i = 0; i < v.length; i += 4) max = Math.max(max, Math.hypot(v[i], v[i + 1], v[i + 2]));
  return max;
}

describe('GPU step statistics', () => {
  const solvers: GpuSolver[] = [];
  afterAll(() => solvers.forEach((s) => s.dispose()));

  it('v_max, a_max and ρ_max (the watchdog’s) reduced on the GPU match the CPU, and so does the adaptive dt', async () => {
    const setup = buildScene(damBreakScene(0.02));
    const cpu = new CpuSolver(setup);
    const gpu = await GpuSolver.create(await testGpu(), setup);
    solvers.push(gpu);
    for (let s = 0; s < 10; s++) gpu.step(cpu.step(2e-4));
    cpu.updateForces();
    gpu.updateForces();
    await gpu.finish();
    const stats = gpu.latestStats!;
    expect(stats.step).toBe(10);
    const vMax = maxNorm(cpu.velocities);
    expect(vMax).toBeGreaterThan(0);
    expect(Math.abs(stats.maxSpeed - vMax) / vMax).toBeLessThan(1e-4);
    const aMax = maxNorm(cpu.accelerations);
    expect(Math.abs(stats.maxAcceleration - aMax) / aMax).toBeLessThan(1e-3);
    expect(Math.abs(gpu.stableTimeStep() - cpu.stableTimeStep()) / cpu.stableTimeStep()).toBeLessThan(1e-3);
    const rhoMax = cpu.densities.reduce((m, v) => Math.max(m, v), 0);
    expect(rhoMax).toBeGreaterThan(cpu.params.restDensity * 0.9);
    expect(Math.abs(stats.maxDensity - rhoMax) / rhoMax).toBeLessThan(1e-4);
  });

  it('a blown-up step is counted, keeps the old state, and advance() throws FluidUnstableError', async () => {
    const setup = buildScene(damBreakScene(0.02));
    const gpu = await GpuSolver.create(await testGpu(), setup);
    solvers.push(gpu);
    gpu.updateForces();
    const before = await gpu.readState();
    gpu.step(1e30); // v = a·dt and x = v·dt overflow f32
    const after = await gpu.readState();
    expect(after.stats.nonFinite).toBeGreaterThan(0);
    expect(Array.from(after.positions)).toEqual(Array.from(before.positions));
    await expect(gpu.advance(1e-3)).rejects.toBeInstanceOf(FluidUnstableError);
  });

  it('particles pinned against the safety net are counted as the CPU counts them: every step, and once a recount time', async () => {
    const setup = pinnedParticlesSetup();
    const cpu = new CpuSolver(setup);
    const gpu = await GpuSolver.create(await testGpu(), setup);
    solvers.push(gpu);
    for (let s = 0; s < 1500; s++) gpu.step(cpu.step());
    await gpu.finish();
    const stats = gpu.latestStats!;
    expect(cpu.time).toBeGreaterThan(1); // past one recount
    expect(cpu.escapedParticles).toBe(20);
    expect(stats.escapedParticles).toBe(cpu.escapedParticles);
    expect(stats.escaped).toBeGreaterThan(0.9 * 10 * 1500);
    expect(Math.abs(stats.escaped - cpu.escaped)).toBeLessThanOrEqual(0.01 * cpu.escaped);
  });
});
