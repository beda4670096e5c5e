import type { Scene } from '@babylonjs/core/scene';
import type { Mesh } from '@babylonjs/core/Meshes/mesh';
import { CreateBox } from '@babylonjs/core/Meshes/Builders/boxBuilder';
import { CreateDisc } from '@babylonjs/core/Meshes/Builders/discBuilder';
import { CreateCylinder } from '@babylonjs/core/Meshes/Builders/cylinderBuilder';
import { Mesh as MeshClass } from '@babylonjs/core/Meshes/mesh';
import { StandardMaterial } from '@babylonjs/core/Materials/standardMaterial';
import { RawTexture } from '@babylonjs/core/Materials/Textures/rawTexture';
import { Texture } from '@babylonjs/core/Materials/Textures/texture';
import { Constants } from '@babylonjs/core/Engines/constants';
import { Color3 } from '@babylonjs/core/Maths/math.color';
import { Vector3 } from '@babylonjs/core/Maths/math.vector';
import { SkyMaterial } from '@babylonjs/materials/sky/skyMaterial';
import { HORIZON_LIFT, type Daylight } from './daylight';
import { fbm } from '../materials/noise';
import { createNightSky, type NightSky } from './nightSky';

/** The sky box's half size: inside the camera's far plane (800 m) from anywhere in a level. */
const SKY_SIZE = 1000;
const CLOUD_HEIGHT = 140;
const CLOUD_RADIUS = 700;
/** The haze band: a cylinder around the camera from far below the horizon to ~15° above it. */
const HAZE_RADIUS = 420;
const HAZE_BOTTOM = -260;
const HAZE_TOP = 115;

/**
 * The band's opacity from bottom (v = 0) to top (v = 1): opaque up to the horizon (so the void below
 * the course is haze, and the fog meets the sky without a seam), then fading out smoothly.
 */
export function hazeAlpha(v: number): number {
  const horizon = -HAZE_BOTTOM / (HAZE_TOP - HAZE_BOTTOM);
  if (v <= horizon) return 1;
  const t = Math.min(1, (v - horizon) / (1 - horizon));
  return Math.pow(1 - t, 2.2);
}

/**
 * Cloud cover as an alpha map: fractal noise with a soft threshold, faded toward the disc's rim
 * so the layer never shows an edge. Generated once on the CPU.
 */
export function cloudPixels(size: number, seed: number, cover = 0.5): Uint8Array {
  const data = new Uint8Array(size * size * 4);
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const u = x / size;
      const v = y / size;
      const n = fbm(u, v, 6, 5, seed);
      const density = Math.min(1, Math.max(0, (n - (1 - cover)) / 0.22));
      const r = Math.hypot(u - 0.5, v - 0.5) * 2;
      const rim = Math.min(1, Math.max(0, (1 - r) / 0.45));
      const i = (y * size + x) * 4;
      const shade = 200 + 55 * n; // denser cores a little brighter on top
      data[i] = shade;
      data[i + 1] = shade;
      data[i + 2] = shade;
      data[i + 3] = Math.round(255 * density * rim * 0.85);
    }
  }
  return data;
}

export interface SkyDome {
  box: Mesh;
  clouds: Mesh;
  haze: Mesh;
  material: SkyMaterial;
  /** After sunset: the afterglow and night blue, the stars and the moon (nightSky.ts). */
  night: NightSky;
  dispose(): void;
}

/**
 * Babylon's physically based SkyMaterial (Preetham; Babylon 9 ships it in WGSL, so WebGPU
 * compiles nothing from GLSL) on a box that follows the camera, one layer of procedural
 * clouds lit in the sun's colour, and after sunset the night layer (the afterglow, the night blue,
 * stars, the moon). None is fogged: the fog takes the horizon's colour instead.
 */
