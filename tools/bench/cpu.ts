import { CpuSolver } from '../../src/fluid/cpuSolver';
import type { KernelChoice } from '../../src/fluid/wasm/wasmKernels';
import { buildScene, parseScene, type SceneDescription } from '../../src/fluid/scene';
import { bruteForceNeighbours } from '../../testing/bruteForce';
import { mean, printTable } from './machine';

/** A 0.5 × 0.8 × 0.5 m column in a 1 m box at the largest spacing that gives at least `target` particles. */
export function columnScene(target: number): SceneDescription {
  let spacing = Math.cbrt((0.5 * 0.8 * 0.5) / target);
  let scene = column(spacing);
  while (buildScene(scene).positions.length / 4 < target) {
    spacing *= 0.99;
    scene = column(spacing);
  }
  return scene;
}

function column(spacing: number): SceneDescription {
  return parseScene({
    name: `column-${spacing.toFixed(5)}`,
    domain: { min: [0, 0, 0], max: [1, 1, 1] },
    spacing,
    fluid: [{ min: [0, 0, 0], max: [0.5, 0.8, 0.5] }],
    jitter: 0.05,
    duration: 1,
    recordEvery: 1,
  });
}

export interface CpuTiming {
  kernels: 'js' | 'wasm';
  particles: number;
  steps: number;
  /** The median step (ms). */
  msPerStep: number;
  neighbourMsPerStep: number;
  restMsPerStep: number;
  nsPerParticleStep: number;
  cpuNsPerParticleStep: number;
  meanNeighbours: number;
  /** Wall time per step over particles × mean neighbours (itself included). */
  nsPerNeighbour: number;
}

/** The two CPU kernels, named as the tables name them. */
export const KERNELS: readonly ('js' | 'wasm')[] = ['js', 'wasm'];
const KERNEL_NAMES = { js: 'TS', wasm: 'WASM SIMD' };

/** Times `steps` solver steps after two warm-up steps (the JIT's first compile is not what we measure). */
export function timeCpuSolver(
  scene: SceneDescription,
  steps: number,
  kernels: KernelChoice = 'auto',
): CpuTiming {
  return timeCpuSolvers(scene, steps, [kernels])[0];
}

/**
 * Times solvers on the same scene, one per kernel choice, their steps interleaved (one step of each
 * in turn), so a burst of another process's load falls on all of them alike and their ratio holds.
 * Each reports its median step, not the mean: a burst inflates a few steps.
 */
export function timeCpuSolvers(
  scene: SceneDescription,
  steps: number,
  kernels: readonly KernelChoice[],
): CpuTiming[] {
  const setup = buildScene(scene);
  const solvers = kernels.map((k) => new CpuSolver({ ...setup, kernels: k }));
  for (const solver of solvers) {
    solver.step();
    solver.step();
    solver.timings.neighbourSearchMs = 0;
    solver.timings.restMs = 0;
  }
  const stepMs = solvers.map((): number[] => []);
  const cpuMicros = solvers.map(() => 0);
  for (let s = 0; s < steps; s++) {
    solvers.forEach((solver, k) => {
      const cpu0 = process.cpuUsage();
      const t0 = performance.now();
      solver.step();
      stepMs[k].push(performance.now() - t0);
      const cpu = process.cpuUsage(cpu0);
      cpuMicros[k] += cpu.user + cpu.system;
    });
  }
  return solvers.map((solver, k) => {
    const times = stepMs[k].sort((a, b) => a - b);
    const medianMs = (times[(steps - 1) >> 1] + times[steps >> 1]) / 2;
    const { neighbourSearchMs, restMs } = solver.timings;
    solver.updateForces(); // for the neighbour count only, after the timed steps
    const n = solver.count;
    const meanNeighbours = mean(solver.neighbourCounts());
    return {
      kernels: solver.kernelBackend,
      particles: n,
      steps,
      msPerStep: medianMs,
      neighbourMsPerStep: neighbourSearchMs / steps,
      restMsPerStep: restMs / steps,
      nsPerParticleStep: (medianMs * 1e6) / n,
      cpuNsPerParticleStep: (cpuMicros[k] * 1e3) / (steps * n),
      meanNeighbours,
      nsPerNeighbour: (medianMs * 1e6) / (n * meanNeighbours),
    };
  });
}

/** Brute-force O(n²) neighbour search time (ms), where it finishes in reasonable time. */
export function timeBruteForce(scene: SceneDescription, maxParticles: number): number | null {
  const setup = buildScene(scene);
  const n = setup.positions.length / 4;
  if (n > maxParticles) return null;
  const t0 = performance.now();
  bruteForceNeighbours(setup.positions, n, setup.params.smoothingRadius, true);
  return performance.now() - t0;
}

