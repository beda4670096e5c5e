import { CpuSolver, FluidUnstableError, type FluidSetup } from './cpuSolver';
import {
  countNonFinite,
  densityErrors,
  frontPercentile,
  frontX,
  kineticEnergy,
  probePressure,
  type SortedFluidState,
} from './diagnostics';
import type { GridGeometry } from './grid';
import type { FluidParams } from './params';
import type { Vec3 } from '../core/vec';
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
    /** Largest x of any particle (follows single droplets thrown ahead). */
    frontX: number[];
    /** 99th percentile of the particles' x: the surge's leading edge, as Martin & Moyce measured it. */
    frontX99: number[];
    /** Fluid particles in the domain (conserved: emitters and open faces recycle, never add or drop). */
    particleCount: number[];
    /** Per body, per record: pose, velocity, and the fluid's force and torque on it. */
    bodies: BodySeries[];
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

export interface BodySeries {
  position: Vec3[];
  velocity: Vec3[];
  force: Vec3[];
  torque: Vec3[];
}

/** What a recorder needs of a solver: its parameters and the grid its state is sorted on. */
interface RecordedSolver {
  params: FluidParams;
  grid: GridGeometry;
  kernels: { h2: number };
  bodies?: readonly { position: Vec3; velocity: Vec3; force: Vec3; torque: Vec3 }[];
}

/** Records the result series of one run, for either solver, from sorted states. */
export class SeriesRecorder {
  readonly series: SimulationResult['series'];
  private readonly probes: Vec3[];
  private neighbourSum = 0;
  private neighbourSamples = 0;

  constructor(
    scene: SceneDescription,
    private readonly solver: RecordedSolver,
  ) {
    this.probes = (scene.probes?.pressure ?? []) as Vec3[];
    this.series = {
      t: [],
      frontX: [],
      frontX99: [],
      particleCount: [],
      bodies: (solver.bodies ?? []).map(() => ({ position: [], velocity: [], force: [], torque: [] })),
      kineticEnergy: [],
      densityErrorMax: [],
      densityErrorMean: [],
      pressure: this.probes.map(() => []),
    };
  }

  /** One frame: `state` must hold densities and pressures of its positions. */
  record(time: number, state: SortedFluidState, neighbourCounts: Uint32Array): void {
    const { params, grid, kernels } = this.solver;
    const errors = densityErrors(state, params.restDensity);
    this.series.t.push(time);
    this.series.frontX.push(frontX(state));
    this.series.frontX99.push(frontPercentile(state, 0.99));
    this.series.particleCount.push(state.count);
    this.solver.bodies?.forEach((b, k) => {
      const series = this.series.bodies[k];
      series.position.push([...b.position]);
      series.velocity.push([...b.velocity]);
      series.force.push([...b.force]);
      series.torque.push([...b.torque]);
    });
    this.series.kineticEnergy.push(kineticEnergy(state, params.particleMass));
    this.series.densityErrorMax.push(errors.max);
    this.series.densityErrorMean.push(errors.mean);
    this.probes.forEach((p, k) => {
      const value = probePressure(state, grid, kernels.h2, p);
      this.series.pressure[k].push(Number.isFinite(value) ? value : null);
    });
    for (let i = 0; i < neighbourCounts.length; i++) this.neighbourSum += neighbourCounts[i];
    this.neighbourSamples += neighbourCounts.length;
  }

  /** Mean fluid neighbours within h (itself included) over the recorded frames. */
  get meanNeighbours(): number {
    return this.neighbourSamples > 0 ? this.neighbourSum / this.neighbourSamples : 0;
  }
}

/** Runs a scene on the CPU reference solver and records the series the result format names. */
export function runSceneOnCpu(scene: SceneDescription, options: RunOptions = {}): SimulationResult {
  const setup = options.setup ?? buildScene(scene, options);
  const solver = new CpuSolver(setup);
  const recorder = new SeriesRecorder(scene, solver);
  const record = (): void => recorder.record(solver.time, solver, solver.neighbourCounts());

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
    meanNeighbours: recorder.meanNeighbours,
    params: solver.params,
    series: recorder.series,
    nonFinite: solver.nonFinite + countNonFinite(solver),
    escaped: solver.escaped,
    error,
  };
}