export function createSkyDome(
  scene: Scene,
  daylight: Daylight,
  /** 0: no cloud layer (low quality: a big translucent mesh is a large share of a CPU rasterizer's frame). */
  cloudTextureSize = 256,
): SkyDome {
  const material = new SkyMaterial('sky', scene);
  material.backFaceCulling = false;
  material.useSunPosition = true;
  const [sx, sy, sz] = daylight.sunDirection;
  material.sunPosition = new Vector3(sx, sy, sz).scale(500);
  material.luminance = daylight.sky.luminance;
  material.turbidity = daylight.sky.turbidity;
  material.rayleigh = daylight.sky.rayleigh;
  material.mieCoefficient = daylight.sky.mieCoefficient;
  material.mieDirectionalG = daylight.sky.mieDirectionalG;
  material.fogEnabled = false;
  material.dithering = true;
  material.cameraOffset = new Vector3(0, HORIZON_LIFT * 500, 0);

  const box = CreateBox('skyBox', { size: SKY_SIZE }, scene);
  box.material = material;
  box.infiniteDistance = true;
  box.isPickable = false;
  box.applyFog = false;
  box.renderingGroupId = 0;

  const cloudMaterial = new StandardMaterial('clouds', scene);
  const pixels = cloudPixels(Math.max(8, cloudTextureSize), 7);
  const texture = RawTexture.CreateRGBATexture(
    pixels,
    Math.max(8, cloudTextureSize),
    Math.max(8, cloudTextureSize),
    scene,
    true,
    false,
    Texture.TRILINEAR_SAMPLINGMODE,
    Constants.TEXTURETYPE_UNSIGNED_BYTE,
  );
  texture.hasAlpha = true;
  // The texture is both the clouds' emission and (for its alpha) their diffuse map, so its level
  // scales their brightness twice: at night they fade to dark shapes lit by the moon.
  if (daylight.night > 0) texture.level = 1 - 0.65 * daylight.night;
  cloudMaterial.diffuseTexture = texture;
  cloudMaterial.useAlphaFromDiffuseTexture = true;
  cloudMaterial.disableLighting = true;
  const [cr, cg, cb] = daylight.cloudColor;
  cloudMaterial.emissiveColor = new Color3(cr, cg, cb);
  cloudMaterial.emissiveTexture = texture;
  cloudMaterial.diffuseColor = Color3.Black();
  cloudMaterial.backFaceCulling = false;
  cloudMaterial.fogEnabled = false;
  cloudMaterial.disableDepthWrite = true;

  const clouds = CreateDisc('clouds', { radius: CLOUD_RADIUS, tessellation: 48 }, scene);
  clouds.rotation.x = Math.PI / 2; // face down
  clouds.position.y = CLOUD_HEIGHT;
  clouds.material = cloudMaterial;
  clouds.isPickable = false;
  clouds.applyFog = false;
  clouds.infiniteDistance = true;

  clouds.alphaIndex = 1;
  clouds.isVisible = cloudTextureSize > 0;

  const hazeMaterial = new StandardMaterial('haze', scene);
  const rows = 128;
  const hazePixels = new Uint8Array(4 * rows * 4);
  for (let y = 0; y < rows; y++) {
    for (let x = 0; x < 4; x++) {
      const i = (y * 4 + x) * 4;
      hazePixels[i] = hazePixels[i + 1] = hazePixels[i + 2] = 255;
      hazePixels[i + 3] = Math.round(255 * hazeAlpha((y + 0.5) / rows));
    }
  }
  const hazeTexture = RawTexture.CreateRGBATexture(
    hazePixels,
    4,
    rows,
    scene,
    false,
    false,
    Texture.BILINEAR_SAMPLINGMODE,
  );
  hazeTexture.hasAlpha = true;
  hazeTexture.wrapV = Texture.CLAMP_ADDRESSMODE;
  hazeMaterial.diffuseTexture = hazeTexture;
  hazeMaterial.useAlphaFromDiffuseTexture = true;
  hazeMaterial.disableLighting = true;
  const [hr, hg, hb] = daylight.haze;
  hazeMaterial.emissiveColor = new Color3(hr, hg, hb);
  hazeMaterial.diffuseColor = Color3.Black();
  hazeMaterial.backFaceCulling = false;
  hazeMaterial.fogEnabled = false;
  hazeMaterial.disableDepthWrite = true;
  const haze = CreateCylinder(
    'haze',
    { height: HAZE_TOP - HAZE_BOTTOM, diameter: HAZE_RADIUS * 2, tessellation: 48, cap: MeshClass.NO_CAP },
    scene,
  );
  haze.position.y = (HAZE_TOP + HAZE_BOTTOM) / 2;
  haze.material = hazeMaterial;
  haze.isPickable = false;
  haze.applyFog = false;
  haze.infiniteDistance = true;
  haze.alphaIndex = 2;
  const night = createNightSky(scene, daylight);

  return {
    box,
    clouds,
    haze,
    material,
    night,
    dispose() {
      night.dispose();
      haze.dispose();
      hazeMaterial.dispose();
      hazeTexture.dispose();
      clouds.dispose();
      cloudMaterial.dispose();
      texture.dispose();
      box.dispose();
      material.dispose();
    },
  };
}
