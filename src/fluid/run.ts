import { CpuSolver, FluidUnstableError, type FluidSetup } from './cpuSolver';
import { countNonFinite, densityErrors, frontX, kineticEnergy, probePressure } from './diagnostics';
import { buildScene, type BuildOptions, type SceneDescription } from './scene';

/** The result format of `npm run sim` (docs/scene-format.md). */
export interface SimulationResult {
  name?: string;
  solver: 'cpu' | 'gpu';
  particleCount: number;
  boundaryParticleCount: number;
  steps: number;
  simulatedSeconds: number;
  wallSeconds: number;
  /** Solver time (sort + forces + integration, no recording) per particle per step. */
  nsPerParticleStep: number;
  /** Solver time split: neighbour search (sort + reorder) and everything else (ms, whole run). */
  timings: { neighbourSearchMs: number; restMs: number };
  /** Mean fluid neighbours within h (itself included) over the recorded frames. */
  meanNeighbours: number;
  params: CpuSolver['params'];
  series: {
    t: number[];
    frontX: number[];
    kineticEnergy: number[];
    densityErrorMax: number[];
    densityErrorMean: number[];
    /** One array per probe, in the order of the scene's probes.pressure; null where the probe was in air. */
    pressure: (number | null)[][];
  };
  nonFinite: number;
  escaped: number;
  /** Set when the run stopped early (the fluid went unstable). */
  error?: string;
}

export interface RunOptions extends BuildOptions {
  /** The scene already built (e.g. to validate it before showing progress); built here when absent. */
  setup?: FluidSetup;
  /** Called after each recorded frame with the fraction done. */
  onProgress?: (fraction: number) => void;
}

/** Runs a scene on the CPU reference solver and records the series the result format names. */
export function runSceneOnCpu(scene: SceneDescription, options: RunOptions = {}): SimulationResult {
  const setup = options.setup ?? buildScene(scene, options);
  const solver = new CpuSolver(setup);
  const probes = scene.probes?.pressure ?? [];
  const series: SimulationResult['series'] = {
    t: [],
    frontX: [],
    kineticEnergy: [],
    densityErrorMax: [],
    densityErrorMean: [],
    pressure: probes.map(() => []),
  };
  let neighbourSum = 0;
  let neighbourSamples = 0;
  const record = (): void => {
    const errors = densityErrors(solver, solver.params.restDensity);
    series.t.push(solver.time);
    series.frontX.push(frontX(solver));
    series.kineticEnergy.push(kineticEnergy(solver, solver.params.particleMass));
    series.densityErrorMax.push(errors.max);
    series.densityErrorMean.push(errors.mean);
    probes.forEach((p, k) => {
      const value = probePressure(solver, solver.grid, solver.kernels.h2, p);
      series.pressure[k].push(Number.isFinite(value) ? value : null);
    });
    const counts = solver.neighbourCounts();
    for (let i = 0; i < counts.length; i++) neighbourSum += counts[i];
    neighbourSamples += counts.length;
  };

  const frames = Math.round(scene.duration / scene.recordEvery);
  const started = performance.now();
  let error: string | undefined;
  solver.updateForces();
  record();
  try {
    for (let f = 1; f <= frames; f++) {
      const target = Math.min(scene.duration, f * scene.recordEvery);
      solver.advance(target - solver.time);
      solver.updateForces(); // densities and pressures of the recorded state
      record();
      options.onProgress?.(f / frames);
    }
  } catch (e) {
    if (!(e instanceof FluidUnstableError)) throw e;
    error = e.message;
  }
  const wallSeconds = (performance.now() - started) / 1000;
  const steps = solver.stepCount;
  return {
    name: scene.name,
    solver: 'cpu',
    particleCount: solver.count,
    boundaryParticleCount: solver.boundaryCount,
    steps,
    simulatedSeconds: solver.time,
    wallSeconds,
    nsPerParticleStep:
      steps > 0
        ? ((solver.timings.neighbourSearchMs + solver.timings.restMs) * 1e6) / (steps * solver.count)
        : 0,
    timings: { ...solver.timings },
    meanNeighbours: neighbourSamples > 0 ? neighbourSum / neighbourSamples : 0,
    params: solver.params,
    series,
    nonFinite: solver.nonFinite + countNonFinite(solver),
    escaped: solver.escaped,
    error,
  };
}
