import type { Scene } from '@babylonjs/core/scene';
import type { BaseTexture } from '@babylonjs/core/Materials/Textures/baseTexture';
import { ReflectionProbe } from '@babylonjs/core/Probes/reflectionProbe';
import { RenderTargetTexture } from '@babylonjs/core/Materials/Textures/renderTargetTexture';
import { Vector3 } from '@babylonjs/core/Maths/math.vector';
import type { SkyDome } from './skyDome';
import type { Quality } from '../../core/quality';

/** Cube face size of the sky's environment map: none at low quality (one less render target and shader variant). */
export const SKY_PROBE_SIZE: Record<Quality, number> = { low: 0, medium: 64, high: 128 };

/** Where the probe looks from: above the course's start, among the clouds' and haze's own geometry. */
const PROBE_POSITION = new Vector3(0, 20, 0);

/**
 * The environment light from the sky's own image: a reflection probe renders the sky dome, its
 * clouds and the haze band once into a cube map, which becomes the scene's environment texture
 * and what the course's surfaces reflect (CourseMaterials, by a Fresnel term per surface). So the
 * stone at dusk catches the orange horizon and the metal at noon the blue zenith, from the same
 * pixels the player sees in the sky, not from a second model of it. Rendered once: the sky of a
 * level does not change while it is played.
 */
export class SkyProbe {
  private readonly probe: ReflectionProbe;

  constructor(scene: Scene, sky: SkyDome, size: number) {
    this.probe = new ReflectionProbe('skyProbe', size, scene, true);
    this.probe.position.copyFrom(PROBE_POSITION);
    this.probe.renderList!.push(sky.box, sky.clouds, sky.haze);
    // The night's glow and moon, not its stars (a probe texel is wider than a star).
    for (const mesh of [sky.night.dome, sky.night.halo, sky.night.moon])
      if (mesh) this.probe.renderList!.push(mesh);
    this.probe.refreshRate = RenderTargetTexture.REFRESHRATE_RENDER_ONCE;
    scene.environmentTexture = this.probe.cubeTexture;
  }

  /** The cube map (what materials reflect). */
  get texture(): BaseTexture {
    return this.probe.cubeTexture;
  }

  dispose(): void {
    const scene = this.probe.cubeTexture.getScene();
    if (scene?.environmentTexture === this.probe.cubeTexture) scene.environmentTexture = null;
    this.probe.dispose();
  }
}

/** What the sky probe holds, for tests: each cube face's mean colour (0..255, +x −x +y −y +z −z) and how many materials reflect it. */
export interface EnvironmentReport {
  size: number;
  faces: number[][];
  reflecting: number;
}

/**
 * Reads the scene's environment cube back (tests only: a read-back per face) and counts the
 * materials that reflect it; null when the scene has no render-target environment (low quality).
 */
export async function readEnvironment(scene: Scene): Promise<EnvironmentReport | null> {
  const env = scene.environmentTexture;
  if (!(env instanceof RenderTargetTexture) || !env.isCube) return null;
  const size = env.getSize().width;
  const faces: number[][] = [];
  for (let face = 0; face < 6; face++) {
    const data = (await env.readPixels(face, 0)) as Uint8Array | null;
    if (!data) return null;
    const sum = [0, 0, 0];
    for (let i = 0; i < data.length; i += 4) for (let c = 0; c < 3; c++) sum[c] += data[i + c];
    faces.push(sum.map((v) => v / (data.length / 4)));
  }
  const reflecting = scene.materials.filter(
    (m) => (m as { reflectionTexture?: unknown }).reflectionTexture === env,
  ).length;
  return { size, faces, reflecting };
}

/** A probe for the quality, or null where the quality has none. */
export function createSkyProbe(scene: Scene, sky: SkyDome, quality: Quality): SkyProbe | null {
  const size = SKY_PROBE_SIZE[quality];
  return size > 0 ? new SkyProbe(scene, sky, size) : null;
}
