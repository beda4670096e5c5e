import { afterAll, describe, expect, it } from 'vitest';
import { CpuSolver } from '../../../../src/fluid/cpuSolver';
import {
  DiffuseKind,
  DiffuseParticles,
  resolveDiffuseParams,
  type DiffuseCounts,
  type DiffuseParams,
} from '../../../../src/fluid/diffuse';
import { GpuDiffuse } from '../../../../src/fluid/gpu/gpuDiffuse';
import { GpuSolver } from '../../../../src/fluid/gpu/gpuSolver';
import { buildScene, parseScene, type SceneDescription } from '../../../../src/fluid/scene';
import { testGpu } from './gpuContext';
import type { Vec3 } from '../../../../src/core/vec';

const d = 0.02;
const G = 9.81;

/**
 * A pool 10 × 4 × 10 spacings (400 particles), and with `drop` a 4³ block of water 0.12 m above
 * it. SwiftShader takes ~30 ms a step at 1,000 particles, so the scene is small and its speed of
 * sound set for the 0.2 m it holds at most (c = 10·√(2g·0.2) = 20 m/s), not the block's top.
 */
function poolScene(drop: boolean): SceneDescription {
  return parseScene({
    domain: { min: [0, 0, 0], max: [0.2, 0.3, 0.2] },
    spacing: d,
    fluid: [
      { min: [0, 0, 0], max: [0.2, 0.08, 0.2] },
      ...(drop ? [{ min: [0.06, 0.2, 0.06] as Vec3, max: [0.14, 0.28, 0.14] as Vec3 }] : []),
    ],
    params: { stiffness: 400 },
    duration: 1,
    recordEvery: 1,
  });
}

/**
 * Rates 5× the defaults: the same on both solvers, so the comparison holds, with more particles to
 * compare than a 64-particle splash spawns at the game's rates.
 */
const RATES: Partial<DiffuseParams> = { trappedAirRate: 1000, waveCrestRate: 1000 };

interface Pair {
  cpu: CpuSolver;
  gpu: GpuSolver;
  cpuDiffuse: DiffuseParticles;
  gpuDiffuse: GpuDiffuse;
}

