import type { Scene } from '@babylonjs/core/scene';
import type { AbstractMesh } from '@babylonjs/core/Meshes/abstractMesh';
import type { TransformNode } from '@babylonjs/core/Meshes/transformNode';
import type { BaseTexture } from '@babylonjs/core/Materials/Textures/baseTexture';
import { StandardMaterial } from '@babylonjs/core/Materials/standardMaterial';
import { VertexBuffer } from '@babylonjs/core/Buffers/buffer';
import { Color3 } from '@babylonjs/core/Maths/math.color';
import { FresnelParameters } from '@babylonjs/core/Materials/fresnelParameters';
import { SURFACE_COLORS } from './lookCache';
import { surfaceTexture, type Rgb, type SurfaceKind } from './textures';
import { cachedPixels, rgbaTexture } from './rawTextures';

/** Metres one texture tile covers on the course. */
const TILE_METRES: Record<SurfaceKind, number> = { stone: 3, wood: 2, grass: 4, metal: 2 };
const BUMP: Record<SurfaceKind, number> = { stone: 6, wood: 3, grass: 2, metal: 4 };
/**
 * How much of the sky each surface reflects, facing the view and at grazing angles (Fresnel,
 * power 4). StandardMaterial reflects like a mirror (no roughness), so the rough surfaces take
 * only a rim of it, the part their hemispheric ambient does not already give; metal takes a lot.
 */
const SKY_REFLECTION: Record<SurfaceKind, { facing: number; grazing: number }> = {
  stone: { facing: 0, grazing: 0.12 },
  wood: { facing: 0, grazing: 0.1 },
  grass: { facing: 0, grazing: 0.04 },
  metal: { facing: 0.3, grazing: 0.6 },
};

/** The simulation's colours (built-in StandardMaterials by colour) and the surface each one is. */
const COLOUR_SURFACES: { color: Rgb; kind: SurfaceKind }[] = [
  ...(Object.keys(SURFACE_COLORS) as SurfaceKind[]).map((kind) => ({ color: SURFACE_COLORS[kind], kind })),
  { color: [0.5, 0.34, 0.18], kind: 'wood' }, // every other bridge plank
  { color: [0.42, 0.3, 0.2], kind: 'wood' }, // push boxes: crates
];

function surfaceOf(material: StandardMaterial): SurfaceKind | null {
  if (material.alpha < 1) return null;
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
 * Procedural stone, wood planks, grass and metal on the course: the simulation's flat-coloured
 * StandardMaterials get a noise texture (colour) and a normal map, generated once on the CPU,
 * and their meshes get UVs by box projection so the tiles keep their size in metres.
 * Nothing here touches physics.
 */
export class CourseMaterials {
  private readonly textures: BaseTexture[] = [];
  /** Materials already textured, and the surface each one is (their colour is white by then). */
  private readonly done = new Map<StandardMaterial, SurfaceKind>();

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
    const extent = mesh.getBoundingInfo().boundingBox.extendSize;
    const uvs = worldUvs(positions, normals, TILE_METRES[kind], extent.x > extent.z);
    (mesh as unknown as { setVerticesData(kind: string, data: Float32Array): void }).setVerticesData(
      VertexBuffer.UVKind,
      uvs,
    );
    if (!this.done.has(material)) this.texture(material, kind);
    return true;
  }

  private texture(material: StandardMaterial, kind: SurfaceKind): void {
    const c = material.diffuseColor;
    const base: Rgb = [c.r, c.g, c.b];
    const key = `${kind}|${base.join(',')}|${this.textureSize}`;
    const { pixels, normals } = cachedPixels(
      key,
      () => surfaceTexture(kind, this.textureSize, base),
      BUMP[kind],
    );
    const albedo = rgbaTexture(this.scene, pixels.albedo, pixels.size, `${kind}-albedo`);
    const bump = rgbaTexture(this.scene, normals, pixels.size, `${kind}-normal`);
    this.textures.push(albedo, bump);
    material.diffuseTexture = albedo;
    material.bumpTexture = bump;
    material.diffuseColor = new Color3(1, 1, 1);
    if (kind === 'metal') {
      material.specularColor = new Color3(0.55, 0.55, 0.6);
      material.specularPower = 48;
    } else if (kind === 'grass') material.specularColor = new Color3(0.03, 0.04, 0.02);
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
