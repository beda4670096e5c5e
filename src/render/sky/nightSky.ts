import type { Scene } from '@babylonjs/core/scene';
import type { Camera } from '@babylonjs/core/Cameras/camera';
import type { Observer } from '@babylonjs/core/Misc/observable';
import { Mesh } from '@babylonjs/core/Meshes/mesh';
import { VertexData } from '@babylonjs/core/Meshes/mesh.vertexData';
import { VertexBuffer } from '@babylonjs/core/Buffers/buffer';
import { StandardMaterial } from '@babylonjs/core/Materials/standardMaterial';
import { RawTexture } from '@babylonjs/core/Materials/Textures/rawTexture';
import { Texture } from '@babylonjs/core/Materials/Textures/texture';
import { Constants } from '@babylonjs/core/Engines/constants';
import { Color3 } from '@babylonjs/core/Maths/math.color';
import type { Vec3 } from '../../core/vec';
import type { Daylight } from './daylight';
import { haloPixels, moonPixels, nightSkyColor, starField, type NightState } from './night';

/** Radii of the night layers, inside the sky box (500) and outside the haze band (420). */
const DOME_RADIUS = 480;
const STAR_RADIUS = 470;
const MOON_RADIUS = 460;
/** The moon's apparent diameter, degrees: six times the real 0.52°, so it reads at game sizes. */
const MOON_DEGREES = 3.2;
const HALO_DEGREES = 22;
/** A star's side in screen pixels (brightest), whatever the resolution: one or two pixels lit. */
const STAR_PIXELS = 1.7;
const DOME_SEGMENTS = 64;
const DOME_RINGS = 32;

/** Two unit vectors across `d` (any pair: the quads' turn on screen does not matter). */
function across(d: Vec3): [Vec3, Vec3] {
  const helper: Vec3 = Math.abs(d[1]) < 0.9 ? [0, 1, 0] : [1, 0, 0];
  const a: Vec3 = [
    d[1] * helper[2] - d[2] * helper[1],
    d[2] * helper[0] - d[0] * helper[2],
    d[0] * helper[1] - d[1] * helper[0],
  ];
  const la = Math.hypot(...a);
  const t: Vec3 = [a[0] / la, a[1] / la, a[2] / la];
  const b: Vec3 = [d[1] * t[2] - d[2] * t[1], d[2] * t[0] - d[0] * t[2], d[0] * t[1] - d[1] * t[0]];
  return [t, b];
}

/** One quad per direction, `half` across, at `radius`: positions into `out` (4 corners each). */
function quadCorners(out: Float32Array, index: number, d: Vec3, radius: number, half: number): void {
  const [t, b] = across(d);
  const corners = [
    [-1, -1],
    [1, -1],
    [1, 1],
    [-1, 1],
  ];
  corners.forEach(([s, r], k) => {
    for (let i = 0; i < 3; i++) out[(index * 4 + k) * 3 + i] = d[i] * radius + (t[i] * s + b[i] * r) * half;
  });
}

function quadIndices(count: number): Uint32Array {
  const indices = new Uint32Array(count * 6);
  for (let q = 0; q < count; q++)
    indices.set(
      [0, 1, 2, 0, 2, 3].map((k) => q * 4 + k),
      q * 6,
    );
  return indices;
}

/** Unlit, camera-centred, unfogged, drawn behind everything else that is transparent. */
function skyLayer(mesh: Mesh, material: StandardMaterial, alphaIndex: number): void {
  material.disableLighting = true;
  material.diffuseColor = Color3.Black();
  material.specularColor = Color3.Black();
  material.backFaceCulling = false;
  material.fogEnabled = false;
  material.disableDepthWrite = true;
  mesh.material = material;
  mesh.infiniteDistance = true;
  mesh.isPickable = false;
  mesh.applyFog = false;
  mesh.alphaIndex = alphaIndex;
}

