import type { AbstractEngine } from '@babylonjs/core/Engines/abstractEngine';
import { Scene } from '@babylonjs/core/scene';
import { FreeCamera } from '@babylonjs/core/Cameras/freeCamera';
import { Vector3 } from '@babylonjs/core/Maths/math.vector';
import { Color4 } from '@babylonjs/core/Maths/math.color';
import { CreateScreenshotUsingRenderTargetAsync } from '@babylonjs/core/Misc/screenshotTools';
import { daylightAt } from './daylight';
import { createSkyDome } from './skyDome';

/** Where a sky shot looks: compass azimuth (degrees from +x, east, toward +z) and elevation above the horizon. */
export interface SkyView {
  azimuth: number;
  elevation: number;
}

export interface SkyShot {
  /** PNG data URLs, one per view. */
  images: string[];
  sunElevation: number;
  moonElevation: number;
  /** Stars the night layer draws (0 by day). */
  stars: number;
  night: number;
}

/**
 * The sky alone at an hour, without a course: a scene of its own holding the level's sky dome
 * (SkyMaterial, clouds, haze, the night layer) with the haze as the clear colour, rendered once per
 * view into a render target of `width` × `height` at the game camera's field of view, read back as
 * PNGs. For tests (the night sky's own check) and tools; the engine's own scenes are left alone.
 */
export async function renderSkyShot(
  engine: AbstractEngine,
  hour: number,
  views: readonly SkyView[],
  width: number,
  height: number,
): Promise<SkyShot> {
  const scene = new Scene(engine);
  try {
    const day = daylightAt(hour);
    scene.clearColor = new Color4(...day.haze, 1);
    // The clouds at the medium quality's look but a smaller texture (its noise is made on the CPU).
    const sky = createSkyDome(scene, day, 128);
    const camera = new FreeCamera('skyShot', Vector3.Zero(), scene);
    camera.fov = 0.9;
    camera.minZ = 0.1;
    camera.maxZ = 800;
    scene.activeCamera = camera;
    const images: string[] = [];
    for (const view of views) {
      const az = (view.azimuth * Math.PI) / 180;
      const el = (view.elevation * Math.PI) / 180;
      camera.setTarget(new Vector3(Math.cos(el) * Math.cos(az), Math.sin(el), Math.cos(el) * Math.sin(az)));
      images.push(await CreateScreenshotUsingRenderTargetAsync(engine, camera, { width, height }));
    }
    return {
      images,
      sunElevation: day.sunElevation,
      moonElevation: day.moonElevation,
      stars: sky.night.starCount,
      night: day.night,
    };
  } finally {
    scene.dispose();
  }
}
