import type { AbstractEngine } from '@babylonjs/core/Engines/abstractEngine';
import type { WebGPUEngine } from '@babylonjs/core/Engines/webgpuEngine';
import { browserShaderFiles } from '../fluid/gpu/browserShaders';
import { gpuContextFromDevice } from '../fluid/gpu/context';
import type { WaterMode } from '../game/simulation/GameSimulation';
import { GpuFluidPool } from '../game/water/gpuFluidPool';

/**
 * Which solver runs the pools: the GPU solver on Babylon's own device under WebGPU; the labelled
 * analytic fallback under WebGL2 (the CPU solver in a worker comes later). `?water=gpu|cpu|analytic`
 * overrides it (tests; `cpu` runs the reference solver on the page's thread, for small pools).
 */
export type WaterChoice = 'gpu' | 'cpu' | 'analytic';

export function chooseWater(engine: AbstractEngine, search: string): WaterChoice {
  const asked = new URLSearchParams(search).get('water');
  if (asked === 'cpu' || asked === 'analytic') return asked;
  if (asked === 'gpu' && !engine.isWebGPU) return 'analytic';
  return engine.isWebGPU ? 'gpu' : 'analytic';
}

/** The simulation's water mode for a choice, on the engine's current device. */
export function waterMode(engine: AbstractEngine, choice: WaterChoice): WaterMode {
  if (choice !== 'gpu') return choice;
  const ctx = gpuContextFromDevice((engine as WebGPUEngine)._device, browserShaderFiles);
  return (pool) => GpuFluidPool.create(ctx, pool);
}