export interface NightSky {
  /** The dusk's afterglow and the moonlit blue, added over SkyMaterial's sky (null by day). */
  dome: Mesh | null;
  /** Null by day and before the first star shows. */
  stars: Mesh | null;
  /** The moon's disc and its halo (null while it is below the horizon or the sun is up). */
  moon: Mesh | null;
  halo: Mesh | null;
  /** How many stars the layer draws. */
  starCount: number;
  /** Sizes the stars for a view of `fov` (vertical, radians) over `height` pixels (done before each camera renders). */
  fitStars(fov: number, height: number): void;
  dispose(): void;
}

/**
 * What the sky shows after sunset, beside SkyMaterial (which goes black once the sun is 2.3° down):
 * a dome whose vertex colours are night.ts's nightSkyColor (the afterglow, then the moonlit night
 * blue), blended additively; the stars as tiny additive quads sized to STAR_PIXELS on screen (their
 * size follows the camera's field of view and the render height); the moon as a textured disc with
 * a soft halo. All built-in StandardMaterials, no shader of ours. By day (the sun up) it builds
 * nothing, so the daytime levels are drawn exactly as before.
 */
export function createNightSky(scene: Scene, daylight: Daylight): NightSky {
  const meshes: Mesh[] = [];
  const textures: Texture[] = [];
  const materials: StandardMaterial[] = [];
  let observer: Observer<Camera> | null = null;
  const state: NightState = {
    sunDirection: daylight.sunDirection,
    sunElevation: daylight.sunElevation,
    moonDirection: daylight.moonDirection,
    moonElevation: daylight.moonElevation,
    sky: daylight.sky,
  };
  const nightSky: NightSky = {
    dome: null,
    stars: null,
    moon: null,
    halo: null,
    starCount: 0,
    fitStars: () => undefined,
    dispose() {
      if (observer) scene.onBeforeCameraRenderObservable.remove(observer);
      meshes.forEach((m) => m.dispose());
      materials.forEach((m) => m.dispose());
      textures.forEach((t) => t.dispose());
    },
  };
  if (daylight.sunElevation >= 0) return nightSky;

  // The dome: a latitude–longitude sphere, colour per vertex.
  const positions: number[] = [];
  const colors: number[] = [];
  const indices: number[] = [];
  for (let r = 0; r <= DOME_RINGS; r++) {
    const el = -Math.PI / 2 + (Math.PI * r) / DOME_RINGS;
    for (let s = 0; s <= DOME_SEGMENTS; s++) {
      const az = (2 * Math.PI * s) / DOME_SEGMENTS;
      const d: Vec3 = [Math.cos(el) * Math.cos(az), Math.sin(el), Math.cos(el) * Math.sin(az)];
      positions.push(d[0] * DOME_RADIUS, d[1] * DOME_RADIUS, d[2] * DOME_RADIUS);
      const c = d[1] < -0.05 ? [0, 0, 0] : nightSkyColor(d, state);
      colors.push(c[0], c[1], c[2], 1);
    }
  }
  const row = DOME_SEGMENTS + 1;
  for (let r = 0; r < DOME_RINGS; r++)
    for (let s = 0; s < DOME_SEGMENTS; s++) {
      const a = r * row + s;
      indices.push(a, a + row, a + 1, a + 1, a + row, a + row + 1);
    }
  const dome = new Mesh('nightDome', scene);
  const domeData = new VertexData();
  domeData.positions = positions;
  domeData.colors = colors;
  domeData.indices = indices;
  domeData.applyToMesh(dome);
  const domeMaterial = new StandardMaterial('nightDome', scene);
  domeMaterial.emissiveColor = Color3.White();
  domeMaterial.alphaMode = Constants.ALPHA_ADD;
  domeMaterial.alpha = 0.999; // transparent pass: drawn after the opaque sky box, added onto it
  skyLayer(dome, domeMaterial, -4);
  meshes.push(dome);
  materials.push(domeMaterial);
  nightSky.dome = dome;

  const field = starField(daylight.hour, daylight.sunElevation);
  if (field.shown > 0) {
    const count = field.shown;
    const dirs: Vec3[] = [];
    const starColors = new Float32Array(count * 16);
    for (let i = 0, k = 0; i < field.colors.length / 3; i++) {
      const c = [field.colors[i * 3], field.colors[i * 3 + 1], field.colors[i * 3 + 2]];
      if (c[0] + c[1] + c[2] === 0) continue;
      dirs.push([field.directions[i * 3], field.directions[i * 3 + 1], field.directions[i * 3 + 2]]);
      for (let v = 0; v < 4; v++) starColors.set([c[0], c[1], c[2], 1], (k * 4 + v) * 4);
      k++;
    }
    const stars = new Mesh('stars', scene);
    const starPositions = new Float32Array(count * 12);
    const place = (half: number) =>
      dirs.forEach((d, q) => quadCorners(starPositions, q, d, STAR_RADIUS, half));
    place(1);
    const data = new VertexData();
    data.positions = starPositions;
    data.colors = starColors;
    data.indices = quadIndices(count);
    data.applyToMesh(stars, true);
    const starMaterial = new StandardMaterial('stars', scene);
    starMaterial.emissiveColor = Color3.White();
    starMaterial.alphaMode = Constants.ALPHA_ADD;
    starMaterial.alpha = 0.999;
    skyLayer(stars, starMaterial, -3);
    // Re-sized for each camera whose pixel footprint changed (the player's view, a probe).
    let lastFootprint = 0;
    nightSky.fitStars = (fov, height) => {
      const footprint = (fov / Math.max(1, height)) * STAR_RADIUS;
      if (Math.abs(footprint - lastFootprint) < 1e-6 * STAR_RADIUS) return;
      lastFootprint = footprint;
      place((STAR_PIXELS * footprint) / 2);
      stars.updateVerticesData(VertexBuffer.PositionKind, starPositions);
      stars.refreshBoundingInfo();
    };
    observer = scene.onBeforeCameraRenderObservable.add((camera) =>
      nightSky.fitStars(camera.fov, scene.getEngine().getRenderHeight()),
    );
    meshes.push(stars);
    materials.push(starMaterial);
    nightSky.stars = stars;
    nightSky.starCount = count;
  }

  if (daylight.moonElevation > -2) {
    const disc = (name: string, degrees: number, radius: number, pixels: Uint8Array, size: number) => {
      const mesh = new Mesh(name, scene);
      const corners = new Float32Array(12);
      quadCorners(
        corners,
        0,
        daylight.moonDirection,
        radius,
        Math.tan(((degrees / 2) * Math.PI) / 180) * radius,
      );
      const data = new VertexData();
      data.positions = corners;
      data.uvs = [0, 0, 1, 0, 1, 1, 0, 1];
      data.indices = [0, 1, 2, 0, 2, 3];
      data.applyToMesh(mesh);
      const texture = RawTexture.CreateRGBATexture(
        pixels,
        size,
        size,
        scene,
        true,
        false,
        Texture.TRILINEAR_SAMPLINGMODE,
      );
      texture.hasAlpha = true;
      texture.wrapU = texture.wrapV = Texture.CLAMP_ADDRESSMODE;
      const material = new StandardMaterial(name, scene);
      material.emissiveTexture = texture;
      material.diffuseTexture = texture;
      material.useAlphaFromDiffuseTexture = true;
      textures.push(texture);
      materials.push(material);
      meshes.push(mesh);
      return { mesh, material };
    };
    const halo = disc('moonHalo', HALO_DEGREES, MOON_RADIUS + 5, haloPixels(64), 64);
    halo.material.emissiveColor = new Color3(0.35, 0.42, 0.55).scale(daylight.night);
    halo.material.alphaMode = Constants.ALPHA_ADD;
    skyLayer(halo.mesh, halo.material, -2);
    const moon = disc('moon', MOON_DEGREES, MOON_RADIUS, moonPixels(64), 64);
    // Pale in the afterglow, full once the night has come.
    moon.material.emissiveColor = new Color3(1, 1, 1).scale(0.55 + 0.45 * daylight.night);
    skyLayer(moon.mesh, moon.material, -1);
    nightSky.moon = moon.mesh;
    nightSky.halo = halo.mesh;
  }
  return nightSky;
}
