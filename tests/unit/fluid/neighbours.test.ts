import { describe, expect, it } from 'vitest';
import { CellSort, GridGeometry } from '../../../src/fluid/grid';
import { bruteForceNeighbours } from '../../../testing/bruteForce';
import type { Vec3 } from '../../../src/core/vec';

/** Neighbours within `radius` of each point, found through the grid's 9 row ranges. */
function gridNeighbours(
  positions: Float32Array,
  n: number,
  min: Vec3,
  max: Vec3,
  radius: number,
): number[][] {
  const grid = new GridGeometry(min, max, radius);
  const sort = new CellSort(grid, n);
  sort.sort(positions, n);
  const rows = new Int32Array(18);
  const out: number[][] = [];
  for (let i = 0; i < n; i++) {
    const x = positions[4 * i];
    const y = positions[4 * i + 1];
    const z = positions[4 * i + 2];
    const count = grid.neighbourRows(grid.axisCell(x, 0), grid.axisCell(y, 1), grid.axisCell(z, 2), rows);
    const list: number[] = [];
    for (let r = 0; r < count; r++) {
      for (let s = sort.cellStarts[rows[2 * r]]; s < sort.cellStarts[rows[2 * r + 1] + 1]; s++) {
        const j = sort.order[s];
        const dx = x - positions[4 * j];
        const dy = y - positions[4 * j + 1];
        const dz = z - positions[4 * j + 2];
        if (dx * dx + dy * dy + dz * dz < radius * radius) list.push(j);
      }
    }
    out.push(list.sort((a, b) => a - b));
  }
  return out;
}

function seeded(seed: number): () => number {
  let s = seed;
  return () => {
    s = (s * 1664525 + 1013904223) >>> 0;
    return s / 4294967296;
  };
}

function pack(points: Vec3[]): Float32Array {
  const out = new Float32Array(4 * points.length);
  points.forEach((p, i) => out.set(p, 4 * i));
  return out;
}

describe('uniform grid neighbour search (counting sort)', () => {
  const min: Vec3 = [-1, 0, 0.5];
  const max: Vec3 = [1, 1.3, 1.7];
  const h = 0.1;

  function compare(points: Vec3[]): void {
    const positions = pack(points);
    const expected = bruteForceNeighbours(positions, points.length, h);
    const actual = gridNeighbours(positions, points.length, min, max, h);
    expect(actual).toEqual(expected);
  }

  it('equals brute force on a random cloud', () => {
    const random = seeded(1);
    const points: Vec3[] = [];
    for (let i = 0; i < 3000; i++) points.push([min[0] + 2 * random(), 1.3 * random(), 0.5 + 1.2 * random()]);
    compare(points);
  });

  it('equals brute force for points exactly on cell faces and at the domain corners', () => {
    const points: Vec3[] = [];
    // Lattice with spacing h/2: every other point lies on a cell face.
    for (let i = 0; i <= 8; i++)
      for (let j = 0; j <= 6; j++)
        for (let k = 0; k <= 6; k++) points.push([min[0] + (i * h) / 2, (j * h) / 2, 0.5 + (k * h) / 2]);
    for (const x of [min[0], max[0]])
      for (const y of [min[1], max[1]]) for (const z of [min[2], max[2]]) points.push([x, y, z]);
    // Just inside the max corner, and just outside every wall (clamped into edge cells).
    points.push(
      [max[0] - 1e-6, max[1] - 1e-6, max[2] - 1e-6],
      [min[0] - 0.01, 0.5, 1],
      [max[0] + 0.01, 0.5, 1],
      [0, max[1] + 0.02, 1],
    );
    compare(points);
  });

  it('equals brute force with many points in one cell', () => {
    const random = seeded(7);
    const points: Vec3[] = [];
    for (let i = 0; i < 500; i++)
      points.push([0.3 + 0.1 * random(), 0.6 + 0.1 * random(), 1 + 0.1 * random()]);
    for (let i = 0; i < 300; i++) points.push([min[0] + 2 * random(), 1.3 * random(), 0.5 + 1.2 * random()]);
    compare(points);
  });

  it('sorts into a permutation grouped by cell', () => {
    const random = seeded(3);
    const n = 2000;
    const positions = new Float32Array(4 * n);
    for (let i = 0; i < n; i++)
      positions.set([min[0] + 2 * random(), 1.3 * random(), 0.5 + 1.2 * random()], 4 * i);
    const grid = new GridGeometry(min, max, h);
    const sort = new CellSort(grid, n);
    sort.sort(positions, n);
    expect(new Set(sort.order.slice(0, n)).size).toBe(n);
    for (let c = 0; c < grid.cellCount; c++) {
      for (let s = sort.cellStarts[c]; s < sort.cellStarts[c + 1]; s++) {
        const i = sort.order[s];
        expect(grid.cellIndexOf(positions[4 * i], positions[4 * i + 1], positions[4 * i + 2])).toBe(c);
      }
    }
    expect(sort.cellStarts[grid.cellCount]).toBe(n);
  });
});
