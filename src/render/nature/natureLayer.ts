import type { Scene } from '@babylonjs/core/scene';
import { Mesh } from '@babylonjs/core/Meshes/mesh';
import { VertexData } from '@babylonjs/core/Meshes/mesh.vertexData';
import '@babylonjs/core/Meshes/thinInstanceMesh';
import { StandardMaterial } from '@babylonjs/core/Materials/standardMaterial';
import { Color3 } from '@babylonjs/core/Maths/math.color';
import { Matrix, Quaternion, Vector3 } from '@babylonjs/core/Maths/math.vector';
import type { LevelData } from '../../game/levels';
import type { MeshBuilder } from './meshBuilder';
import { placeNature, TREE_SPECIES, type NaturePlan, type TreeDensity } from './placement';
import { grassGeometry, groundGeometry, islandGeometry, rockGeometry, treeGeometry } from './treeGeometry';
import { hashString } from '../../core/random';

export interface NatureOptions {
  /** 'off' draws no nature at all (only the ground far below); default 'few'. */
  trees?: TreeDensity;
  seed?: number;
}

/** Reads the nature options from the game settings where they have them (falls back to defaults). */
export function natureOptionsFrom(settings: object): NatureOptions {
  const trees = (settings as { trees?: unknown }).trees;
  return trees === 'off' || trees === 'few' || trees === 'full' ? { trees } : {};
}

/**
 * One colour per instance, multiplied into the vertex colours (Babylon's instance colour): each
 * tree, island and rock a little lighter or darker, warmer or cooler, so no two look stamped.
 */
function tints(placed: readonly Placed[]): Float32Array {
  const out = new Float32Array(placed.length * 4);
  placed.forEach((p, i) => {
    const h = Math.sin(p.x * 12.9898 + p.z * 78.233) * 43758.5453;
    const t = h - Math.floor(h); // 0..1, from the position alone
    const light = 0.85 + 0.3 * t;
    const warm = (t * 7) % 1; // a second, loosely related number
    out.set([light * (0.95 + 0.1 * warm), light, light * (1.05 - 0.1 * warm), 1], i * 4);
  });
  return out;
}

interface Placed {
  x: number;
  y: number;
  z: number;
  yaw: number;
  /** Uniform, or [horizontal, vertical]. */
  scale: number | [number, number];
}

/**
 * The level's surroundings: trees of three species, floating islands with rocks and grass around
 * and below the course, and a forested ground far below (placement.ts decides where, pure and
 * seeded). Every kind is one mesh generated once and drawn as thin instances: one draw call each
 * (a tree is under 600 triangles). None of it is pickable, so the follow camera's occlusion test
 * and the game ignore it.
 */
export class NatureLayer {
  readonly plan: NaturePlan;
  readonly meshes: Mesh[] = [];
  private readonly materials: StandardMaterial[] = [];

  constructor(scene: Scene, level: LevelData, options: NatureOptions = {}) {
    const seed = options.seed ?? hashString(level.id);
    this.plan = placeNature(level, { trees: options.trees ?? 'few', seed });
    const plan = this.plan;
    for (const [i, species] of TREE_SPECIES.entries()) {
      const trees = plan.trees.filter((t) => t.species === species);
      this.add(scene, `nature.${species}`, treeGeometry(species, seed + i), trees, false);
    }
    this.add(
      scene,
      'nature.islands',
      islandGeometry(seed),
      plan.islands.map((p) => ({ ...p, scale: [p.radius, p.depth] as [number, number] })),
      false,
    );
    this.add(scene, 'nature.rocks', rockGeometry(seed), plan.rocks, false);
    this.add(scene, 'nature.grass', grassGeometry(seed), plan.grass, true);
    const g = plan.ground;
    this.add(
      scene,
      'nature.ground',
      groundGeometry(seed),
      [{ x: g.x, y: plan.groundY, z: g.z, yaw: 0, scale: [g.radius, 1] }],
      false,
    );
  }

  private add(
    scene: Scene,
    name: string,
    geometry: MeshBuilder,
    placed: readonly Placed[],
    twoSided: boolean,
  ): void {
    if (placed.length === 0) return;
    const mesh = new Mesh(name, scene);
    const data = new VertexData();
    data.positions = geometry.positions;
    data.normals = geometry.normals;
    data.colors = geometry.colors;
    data.indices = geometry.indices;
    data.applyToMesh(mesh, false);
    const material = new StandardMaterial(name, scene);
    material.diffuseColor = new Color3(1, 1, 1);
    material.specularColor = new Color3(0.04, 0.04, 0.04);
    material.backFaceCulling = !twoSided;
    if (twoSided) material.twoSidedLighting = true;
    mesh.material = material;
    mesh.useVertexColors = true;
    mesh.isPickable = false;
    const matrices = new Float32Array(placed.length * 16);
    const m = new Matrix();
    const q = new Quaternion();
    const s = new Vector3();
    const t = new Vector3();
    placed.forEach((p, i) => {
      const [h, v] = typeof p.scale === 'number' ? [p.scale, p.scale] : p.scale;
      s.set(h, v, h);
      t.set(p.x, p.y, p.z);
      Quaternion.RotationYawPitchRollToRef(p.yaw, 0, 0, q);
      Matrix.ComposeToRef(s, q, t, m);
      m.copyToArray(matrices, i * 16);
    });
    mesh.thinInstanceSetBuffer('matrix', matrices, 16, true);
    mesh.thinInstanceSetBuffer('color', tints(placed), 4, true);
    // The instances' bounds, not the template's at the origin: otherwise the frustum culls them all.
    mesh.thinInstanceRefreshBoundingInfo(false);
    mesh.freezeWorldMatrix();
    material.freeze();
    this.meshes.push(mesh);
    this.materials.push(material);
  }

  /** Triangles drawn per frame if everything were in view. */
  get triangleCount(): number {
    let total = 0;
    for (const mesh of this.meshes)
      total += (mesh.getTotalIndices() / 3) * Math.max(1, mesh.thinInstanceCount);
    return total;
  }

  dispose(): void {
    for (const mesh of this.meshes) mesh.dispose();
    for (const material of this.materials) material.dispose();
  }
}
