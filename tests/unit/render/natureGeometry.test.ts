import { describe, expect, it } from 'vitest';
import type { MeshBuilder } from '../../../src/render/nature/meshBuilder';
import { SPECIES_SIZE, TREE_SPECIES } from '../../../src/render/nature/placement';
import {
  grassGeometry,
  groundGeometry,
  islandGeometry,
  rockGeometry,
  treeGeometry,
} from '../../../src/render/nature/treeGeometry';

/**
 * Fraction of triangles that face the way their vertex normals point, in Babylon's convention
 * (the cross product (b − a) × (c − a) points against the outward normal, as in CreateSphere).
 */
function facingOut(m: MeshBuilder): number {
  let good = 0;
  for (let t = 0; t < m.indices.length; t += 3) {
    const [a, b, c] = [m.indices[t], m.indices[t + 1], m.indices[t + 2]].map((i) => i * 3);
    const p = m.positions;
    const u = [p[b] - p[a], p[b + 1] - p[a + 1], p[b + 2] - p[a + 2]];
    const w = [p[c] - p[a], p[c + 1] - p[a + 1], p[c + 2] - p[a + 2]];
    const n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
    const nn = m.normals;
    const avg = [0, 1, 2].map((k) => nn[a + k] + nn[b + k] + nn[c + k]);
    if (n[0] * avg[0] + n[1] * avg[1] + n[2] * avg[2] < 0) good++;
  }
  return good / m.triangleCount;
}

function extent(m: MeshBuilder): { height: number; radius: number } {
  let height = 0;
  let radius = 0;
  for (let i = 0; i < m.positions.length; i += 3) {
    height = Math.max(height, m.positions[i + 1]);
    radius = Math.max(radius, Math.hypot(m.positions[i], m.positions[i + 2]));
  }
  return { height, radius };
}

describe('procedural nature meshes', () => {
  for (const species of TREE_SPECIES) {
    it(`${species}: trunk and foliage under 600 triangles, within its stated height and crown for any seed, facing out`, () => {
      const m = treeGeometry(species, 3);
      const size = extent(m);
      console.log(
        `${species}: ${m.triangleCount} triangles, height ${size.height.toFixed(2)} m, crown ${size.radius.toFixed(2)} m`,
      );
      expect(m.triangleCount).toBeGreaterThan(100);
      expect(m.triangleCount).toBeLessThan(600);
      expect(size.height).toBeLessThanOrEqual(SPECIES_SIZE[species].height * 1.05);
      expect(size.height).toBeGreaterThan(SPECIES_SIZE[species].height * 0.8);
      // Placement keeps the stated crown out of the camera's clearance: the mesh must not exceed it.
      // (the largest over eight seeds: a level's seed picks the mesh).
      const widest = Math.max(
        ...[1, 2, 3, 4, 5, 6, 7, 8].map((seed) => extent(treeGeometry(species, seed)).radius),
      );
      expect(widest).toBeLessThanOrEqual(SPECIES_SIZE[species].crown);
      expect(
        Math.max(...[1, 2, 5, 8].map((seed) => extent(treeGeometry(species, seed)).height)),
      ).toBeLessThanOrEqual(SPECIES_SIZE[species].height * 1.05);
      expect(facingOut(m)).toBeGreaterThan(0.95);
      // Both bark (brown or white) and leaves (green-dominant) colours are present.
      let green = 0;
      for (let i = 0; i < m.colors.length; i += 4) if (m.colors[i + 1] > m.colors[i] * 1.3) green++;
      expect(green).toBeGreaterThan(0);
      expect(green).toBeLessThan(m.vertexCount);
    });
  }

  it('the species differ in shape, and a seed changes a tree', () => {
    const counts = TREE_SPECIES.map((s) => treeGeometry(s, 3).triangleCount);
    expect(new Set(counts).size).toBe(TREE_SPECIES.length);
    expect(treeGeometry('broadleaf', 4).positions).not.toEqual(treeGeometry('broadleaf', 3).positions);
  });

  it('islands, rocks and the ground face out; grass is a handful of blades', () => {
    for (const m of [islandGeometry(1), rockGeometry(1), groundGeometry(1)])
      expect(facingOut(m)).toBeGreaterThan(0.95);
    expect(grassGeometry(1).triangleCount).toBe(5);
  });
});