export function runCpuBenchmark(quick: boolean): void {
  const sizes: [number, number][] = quick
    ? [[8_000, 10]]
    : [
        [8_000, 40],
        [32_000, 20],
        [130_000, 8],
      ];
  const rows: (string | number)[][] = [];
  const perParticle: number[] = [];
  const speedups: string[] = [];
  for (const [target, steps] of sizes) {
    const scene = columnScene(target);
    const brute = timeBruteForce(scene, 40_000);
    const timings = timeCpuSolvers(scene, steps, KERNELS);
    perParticle.push(timings[0].nsPerParticleStep);
    for (const t of timings) {
      rows.push([
        KERNEL_NAMES[t.kernels],
        t.particles,
        t.meanNeighbours.toFixed(1),
        t.msPerStep.toFixed(1),
        t.neighbourMsPerStep.toFixed(2),
        t.restMsPerStep.toFixed(1),
        t.nsPerParticleStep.toFixed(0),
        t.cpuNsPerParticleStep.toFixed(0),
        t.nsPerNeighbour.toFixed(1),
        t.kernels === 'js' ? '1.00×' : `${(timings[0].msPerStep / t.msPerStep).toFixed(2)}×`,
        brute === null ? 'n/a (O(n²))' : brute.toFixed(0),
        brute === null ? '' : `${(brute / t.neighbourMsPerStep).toFixed(0)}×`,
      ]);
    }
    speedups.push(`${timings[0].particles}: ${(timings[0].msPerStep / timings[1].msPerStep).toFixed(2)}×`);
  }
  console.log(
    '\nCPU solver (one thread), a settling water column, h = 1.9·d: TypeScript and WASM SIMD kernels',
  );
  printTable(
    [
      'kernels',
      'particles',
      'neighbours',
      'ms/step',
      'search ms',
      'rest ms',
      'ns/p/step',
      'cpu ns/p/step',
      'ns/neighbour',
      'speed-up',
      'brute-force search ms',
      'brute/grid',
    ],
    rows,
  );
  console.log(`whole step, WASM over TS: ${speedups.join(', ')}`);
  if (perParticle.length > 1) {
    const base = perParticle[0];
    console.log(
      `TS ns per particle-step relative to the smallest size: ${perParticle.map((v) => (v / base).toFixed(2)).join(', ')}`,
    );
  }
}

/** A pool of at least `target` particles, 4 sphere radii wide and deep, with or without a 700 kg/m³ sphere afloat. */
export function poolScene(target: number, withSphere: boolean): SceneDescription {
  // Pool W × W/2 × W, sphere radius W/8: particles ≈ W³/2 / d³.
  let spacing = Math.cbrt(0.5 / target);
  const make = (d: number): SceneDescription =>
    parseScene({
      name: `pool-${d.toFixed(5)}${withSphere ? '-sphere' : ''}`,
      domain: { min: [0, 0, 0], max: [1, 0.75, 1] },
      spacing: d,
      fluid: [{ min: [0, 0, 0], max: [1, 0.5, 1] }],
      bodies: withSphere
        ? [{ shape: 'sphere', radius: 0.125, density: 700, position: [0.5, 0.5 + 0.125 * 0.2, 0.5] }]
        : [],
      duration: 1,
      recordEvery: 1,
    });
  let scene = make(spacing);
  while (buildScene(scene, { balanceAtWalls: false }).positions.length / 4 < target) {
    spacing *= 0.99;
    scene = make(spacing);
  }
  return scene;
}

/** The pool with a floating sphere beside the same pool without it: the bodies' share of a step. */
export function runBodiesBenchmark(quick: boolean): void {
  const sizes: [number, number][] = quick
    ? [[32_000, 3]]
    : [
        [32_000, 10],
        [128_000, 4],
      ];
  const rows: (string | number)[][] = [];
  for (const [target, steps] of sizes) {
    const plainScene = poolScene(target, false);
    const sphereScene = poolScene(target, true);
    const plains = timeCpuSolvers(plainScene, steps, KERNELS);
    const spheres = timeCpuSolvers(sphereScene, steps, KERNELS);
    const jsMs = spheres[0].msPerStep;
    for (let k = 0; k < KERNELS.length; k++) {
      const plain = plains[k];
      const sphere = spheres[k];
      rows.push([
        KERNEL_NAMES[sphere.kernels],
        sphere.particles,
        sphere.meanNeighbours.toFixed(1),
        plain.msPerStep.toFixed(1),
        sphere.msPerStep.toFixed(1),
        (sphere.msPerStep - plain.msPerStep).toFixed(1),
        `${(((sphere.msPerStep - plain.msPerStep) / sphere.msPerStep) * 100).toFixed(1)}%`,
        sphere.nsPerParticleStep.toFixed(0),
        sphere.nsPerNeighbour.toFixed(1),
        `${(jsMs / sphere.msPerStep).toFixed(2)}×`,
      ]);
    }
  }
  console.log(
    '\nA pool with a 700 kg/m³ sphere afloat (radius = pool width / 8), against the same pool without it',
  );
  printTable(
    [
      'kernels',
      'particles',
      'neighbours',
      'ms/step no body',
      'ms/step sphere',
      'bodies ms',
      'bodies share',
      'ns/p/step',
      'ns/neighbour',
      'speed-up (sphere)',
    ],
    rows,
  );
}

/** NVIDIA Warp's example_sph.py parameters (scenes/warp-example-sph.json), beside Warp's CPU figure. */
export function runWarpComparison(warpScene: SceneDescription, steps: number): void {
  const t = timeCpuSolver(warpScene, steps);
  console.log('\nWarp example_sph.py parameters (unitless; h = spacing = 0.8, dt = 0.008)');
  printTable(
    ['solver', 'particles', 'neighbours', 'µs/p/substep', 'cpu µs/p/substep'],
    [
      [
        'ours (CPU, 1 thread)',
        t.particles,
        t.meanNeighbours.toFixed(1),
        (t.nsPerParticleStep / 1000).toFixed(3),
        (t.cpuNsPerParticleStep / 1000).toFixed(3),
      ],
      ['Warp CPU backend (issue 2, same kind of machine)', '8.8k–62.5k', '?', '1.35', ''],
    ],
  );
  console.log(
    `ratio Warp / ours: ${(1350 / t.nsPerParticleStep).toFixed(2)}× (above 1 means ours is faster)`,
  );
}
