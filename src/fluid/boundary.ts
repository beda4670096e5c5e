import { CellSort, GridGeometry } from './grid';
import { SphKernels } from './kernels';
import type { Box, Vec3 } from './vec';

/**
 * Points on the surface of a box, about `spacing` apart, edges and corners once each.
 * Each axis is divided evenly so the samples land exactly on the edges.
 */
export function sampleBoxSurface(box: Box, spacing: number): Vec3[] {
  const n = [0, 1, 2].map((a) => Math.max(1, Math.round((box.max[a] - box.min[a]) / spacing)));
  const step = [0, 1, 2].map((a) => (box.max[a] - box.min[a]) / n[a]);
  const points: Vec3[] = [];
  for (let k = 0; k <= n[2]; k++) {
    for (let j = 0; j <= n[1]; j++) {
      const onYZFace = k === 0 || k === n[2] || j === 0 || j === n[1];
      for (let i = 0; i <= n[0]; i++) {
        if (!onYZFace && i !== 0 && i !== n[0]) continue;
        points.push([box.min[0] + i * step[0], box.min[1] + j * step[1], box.min[2] + k * step[2]]);
      }
    }
  }
  return points;
}

/**
 * Boundary particles in the manner of Akinci et al. 2012: one layer of samples on every
 * solid surface, each with Ψ_b = ρ0·V_b, V_b = 1 / Σ_k W_bk over nearby boundary samples
 * (including itself). Ψ corrects for uneven sampling, so a fluid particle next to a wall
 * gets its missing density from the wall and feels the wall's pressure.
 * Returns vec4 records (x, y, z, Ψ): the layout the GPU solver binds as well.
 */
export function createBoundaryParticles(
  points: Vec3[],
  smoothingRadius: number,
  restDensity: number,
): Float32Array {
  const n = points.length;
  const packed = new Float32Array(4 * n);
  if (n === 0) return packed;
  const min: Vec3 = [Infinity, Infinity, Infinity];
  const max: Vec3 = [-Infinity, -Infinity, -Infinity];
  points.forEach((p, i) => {
    for (let a = 0; a < 3; a++) {
      packed[4 * i + a] = p[a];
      min[a] = Math.min(min[a], p[a]);
      max[a] = Math.max(max[a], p[a]);
    }
  });
  const kernels = new SphKernels(smoothingRadius);
  const sorter = new CellSort(new GridGeometry(min, max, smoothingRadius), n);
  sorter.sort(packed, n);
  const rows = new Int32Array(18);
  const g = sorter.geometry;
  for (let i = 0; i < n; i++) {
    const x = packed[4 * i];
    const y = packed[4 * i + 1];
    const z = packed[4 * i + 2];
    const rowCount = g.neighbourRows(g.axisCell(x, 0), g.axisCell(y, 1), g.axisCell(z, 2), rows);
    let sum = 0;
    for (let r = 0; r < rowCount; r++) {
      for (
        let s = sorter.cellStarts[rows[2 * r]], end = sorter.cellStarts[rows[2 * r + 1] + 1];
        s < end;
        s++
      ) {
        const k = sorter.order[s];
        const dx = x - packed[4 * k];
        const dy = y - packed[4 * k + 1];
        const dz = z - packed[4 * k + 2];
        sum += kernels.poly6(dx * dx + dy * dy + dz * dz);
      }
    }
    packed[4 * i + 3] = restDensity / sum;
  }
  return packed;
}

/**
 * Distance from a flat, Akinci-sampled wall at which a lattice layer of fluid has exactly the
 * density of the lattice's interior. A single boundary layer with Ψ = ρ0/ΣW stands for the whole
 * half-space behind the wall, so fluid at the usual d/2 from it reads ~1.5·ρ0 and explodes on the
 * first step; started at this offset (≈ 1.1·d for h = 1.9·d) the tank begins at rest.
 */
export function wallRestOffset(smoothingRadius: number, spacing: number): number {
  const kernels = new SphKernels(smoothingRadius);
  const reach = Math.ceil(smoothingRadius / spacing);
  let sheet = 0;
  let interior = 0;
  let halfSpace = 0;
  for (let i = -reach; i <= reach; i++) {
    for (let j = -reach; j <= reach; j++) {
      const r2 = (i * i + j * j) * spacing * spacing;
      sheet += kernels.poly6(r2);
      for (let k = -reach; k <= reach; k++) {
        const w = kernels.poly6(r2 + k * k * spacing * spacing);
        interior += w;
        if (k >= 0) halfSpace += w;
      }
    }
  }
  const volume = 1 / sheet;
  const wallDensity = (delta: number): number => {
    let sum = 0;
    for (let i = -reach; i <= reach; i++) {
      for (let j = -reach; j <= reach; j++)
        sum += kernels.poly6((i * i + j * j) * spacing * spacing + delta * delta);
    }
    return (volume * sum) / spacing ** 3;
  };
  // Wall density falls with distance; find where fluid + wall = interior, by bisection.
  const missing = interior - halfSpace;
  let lo = 0;
  let hi = smoothingRadius;
  if (wallDensity(hi) >= missing) return hi;
  for (let it = 0; it < 60; it++) {
    const mid = 0.5 * (lo + hi);
    if (wallDensity(mid) > missing) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}
