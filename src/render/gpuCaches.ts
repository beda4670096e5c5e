import type { AbstractEngine } from '@babylonjs/core/Engines/abstractEngine';
import { WebGPUCacheBindGroups } from '@babylonjs/core/Engines/WebGPU/webgpuCacheBindGroups';

/**
 * Drops Babylon's WebGPU bind-group cache once a level's scene is gone. The cache is a tree keyed by
 * the unique ids of the buffers and textures a draw binds, and Babylon empties it only when the
 * device is lost: every level played left its nodes and GPUBindGroups behind (heap snapshots of a
 * lap of two levels: +146 GPUBindGroups and +490 cache nodes a lap, none freed). Live draws keep
 * the groups they hold; the next scene's draws build and cache their own.
 */
export function releaseSceneGpuCaches(engine: AbstractEngine): void {
  if (engine.isWebGPU) WebGPUCacheBindGroups.ResetCache();
}
