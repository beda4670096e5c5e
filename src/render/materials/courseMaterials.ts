import type { Scene } from '@babylonjs/core/scene';
import type { AbstractMesh } from '@babylonjs/core/Meshes/abstractMesh';
import type { TransformNode } from '@babylonjs/core/Meshes/transformNode';
import type { BaseTexture } from '@babylonjs/core/Materials/Textures/baseTexture';
import { StandardMaterial } from '@babylonjs/core/Materials/standardMaterial';
import { VertexBuffer } from '@babylonjs/core/Buffers/buffer';
import { Color3 } from '@babylonjs/core/Maths/math.color';
import { FresnelParameters } from '@babylonjs/core/Materials/fresnelParameters';
import { SURFACE_COLORS, type LookSurface } from './lookCache';
import { surfaceTexture, type Rgb, type SurfaceKind } from './textures';
import { elementTexture, type ElementKind } from './elementTextures';
import { cachedPixels, rgbaTexture } from './rawTextures';

/** Metres one texture tile covers on the course; null: one tile fitted to each face of the mesh. */
const TILE_METRES: Record<LookSurface, number | null> = {
  stone: 3,
  wood: 2,
  grass: 4,
  metal: 2,
  grille: 0.6,
  crate: null,
  gate: null,
  plate: null,
  pad: null,
};
const BUMP: Record<LookSurface, number> = {
  stone: 6,
  wood: 3,
  grass: 2,
  metal: 4,
  crate: 3,
  gate: 4,
  plate: 5,
  grille: 4,
  pad: 2,
};
/** The shiny ones: steel takes a tight highlight, rubber a broad soft one. */
const SPECULAR: Partial<Record<LookSurface, { color: Rgb; power: number }>> = {
  metal: { color: [0.55, 0.55, 0.6], power: 48 },
  gate: { color: [0.4, 0.4, 0.44], power: 40 },
  plate: { color: [0.45, 0.45, 0.48], power: 48 },
  grille: { color: [0.35, 0.35, 0.38], power: 32 },
  pad: { color: [0.15, 0.15, 0.15], power: 8 },
  // StandardMaterial's own power (64): grass only loses most of its highlight.
  grass: { color: [0.03, 0.04, 0.02], power: 64 },
};
const ELEMENT_KINDS: ReadonlySet<LookSurface> = new Set(['crate', 'gate', 'plate', 'grille', 'pad']);
/**
 * How much of the sky each surface reflects, facing the view and at grazing angles (Fresnel,
 * power 4). StandardMaterial reflects like a mirror (no roughness), so the rough surfaces take
 * only a rim of it, the part their hemispheric ambient does not already give; metal takes a lot.
 */
const SKY_REFLECTION: Record<LookSurface, { facing: number; grazing: number }> = {
  stone: { facing: 0, grazing: 0.12 },
  wood: { facing: 0, grazing: 0.1 },
  grass: { facing: 0, grazing: 0.04 },
  metal: { facing: 0.3, grazing: 0.6 },
  crate: { facing: 0, grazing: 0.1 },
  gate: { facing: 0.15, grazing: 0.45 },
  plate: { facing: 0.15, grazing: 0.5 },
  grille: { facing: 0.1, grazing: 0.4 },
  pad: { facing: 0, grazing: 0.15 },
};

/** The simulation's colours (built-in StandardMaterials by colour) and the surface each one is. */
const COLOUR_SURFACES: { color: Rgb; kind: LookSurface }[] = [
  ...(Object.keys(SURFACE_COLORS) as SurfaceKind[]).map((kind) => ({ color: SURFACE_COLORS[kind], kind })),
  { color: [0.5, 0.34, 0.18], kind: 'wood' }, // every other bridge plank
];

/** The material's surface: the one it was made with (LookCache's metadata), else the one its colour is. */
function surfaceOf(material: StandardMaterial): LookSurface | null {
  if (material.alpha < 1) return null;
  const tagged = (material.metadata as { surface?: LookSurface } | null)?.surface;
  if (tagged) return tagged;
  const c = material.diffuseColor;
  for (const { color, kind } of COLOUR_SURFACES) {
    if (Math.abs(c.r - color[0]) + Math.abs(c.g - color[1]) + Math.abs(c.b - color[2]) < 1e-4) return kind;
  }
  return null;
}

/**
 * Box projection of the mesh's own positions to UVs, in tiles: each vertex takes the two axes
 * across its normal, so every face of a long slab shows square texels instead of one stretched
 * texture. The longer horizontal side of a top face runs along v (plank direction).
 */
export function worldUvs(
  positions: ArrayLike<number>,
  normals: ArrayLike<number>,
  tile: number,
  alongX: boolean,
): Float32Array {
  const count = positions.length / 3;
  const uvs = new Float32Array(count * 2);
  for (let i = 0; i < count; i++) {
    const x = positions[i * 3];
    const y = positions[i * 3 + 1];
    const z = positions[i * 3 + 2];
    const ax = Math.abs(normals[i * 3]);
    const ay = Math.abs(normals[i * 3 + 1]);
    const az = Math.abs(normals[i * 3 + 2]);
    let u: number;
    let v: number;
    if (ay >= ax && ay >= az) [u, v] = alongX ? [z, x] : [x, z];
    else if (ax >= az) [u, v] = [z, y];
    else [u, v] = [x, y];
    uvs[i * 2] = u / tile;
    uvs[i * 2 + 1] = v / tile;
  }
  return uvs;
}

