import type { AbstractEngine } from '@babylonjs/core/Engines/abstractEngine';
import type { WebGPUEngine } from '@babylonjs/core/Engines/webgpuEngine';
import { browserShaderFiles } from '../fluid/gpu/browserShaders';
import { gpuContextFromDevice } from '../fluid/gpu/context';
import type { WaterMode } from '../game/water/levelWater';
import { GpuFluidPool } from '../game/water/gpuFluidPool';
import { WorkerFluidPool } from '../game/water/workerFluidPool';
import type { WaterQuality } from '../core/quality';

/**
 * Which solver runs the pools: the GPU solver on Babylon's own device under WebGPU; under WebGL2
 * the CPU reference solver in a Web Worker, at the low budget. `?water=gpu|worker|cpu|analytic`
 * overrides it (tests; `cpu` runs the reference solver on the page's thread, for small pools;
 * `analytic` is the labelled fallback with no fluid).
 */
export type WaterChoice = 'gpu' | 'worker' | 'cpu' | 'analytic';

export function chooseWater(engine: AbstractEngine, search: string): WaterChoice {
  const asked = new URLSearchParams(search).get('water');
  if (asked === 'worker' || asked === 'cpu' || asked === 'analytic') return asked;
  if (asked === 'gpu' && !engine.isWebGPU) return 'worker';
  return engine.isWebGPU ? 'gpu' : 'worker';
}

/**
 * Whether GPU pools run spray, foam and bubbles (docs/diffuse-particles.md): always in play; under
 * `?test` only with `?diffuse`, since SwiftShader runs their passes slowly and most tests are about
 * the water itself (they never act on it).
 */
export function wantsDiffuse(testMode: boolean, search: string): boolean {
  return !testMode || new URLSearchParams(search).has('diffuse');
}

/**
 * The water quality a level starts with: the setting, except that under `?test` `auto` is medium
 * unless the page asks for `?autoQuality`: fixed-step tests need the same pools on every run, and
 * `auto` chooses by the clock.
 */
export function waterQualityFor(testMode: boolean, search: string, setting: WaterQuality): WaterQuality {
  return setting === 'auto' && testMode && !new URLSearchParams(search).has('autoQuality')
    ? 'medium'
    : setting;
}

/** The simulation's water mode for a choice, on the engine's current device. */
export function waterMode(engine: AbstractEngine, choice: WaterChoice, diffuse = true): WaterMode {
  if (choice === 'worker') return (pool) => WorkerFluidPool.create(pool);
  if (choice !== 'gpu') return choice;
  const ctx = gpuContextFromDevice((engine as WebGPUEngine)._device, browserShaderFiles);
  return (pool) => GpuFluidPool.create(ctx, pool, undefined, { diffuse });
}
