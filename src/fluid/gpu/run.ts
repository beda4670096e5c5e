import { FluidUnstableError } from '../cpuSolver';
import { countNonFinite } from '../diagnostics';
import { SeriesRecorder, type RunOptions, type SimulationResult } from '../run';
import { buildScene, type SceneDescription } from '../scene';
import type { SortMethod } from './cellSorts';
import type { GpuContext } from './context';
import { GpuSolver } from './gpuSolver';

export interface GpuRunOptions extends RunOptions {
  /** Neighbour sort (default counting). */
  sort?: SortMethod;
  /** A device to reuse; default: createNodeGpu() (Node), disposed at the end. */
  context?: GpuContext;
}

/**
 * runSceneOnCpu on the GPU solver: the same scene, the same recorded series and result format
 * (solver: 'gpu'). Each recorded frame reads the state back (asynchronously, off the step path).
 * Differences from the CPU run: the adaptive dt uses v_max/a_max read back one to two steps
 * late; nsPerParticleStep and timings.restMs are wall time of the whole GPU step (no split into
 * neighbour search and the rest, timings.neighbourSearchMs = 0); a blow-up is reported once its
 * non-finite count has been read back rather than at the very step.
 */
export async function runSceneOnGpu(
  scene: SceneDescription,
  options: GpuRunOptions = {},
): Promise<SimulationResult> {
  const setup = options.setup ?? buildScene(scene, options);
  const ownContext = !options.context;
  const ctx = options.context ?? (await (await import('./node')).createNodeGpu());
  const solver = await GpuSolver.create(ctx, setup, { sort: options.sort });
  const recorder = new SeriesRecorder(scene, solver);
  let nonFiniteInState = 0;
  const record = async (): Promise<void> => {
    const state = await solver.readState();
    const { counts } = await solver.readNeighbourCounts();
    recorder.record(solver.time, state, counts);
    nonFiniteInState = countNonFinite(state);
  };

  const frames = Math.round(scene.duration / scene.recordEvery);
  const started = performance.now();
  let solveMs = 0;
  let error: string | undefined;
  try {
    solver.updateForces();
    await record();
    for (let f = 1; f <= frames; f++) {
      const target = Math.min(scene.duration, f * scene.recordEvery);
      const t0 = performance.now();
      await solver.advance(target - solver.time);
      await solver.finish();
      solveMs += performance.now() - t0;
      solver.updateForces(); // densities and pressures of the recorded state
      await record();
      if (nonFiniteInState > 0) throw new FluidUnstableError(solver.stepCount, nonFiniteInState);
      options.onProgress?.(f / frames);
    }
  } catch (e) {
    if (!(e instanceof FluidUnstableError)) throw e;
    error = e.message;
  }
  const finalState = await solver.readState();
  const wallSeconds = (performance.now() - started) / 1000;
  const steps = solver.stepCount;
  const result: SimulationResult = {
    name: scene.name,
    solver: 'gpu',
    particleCount: solver.count,
    boundaryParticleCount: solver.boundaryCount,
    steps,
    simulatedSeconds: solver.time,
    wallSeconds,
    nsPerParticleStep: steps > 0 ? (solveMs * 1e6) / (steps * solver.count) : 0,
    timings: { neighbourSearchMs: 0, restMs: solveMs },
    meanNeighbours: recorder.meanNeighbours,
    params: solver.params,
    series: recorder.series,
    nonFinite: finalState.stats.nonFinite + countNonFinite(finalState),
    escaped: finalState.stats.escaped,
    error,
  };
  solver.dispose();
  if (ownContext) ctx.device.destroy();
  return result;
}