/**
 * Box-projected UVs fitted to the mesh's bounding box: each face spans the texture once (0..1 on
 * both axes), whatever its size, for looks drawn as one face (a crate's frame, a gate's hazard band
 * at its foot, v rising with y on the sides).
 */
export function fittedUvs(
  positions: ArrayLike<number>,
  normals: ArrayLike<number>,
  min: readonly number[],
  size: readonly number[],
): Float32Array {
  const count = positions.length / 3;
  const uvs = new Float32Array(count * 2);
  const at = (i: number, a: number) => (positions[i * 3 + a] - min[a]) / (size[a] || 1);
  for (let i = 0; i < count; i++) {
    const ax = Math.abs(normals[i * 3]);
    const ay = Math.abs(normals[i * 3 + 1]);
    const az = Math.abs(normals[i * 3 + 2]);
    let u: number;
    let v: number;
    if (ay >= ax && ay >= az) [u, v] = [at(i, 0), at(i, 2)];
    else if (ax >= az) [u, v] = [at(i, 2), at(i, 1)];
    else [u, v] = [at(i, 0), at(i, 1)];
    uvs[i * 2] = u;
    uvs[i * 2 + 1] = v;
  }
  return uvs;
}

/**
 * Procedural stone, wood planks, grass and metal on the course: the simulation's flat-coloured
 * StandardMaterials get a noise texture (colour) and a normal map, generated once on the CPU,
 * and their meshes get UVs by box projection so the tiles keep their size in metres.
 * Nothing here touches physics.
 */
export class CourseMaterials {
  private readonly textures: BaseTexture[] = [];
  /** Materials already textured, and the surface each one is (their colour is white by then). */
  private readonly done = new Map<StandardMaterial, LookSurface>();

  constructor(
    private readonly scene: Scene,
    private readonly textureSize = 256,
    /** The sky's environment map (SkyProbe), reflected by every surface; none at low quality. */
    private readonly sky: BaseTexture | null = null,
  ) {}

  dress(root: TransformNode): number {
    let dressed = 0;
    for (const mesh of root.getChildMeshes(false)) if (this.dressMesh(mesh)) dressed++;
    return dressed;
  }

  private dressMesh(mesh: AbstractMesh): boolean {
    const material = mesh.material;
    if (!(material instanceof StandardMaterial)) return false;
    const kind = this.done.get(material) ?? surfaceOf(material);
    if (!kind || !('setVerticesData' in mesh)) return false;
    const positions = mesh.getVerticesData(VertexBuffer.PositionKind);
    const normals = mesh.getVerticesData(VertexBuffer.NormalKind);
    if (!positions || !normals) return false;
    const box = mesh.getBoundingInfo().boundingBox;
    const extent = box.extendSize;
    const tile = TILE_METRES[kind];
    const uvs =
      tile === null
        ? fittedUvs(positions, normals, box.minimum.asArray(), extent.scale(2).asArray())
        : worldUvs(positions, normals, tile, extent.x > extent.z);
    (mesh as unknown as { setVerticesData(kind: string, data: Float32Array): void }).setVerticesData(
      VertexBuffer.UVKind,
      uvs,
    );
    if (!this.done.has(material)) this.texture(material, kind);
    return true;
  }

  private texture(material: StandardMaterial, kind: LookSurface): void {
    const c = material.diffuseColor;
    const base: Rgb = [c.r, c.g, c.b];
    const key = `${kind}|${base.join(',')}|${this.textureSize}`;
    const { pixels, normals } = cachedPixels(
      key,
      () =>
        ELEMENT_KINDS.has(kind)
          ? elementTexture(kind as ElementKind, this.textureSize, base)
          : surfaceTexture(kind as SurfaceKind, this.textureSize, base),
      BUMP[kind],
    );
    const albedo = rgbaTexture(this.scene, pixels.albedo, pixels.size, `${kind}-albedo`);
    const bump = rgbaTexture(this.scene, normals, pixels.size, `${kind}-normal`);
    this.textures.push(albedo, bump);
    material.diffuseTexture = albedo;
    material.bumpTexture = bump;
    material.diffuseColor = new Color3(1, 1, 1);
    const shine = SPECULAR[kind];
    if (shine) {
      material.specularColor = new Color3(...shine.color);
      material.specularPower = shine.power;
    }
    if (this.sky) {
      const { facing, grazing } = SKY_REFLECTION[kind];
      material.reflectionTexture = this.sky;
      material.reflectionFresnelParameters = new FresnelParameters({
        leftColor: new Color3(grazing, grazing, grazing),
        rightColor: new Color3(facing, facing, facing),
        bias: 0,
        power: 4,
      });
    }
    this.done.set(material, kind);
  }

  dispose(): void {
    for (const texture of this.textures) texture.dispose();
    this.textures.length = 0;
  }
}