describe('GpuDiffuse against the CPU reference (DiffuseParticles)', () => {
  const owned: { dispose(): void }[] = [];
  afterAll(() => owned.reverse().forEach((o) => o.dispose()));

  async function pair(scene: SceneDescription): Promise<Pair> {
    const setup = buildScene(scene);
    const cpu = new CpuSolver(setup);
    const gpu = await GpuSolver.create(await testGpu(), setup);
    const params = resolveDiffuseParams(d, cpu.count, RATES);
    const gpuDiffuse = await GpuDiffuse.create(await testGpu(), gpu, params);
    owned.push(gpu, gpuDiffuse);
    return { cpu, gpu, cpuDiffuse: new DiffuseParticles(params), gpuDiffuse };
  }

  /** Both fluids and both diffuse systems stepped with the CPU's dt until `until`. */
  async function run(p: Pair, until: number): Promise<void> {
    while (p.cpu.time < until - 1e-9) {
      const dt = p.cpu.step();
      p.cpuDiffuse.step(p.cpu, dt);
      p.gpu.step(dt);
      p.gpuDiffuse.step(dt);
      await p.gpu.awaitStats(1); // keeps SwiftShader's queue short; a game tick never waits
    }
  }

  const describeCounts = (c: DiffuseCounts): string =>
    `${c.spawned} spawned, ${c.spray} spray, ${c.foam} foam, ${c.bubbles} bubbles`;

  it('still water: none on either', async () => {
    const p = await pair(poolScene(false));
    await run(p, 0.25);
    const gpuCounts = await p.gpuDiffuse.readCounts();
    console.log(`still: CPU ${describeCounts(p.cpuDiffuse.counts())}; GPU ${describeCounts(gpuCounts)}`);
    expect(p.cpuDiffuse.counts().spawned).toBe(0);
    expect(gpuCounts.spawned).toBe(0);
    // Asked for, the counts also come back without waiting, with the steps they end.
    p.gpuDiffuse.requestCounts();
    p.gpuDiffuse.step(1e-3);
    await p.gpuDiffuse.awaitCounts();
    expect(p.gpuDiffuse.latestCounts?.step).toBe(p.gpuDiffuse.stepCount);
  });

  it('a splash: counts of the same order (within a factor 2) on both, every live slot classified', async () => {
    const p = await pair(poolScene(true));
    await run(p, 0.3);
    const cpuCounts = p.cpuDiffuse.counts();
    const gpuCounts = await p.gpuDiffuse.readCounts();
    const { velocities } = await p.gpuDiffuse.readParticles();
    let gpuLive = 0;
    for (let s = 0; s < p.gpuDiffuse.capacity; s++) if (velocities[4 * s + 3] !== DiffuseKind.none) gpuLive++;
    console.log(`splash at 0.3 s: CPU ${describeCounts(cpuCounts)}; GPU ${describeCounts(gpuCounts)}`);
    // The two fluids start alike but part after the impact (float order, the emit/claim order), and
    // each spawn is a threshold of them: the counts agree as statistics, not bit for bit. A factor 2
    // leaves room for that (measured: 153 against 150–152) and still fails if the trapped-air term,
    // the kinetic weight or a class went missing on one side (wave crests: the next test).
    expect(cpuCounts.spawned).toBeGreaterThan(50);
    const ratio = gpuCounts.spawned / cpuCounts.spawned;
    expect(ratio).toBeGreaterThan(0.5);
    expect(ratio).toBeLessThan(2);
    const cpuLive = cpuCounts.spray + cpuCounts.foam + cpuCounts.bubbles;
    expect(gpuCounts.spray + gpuCounts.foam + gpuCounts.bubbles).toBe(gpuLive);
    expect(gpuLive / cpuLive).toBeGreaterThan(0.5);
    expect(gpuLive / cpuLive).toBeLessThan(2);
    // The classes too (the splash throws no spray at this resolution: both have none).
    expect(gpuCounts.spray).toBe(cpuCounts.spray);
    for (const kind of ['foam', 'bubbles'] as const) {
      expect(cpuCounts[kind], kind).toBeGreaterThan(20);
      expect(gpuCounts[kind] / cpuCounts[kind], kind).toBeGreaterThan(0.5);
      expect(gpuCounts[kind] / cpuCounts[kind], kind).toBeLessThan(2);
    }
  });

  it('wave crests alone, from the same state: a rising block spawns at its crests alike on both (within 5%)', async () => {
    // The splash above spawns by trapped air only (measured: k_wc = 0 leaves its 153 unchanged).
    // A free block of 6³ particles thrown up at 1.5 m/s has crests at its top edges (v̂·n̂ = 0.98),
    // its velocity is uniform (no trapped air), and in free flight both fluids stay alike.
    const scene = parseScene({
      domain: { min: [0, 0, 0], max: [0.2, 0.3, 0.2] },
      spacing: d,
      fluid: [{ min: [0.04, 0.06, 0.04], max: [0.16, 0.18, 0.16] }],
      initialVelocity: [0.3, 1.5, 0],
      params: { stiffness: 400 },
      duration: 1,
      recordEvery: 1,
    });
    const setup = buildScene(scene);
    const cpu = new CpuSolver(setup);
    const gpu = await GpuSolver.create(await testGpu(), setup);
    const params = resolveDiffuseParams(d, cpu.count, {
      trappedAirRate: 0,
      waveCrestRate: 20000,
      waveCrestMin: 0.2,
      waveCrestMax: 2,
    });
    const gpuDiffuse = await GpuDiffuse.create(await testGpu(), gpu, params);
    owned.push(gpu, gpuDiffuse);
    const cpuDiffuse = new DiffuseParticles(params);
    await run({ cpu, gpu, cpuDiffuse, gpuDiffuse }, 5 * 7.06e-4);
    const [cpuSpawned, gpuSpawned] = [cpuDiffuse.counts().spawned, (await gpuDiffuse.readCounts()).spawned];
    console.log(
      `rising block, wave crests only, ${cpuDiffuse.stepCount} steps: CPU ${cpuSpawned}, GPU ${gpuSpawned} spawned`,
    );
    expect(cpuSpawned).toBeGreaterThan(100);
    // The same state and the same draws: only particles whose n + u sits within float rounding of
    // an integer can differ.
    expect(Math.abs(gpuSpawned - cpuSpawned)).toBeLessThanOrEqual(0.05 * cpuSpawned);
  });

  it('spray with no fluid near follows the ballistic parabola on the GPU too', async () => {
    const p = await pair(poolScene(false));
    p.cpu.step();
    p.gpu.step(p.cpu.lastTimeStep);
    const x0: Vec3 = [0.1, 0.2, 0.1];
    const v0: Vec3 = [0.2, 0.6, -0.1];
    p.gpuDiffuse.place(0, x0, v0, 1);
    const dt = 1 / 240;
    const steps = 48;
    for (let n = 0; n < steps; n++) p.gpuDiffuse.step(dt);
    const { positions, velocities } = await p.gpuDiffuse.readParticles();
    const t = steps * dt;
    const expected = [x0[0] + v0[0] * t, x0[1] + v0[1] * t - 0.5 * G * t * t, x0[2] + v0[2] * t];
    const worst = Math.max(...[0, 1, 2].map((a) => Math.abs(positions[a] - expected[a])));
    console.log(`GPU ballistic spray: ${worst.toExponential(2)} m from the parabola after ${t.toFixed(2)} s`);
    expect(velocities[3]).toBe(DiffuseKind.spray);
    // f32 arithmetic: each step rounds x + v dt + g dt²/2 by a few ulps of 0.3 m (3e-8 m each).
    expect(worst).toBeLessThan(steps * 4 * 3e-8);
    expect(velocities[1]).toBeCloseTo(v0[1] - G * t, 5);
  });
});
