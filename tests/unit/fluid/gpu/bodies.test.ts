import { readFileSync } from 'node:fs';
import { afterAll, describe, expect, it } from 'vitest';
import { CpuSolver } from '../../../../src/fluid/cpuSolver';
import { GpuSolver, MAX_GPU_BODIES } from '../../../../src/fluid/gpu/gpuSolver';
import { buildScene, parseScene } from '../../../../src/fluid/scene';
import { compareForces, testGpu } from './gpuContext';

/** A small pool with one sphere, for the GPU's twin checks against the CPU reference. */
function poolWithSphere(density: number, fixed: boolean, radius = 0.03, d = 0.01) {
  const W = 4 * radius;
  return parseScene({
    domain: { min: [0, 0, 0], max: [W, W + 2 * radius, W] },
    spacing: d,
    fluid: [{ min: [0, 0, 0], max: [W, W, W] }],
    bodies: [{ shape: 'sphere', radius, density, position: [W / 2, W - 0.3 * radius, W / 2], fixed }],
    params: { timeStep: 2.5e-4 },
    duration: 1,
    recordEvery: 1,
  });
}

describe('GPU rigid bodies match the CPU reference', () => {
  const solvers: GpuSolver[] = [];
  afterAll(() => solvers.forEach((s) => s.dispose()));

  it('with a held, moving sphere: densities, accelerations (relative to max(|a|, g)), the body force and torque (1e-4, 1e-3, 1e-3) and the particles touching it (±0.5%) agree', async () => {
    const setup = buildScene(poolWithSphere(700, true));
    setup.bodies![0].velocity = [0.2, -0.1, 0.05];
    setup.bodies![0].angularVelocity = [1, 0, -2];
    const cpu = new CpuSolver(setup);
    const gpu = await GpuSolver.create(await testGpu(), setup);
    solvers.push(gpu);
    cpu.updateForces();
    gpu.updateForces();
    await gpu.finish();
    // Scale at least g: particles resting in the pool have forces that nearly cancel.
    const diff = compareForces(cpu, await gpu.readState(), 9.81);
    expect(diff.density).toBeLessThan(1e-4);
    expect(diff.acceleration).toBeLessThan(1e-3);
    const [c] = cpu.bodyForces();
    const [g] = gpu.bodyForces();
    const relative = (a: number[], b: number[]): number =>
      Math.hypot(...a.map((v, i) => v - b[i])) / Math.hypot(...b);
    expect(Math.hypot(...c.force)).toBeGreaterThan(0.01);
    expect(relative(g.force, c.force), `GPU ${g.force} vs CPU ${c.force}`).toBeLessThan(1e-3);
    expect(relative(g.torque, c.torque), `GPU ${g.torque} vs CPU ${c.torque}`).toBeLessThan(1e-3);
    // A pair exactly at r = h may round either way in f32 on the two sides.
    expect(c.contacts).toBeGreaterThan(20);
    expect(Math.abs(g.contacts - c.contacts), `GPU ${g.contacts} vs CPU ${c.contacts}`).toBeLessThanOrEqual(
      Math.max(1, 0.005 * c.contacts),
    );
  });

  it(`carries MAX_GPU_BODIES (${MAX_GPU_BODIES}) held bodies, each force as the CPU's (1e-3), and refuses one more`, async () => {
    const d = 0.01;
    const W = 0.16;
    const bodies = Array.from({ length: MAX_GPU_BODIES }, (_, k) => ({
      shape: 'sphere' as const,
      radius: 0.012,
      density: 700,
      position: [0.02 + 0.04 * (k % 4), 0.06 + 0.01 * (k % 3), 0.02 + 0.04 * Math.floor(k / 4)] as [
        number,
        number,
        number,
      ],
      fixed: true,
    }));
    const scene = (count: number) =>
      parseScene({
        domain: { min: [0, 0, 0], max: [W, W + 0.04, W] },
        spacing: d,
        fluid: [{ min: [0, 0, 0], max: [W, W, W] }],
        bodies: bodies.slice(0, count),
        params: { timeStep: 2.5e-4 },
        duration: 1,
        recordEvery: 1,
      });
    const setup = buildScene(scene(MAX_GPU_BODIES));
    // Moving, so each feels the viscous force even where the lattice's pressure is still zero.
    setup.bodies!.forEach((b, k) => (b.velocity = [0.1, -0.05, 0.01 * k]));
    const cpu = new CpuSolver(setup);
    const gpu = await GpuSolver.create(await testGpu(), setup);
    solvers.push(gpu);
    cpu.updateForces();
    gpu.updateForces();
    await gpu.finish();
    const c = cpu.bodyForces();
    const g = gpu.bodyForces();
    const relative = (a: number[], b: number[]): number =>
      Math.hypot(...a.map((v, i) => v - b[i])) / Math.hypot(...b);
    for (let k = 0; k < MAX_GPU_BODIES; k++) {
      expect(Math.hypot(...c[k].force), `body ${k}`).toBeGreaterThan(1e-4);
      expect(
        relative(g[k].force, c[k].force),
        `body ${k}: GPU ${g[k].force} vs CPU ${c[k].force}`,
      ).toBeLessThan(1e-3);
    }
    // bodyForces.wgsl sizes its per-thread sums by its own MAX_BODIES: it must be the TS limit.
    const wgsl = readFileSync(
      new URL('../../../../src/fluid/gpu/shaders/bodyForces.wgsl', import.meta.url),
      'utf8',
    );
    expect(Number(/const MAX_BODIES: u32 = (\d+)u;/.exec(wgsl)?.[1])).toBe(MAX_GPU_BODIES);
    const tooMany = buildScene({
      ...scene(MAX_GPU_BODIES),
      bodies: [...bodies, { ...bodies[0], position: [0.08, 0.08, 0.08] }],
    });
    await expect(GpuSolver.create(await testGpu(), tooMany)).rejects.toThrow(/exceed the GPU solver's 16/);
  });

  it('a free 700 kg/m³ sphere dropped in: its height follows the CPU twin within 0.1·d for 0.1 s (forces read back ≤ 2 steps late)', async () => {
    const scene = poolWithSphere(700, false);
    const setup = buildScene(scene);
    const cpu = new CpuSolver(setup);
    const gpu = await GpuSolver.create(await testGpu(), setup);
    solvers.push(gpu);
    let worst = 0;
    for (let s = 0; s < 400; s++) {
      cpu.step();
      gpu.step();
      await gpu.finish();
      worst = Math.max(worst, Math.abs(gpu.bodies[0].position[1] - cpu.bodies[0].position[1]));
    }
    const moved = Math.abs(cpu.bodies[0].position[1] - scene.bodies![0].position[1]);
    console.log(
      `sphere moved ${(moved / scene.spacing).toFixed(2)}·d; GPU–CPU height at most ${(worst / scene.spacing).toFixed(4)}·d`,
    );
    expect(moved).toBeGreaterThan(0.2 * scene.spacing);
    expect(worst).toBeLessThan(0.1 * scene.spacing);
  }, 300_000);
});

describe('GPU open domains match the CPU reference', () => {
  it('particles leaving through an open face re-enter at the respawn slots, as on the CPU', async () => {
    const d = 0.02;
    const setup = buildScene(
      parseScene({
        domain: { min: [0, 0, 0], max: [0.32, 0.4, 0.1], open: ['+x'] },
        spacing: d,
        fluid: [{ min: [0, 0, 0], max: [0.3, 0.2, 0.1] }],
        initialVelocity: [2, 0, 0],
        params: { timeStep: 5e-4 },
        duration: 1,
        recordEvery: 1,
      }),
    );
    const cpu = new CpuSolver(setup);
    const gpu = await GpuSolver.create(await testGpu(), setup);
    for (let s = 0; s < 60; s++) {
      cpu.step();
      gpu.step();
    }
    await gpu.finish();
    const state = await gpu.readState();
    expect(cpu.recycled).toBeGreaterThan(10);
    expect(state.stats.recycled).toBe(cpu.recycled);
    // Within a step the GPU hands respawn slots out in atomic order, so compare the set of
    // positions: each axis's sorted coordinates, element by element.
    let worst = 0;
    for (let a = 0; a < 3; a++) {
      const sorted = (p: Float32Array): Float32Array =>
        Float32Array.from({ length: p.length / 4 }, (_, i) => p[4 * i + a]).sort();
      const g = sorted(state.positions);
      const c = sorted(cpu.positions);
      for (let k = 0; k < g.length; k++) worst = Math.max(worst, Math.abs(g[k] - c[k]));
    }
    expect(worst / d).toBeLessThan(0.05);
    gpu.dispose();
  });
});

describe('GPU emitters match the CPU reference', () => {
  it('a nozzle emits the same number of particles, and lifts as much water above the surface, as on the CPU', async () => {
    const d = 0.02;
    const setup = buildScene(
      parseScene({
        domain: { min: [0, 0, 0], max: [0.3, 0.5, 0.3] },
        spacing: d,
        fluid: [{ min: [0, 0, 0], max: [0.3, 0.1, 0.3] }],
        emitters: [
          {
            position: [0.15, 0, 0.15],
            direction: [0, 1, 0],
            radius: 0.05,
            speed: 1.5,
            sink: { min: [0, 0, 0], max: [0.3, 0.1, 0.06] },
          },
        ],
        params: { timeStep: 5e-4 },
        duration: 1,
        recordEvery: 1,
      }),
    );
    const cpu = new CpuSolver(setup);
    const gpu = await GpuSolver.create(await testGpu(), setup);
    for (let s = 0; s < 160; s++) {
      cpu.step();
      gpu.step();
    }
    await gpu.finish();
    const state = await gpu.readState();
    expect(cpu.emitters[0].emitted).toBeGreaterThan(100);
    expect(state.stats.emitted).toBe(cpu.emitters[0].emitted);
    const lifted = (positions: Float32Array): number => {
      let n = 0;
      for (let i = 0; i < positions.length / 4; i++) if (positions[4 * i + 1] > 0.13) n++;
      return n;
    };
    const onCpu = lifted(cpu.positions);
    const onGpu = lifted(state.positions);
    console.log(`emitted ${state.stats.emitted}; particles above the surface: CPU ${onCpu}, GPU ${onGpu}`);
    expect(onCpu).toBeGreaterThan(20);
    expect(Math.abs(onGpu - onCpu) / onCpu).toBeLessThan(0.1);
    gpu.dispose();
  });
});
