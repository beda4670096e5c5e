import type { Quality } from '../../core/quality';
import type { Scene } from '@babylonjs/core/scene';
import { WaterParticles, type WaterParticlesSource } from '../waterParticles';
import type { DiffuseSpriteSource } from './diffuseSprites';
import { WaterSurface, type WaterSurfaceOptions } from './waterSurface';

/** How the GPU pools are drawn: a screen-space surface, or one disc per particle (the fallback). */
export type WaterRenderMode = 'surface' | 'particles';

export interface WaterViewSource extends WaterParticlesSource {
  /** The pool's id (names its meshes). */
  id: string;
  /** Its spray, foam and bubbles (drawn by the surface mode only). */
  diffuse?: DiffuseSpriteSource | null;
}

/**
 * The surface's cost by the graphics preset: low draws its targets at half the render size with
 * one smoothing iteration, medium at full size with two (the default), high with a wider kernel.
 */
export function surfaceQuality(quality: Quality): WaterSurfaceOptions {
  if (quality === 'low') return { resolution: 0.5, smoothIterations: 1, maxSmoothRadius: 8 };
  if (quality === 'high') return { resolution: 1, smoothIterations: 2, maxSmoothRadius: 24 };
  return { resolution: 1, smoothIterations: 2, maxSmoothRadius: 16 };
}

export interface WaterViewOptions {
  /** Default 'surface'. */
  mode?: WaterRenderMode;
  surface?: WaterSurfaceOptions;
}

/**
 * Every GPU pool of a scene drawn straight from its solver's buffers, in the chosen mode: one
 * WaterSurface for all of them, or a WaterParticles per pool. Rebuilt whole when the mode changes
 * or the device is lost (the pools' buffers are new then).
 */
export class WaterView {
  readonly mode: WaterRenderMode;
  private readonly particles: WaterParticles[] = [];
  private readonly surface: WaterSurface | null = null;

  constructor(scene: Scene, sources: readonly WaterViewSource[], options: WaterViewOptions = {}) {
    let mode = options.mode ?? 'surface';
    if (sources.length > 0 && mode === 'surface') {
      try {
        this.surface = new WaterSurface(scene, sources, options.surface);
      } catch (error) {
        // The surface's targets could not be made here: the particles still show the water.
        console.warn(`water surface unavailable, drawing particles: ${(error as Error).message}`);
        mode = 'particles';
      }
    }
    this.mode = mode;
    if (mode === 'particles')
      for (const source of sources) this.particles.push(new WaterParticles(scene, source, source.id));
  }

  /** The diffuse systems' GPU buffers the surface's diffuse pass binds (none in particles mode). */
  boundDiffuseBuffers(): GPUBuffer[] {
    return this.surface?.boundDiffuseBuffers() ?? [];
  }

  /** The GPU buffers the view's materials bind (each must be a solver's own `positions` or `velocities`). */
  boundBuffers(): GPUBuffer[] {
    if (this.surface) return this.surface.boundBuffers();
    return this.particles.flatMap((p) => p.boundBuffers());
  }

  dispose(): void {
    this.surface?.dispose();
    for (const look of this.particles) look.dispose();
  }
}
