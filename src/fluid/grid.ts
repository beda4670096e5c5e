import type { Vec3 } from '../core/vec';

/**
 * A uniform grid over the domain box with cells at least h wide, indexed linearly
 * (x + nx·(y + ny·z)): a bounded pool needs no hash. A particle's neighbours lie in its
 * own cell and the 26 around it; since x varies fastest, the three cells of each x-row
 * are contiguous after sorting, so a neighbourhood is 9 contiguous ranges, not 27.
 */
export class GridGeometry {
  readonly origin: Vec3;
  readonly cellSize: number;
  readonly dims: Vec3;
  readonly cellCount: number;

  constructor(min: Vec3, max: Vec3, cellSize: number) {
    if (!(cellSize > 0)) throw new RangeError(`grid cell size must be positive, got ${cellSize}`);
    this.origin = [min[0], min[1], min[2]];
    this.cellSize = cellSize;
    this.dims = [0, 1, 2].map((a) => Math.max(1, Math.ceil((max[a] - min[a]) / cellSize))) as Vec3;
    this.cellCount = this.dims[0] * this.dims[1] * this.dims[2];
  }

  /** Cell coordinate along one axis, clamped to the grid (points on or past a wall fall in the edge cell). */
  axisCell(value: number, axis: 0 | 1 | 2): number {
    const c = Math.floor((value - this.origin[axis]) / this.cellSize);
    const n = this.dims[axis];
    return c < 0 ? 0 : c >= n ? n - 1 : c;
  }

  cellIndexOf(x: number, y: number, z: number): number {
    return this.axisCell(x, 0) + this.dims[0] * (this.axisCell(y, 1) + this.dims[1] * this.axisCell(z, 2));
  }

  /**
   * Writes the neighbourhood of cell (cx, cy, cz) as pairs [firstCell, lastCell] of
   * x-rows into `rows` (length ≥ 18); returns the number of rows (≤ 9).
   */
  neighbourRows(cx: number, cy: number, cz: number, rows: Int32Array): number {
    const [nx, ny, nz] = this.dims;
    const x0 = cx > 0 ? cx - 1 : 0;
    const x1 = cx < nx - 1 ? cx + 1 : nx - 1;
    let count = 0;
    for (let z = cz > 0 ? cz - 1 : 0, zEnd = cz < nz - 1 ? cz + 1 : nz - 1; z <= zEnd; z++) {
      for (let y = cy > 0 ? cy - 1 : 0, yEnd = cy < ny - 1 ? cy + 1 : ny - 1; y <= yEnd; y++) {
        const rowBase = nx * (y + ny * z);
        rows[2 * count] = rowBase + x0;
        rows[2 * count + 1] = rowBase + x1;
        count++;
      }
    }
    return count;
  }
}

/**
 * Counting sort of particles by cell (Hoetzlein 2014), rebuilt every step in O(n + cells):
 * (1) each particle's cell, counting per cell and keeping its rank within the cell;
 * (2) exclusive prefix sum of the counts gives each cell's start;
 * (3) scatter: particle i goes to slot start[cell] + rank.
 * `order[slot]` is the old index of the particle now in `slot`; cell c holds slots
 * [cellStarts[c], cellStarts[c + 1]). Stable, so the result is deterministic.
 */
export class CellSort {
  readonly geometry: GridGeometry;
  readonly cellStarts: Uint32Array;
  private readonly cellCounts: Uint32Array;
  private particleCells: Uint32Array;
  private ranks: Uint32Array;
  order: Uint32Array;

  constructor(geometry: GridGeometry, capacity: number) {
    this.geometry = geometry;
    this.cellStarts = new Uint32Array(geometry.cellCount + 1);
    this.cellCounts = new Uint32Array(geometry.cellCount);
    this.particleCells = new Uint32Array(capacity);
    this.ranks = new Uint32Array(capacity);
    this.order = new Uint32Array(capacity);
  }

  /** Sorts the first n points of a vec4-strided position array. */
  sort(positions: Float32Array, n: number): void {
    if (n > this.order.length) {
      this.particleCells = new Uint32Array(n);
      this.ranks = new Uint32Array(n);
      this.order = new Uint32Array(n);
    }
    const g = this.geometry;
    const counts = this.cellCounts;
    const starts = this.cellStarts;
    const cells = this.particleCells;
    const ranks = this.ranks;
    counts.fill(0);
    for (let i = 0; i < n; i++) {
      const cell = g.cellIndexOf(positions[4 * i], positions[4 * i + 1], positions[4 * i + 2]);
      cells[i] = cell;
      ranks[i] = counts[cell]++;
    }
    let running = 0;
    for (let c = 0; c < g.cellCount; c++) {
      starts[c] = running;
      running += counts[c];
    }
    starts[g.cellCount] = running;
    const order = this.order;
    for (let i = 0; i < n; i++) order[starts[cells[i]] + ranks[i]] = i;
  }
}

/** Gathers a strided array into `target` in sorted order: target[slot] = source[order[slot]]. */
export function gather(
  source: Float32Array | Uint32Array,
  target: Float32Array | Uint32Array,
  order: Uint32Array,
  n: number,
  stride: number,
): void {
  if (stride === 4) {
    for (let s = 0; s < n; s++) {
      const o = 4 * order[s];
      const t = 4 * s;
      target[t] = source[o];
      target[t + 1] = source[o + 1];
      target[t + 2] = source[o + 2];
      target[t + 3] = source[o + 3];
    }
  } else {
    for (let s = 0; s < n; s++)
      for (let k = 0; k < stride; k++) target[stride * s + k] = source[stride * order[s] + k];
  }
}
