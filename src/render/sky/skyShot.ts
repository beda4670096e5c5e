import type { AbstractEngine } from '@babylonjs/core/Engines/abstractEngine';
import { Scene } from '@babylonjs/core/scene';
import { FreeCamera } from '@babylonjs/core/Cameras/freeCamera';
import { RenderTargetTexture } from '@babylonjs/core/Materials/Textures/renderTargetTexture';
import { Vector3 } from '@babylonjs/core/Maths/math.vector';
import { Color4 } from '@babylonjs/core/Maths/math.color';
import { daylightAt } from './daylight';
import { createSkyDome } from './skyDome';

/** Where a sky shot looks: compass azimuth (degrees from +x, east, toward +z) and elevation above the horizon. */
export interface SkyView {
  azimuth: number;
  elevation: number;
}

export interface SkyShot {
  hour: number;
  /** One image per view: RGBA bytes, base64, `width` × `height`. */
  images: string[];
  sunElevation: number;
  moonElevation: number;
  /** Stars the night layer draws (0 by day). */
  stars: number;
  night: number;
}

/** The game camera's vertical field of view (followCamera), radians. */
const FOV = 0.9;

function base64(bytes: Uint8Array): string {
  let text = '';
  for (let i = 0; i < bytes.length; i += 0x8000)
    text += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(text);
}

async function whenReady(check: () => boolean, timeoutMs = 60_000): Promise<void> {
  const start = performance.now();
  while (!check()) {
    if (performance.now() - start > timeoutMs) throw new Error('skyShot: the sky did not become ready');
    await new Promise((resolve) => setTimeout(resolve, 16));
  }
}

/**
 * The sky alone at some hours, without a course: one scene per hour holding that hour's sky dome
 * (SkyMaterial, clouds, haze, the night layer) with the haze as the background, rendered once per
 * view into a `width` × `height` target at the game camera's field of view and read back. All the
 * targets render at once, outside the page's frames (which keep drawing what they draw), so a
 * dozen hours cost one wait for the shaders. For tests (the night sky's own check) and tools.
 */
export async function renderSkyShots(
  engine: AbstractEngine,
  hours: readonly number[],
  views: readonly SkyView[],
  width: number,
  height: number,
): Promise<SkyShot[]> {
  const scenes: Scene[] = [];
  try {
    const setups = hours.map((hour) => {
      const scene = new Scene(engine);
      scenes.push(scene);
      const day = daylightAt(hour);
      // The clouds at a small texture: their noise is made on the CPU.
      const sky = createSkyDome(scene, day, 128);
      const meshes = [
        sky.box,
        sky.clouds,
        sky.haze,
        sky.night.dome,
        sky.night.stars,
        sky.night.halo,
        sky.night.moon,
      ];
      const targets = views.map((view) => {
        const camera = new FreeCamera('skyShot', Vector3.Zero(), scene);
        camera.fov = FOV;
        camera.minZ = 0.1;
        camera.maxZ = 800;
        const az = (view.azimuth * Math.PI) / 180;
        const el = (view.elevation * Math.PI) / 180;
        camera.setTarget(new Vector3(Math.cos(el) * Math.cos(az), Math.sin(el), Math.cos(el) * Math.sin(az)));
        scene.activeCamera ??= camera;
        const target = new RenderTargetTexture('skyShot', { width, height }, scene, false);
        target.activeCamera = camera;
        target.renderList = meshes.filter((m) => m !== null);
        target.clearColor = new Color4(...day.haze, 1);
        return { camera, target };
      });
      sky.night.fitStars(FOV, height);
      return { hour, day, sky, targets };
    });
    await whenReady(() =>
      setups.every((s) => s.targets.every((t) => t.target.isReadyForRendering() && t.camera.isReady(true))),
    );
    for (const { targets } of setups) for (const { target } of targets) target.render();
    const shots: SkyShot[] = [];
    for (const { hour, day, sky, targets } of setups) {
      const images: string[] = [];
      for (const { target } of targets) {
        const pixels = (await target.readPixels(0, 0, null, true)) as Uint8Array;
        images.push(base64(new Uint8Array(pixels.buffer, pixels.byteOffset, pixels.byteLength)));
      }
      shots.push({
        hour,
        images,
        sunElevation: day.sunElevation,
        moonElevation: day.moonElevation,
        stars: sky.night.starCount,
        night: day.night,
      });
    }
    return shots;
  } finally {
    for (const scene of scenes) scene.dispose();
  }
}
