import { CellSort, GridGeometry } from './grid';
import { SphKernels } from './kernels';
import type { Vec3 } from '../core/vec';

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
  densityScale: number,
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
  const kernels = new SphKernels(smoothingRadius, densityScale);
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
        sum += kernels.density(dx * dx + dy * dy + dz * dz);
      }
    }
    packed[4 * i + 3] = restDensity / sum;
  }
  return packed;
}

/**
 * Boundary samples per fluid spacing along a surface. Sampling at d/2 was tried against the
 * corrugation of a sheet sampled at d: once the walls were placed where the scene says and the mass
 * calibrated, tanks 4 to 10 columns wide read the same at d and at d/2 (4 columns: −6 to −13% both),
 * and d/2 cost 20% more in the density pass (4× the candidates near walls). So: d.
 */
export const BOUNDARY_SAMPLES_PER_SPACING = 1;

/**
 * Body samples per spacing: bodies are small and few, and at d a 3·d-thick plank floated 14% low
 * (0.514 submerged for 0.6) where at d/2 it floats 6.5% low; the cost is paid only beside bodies.
 */
export const BODY_SAMPLES_PER_SPACING = 2;

/**
 * Distance from a flat, Akinci-sampled wall at which a lattice layer of fluid has exactly the
 * density of the lattice's interior. A single boundary layer with Ψ = ρ0/ΣW stands for the whole
 * half-space behind the wall, so fluid at the usual d/2 from it reads ~1.5·ρ0 and explodes on the
 * first step; started at this offset (≈ 1.1·d for h = 1.9·d) the tank begins at rest.
 */
export function wallRestOffset(
  smoothingRadius: number,
  spacing: number,
  sampleSpacing = spacing / BOUNDARY_SAMPLES_PER_SPACING,
): number {
  const kernels = new SphKernels(smoothingRadius);
  const reach = Math.ceil(smoothingRadius / spacing);
  const sampleReach = Math.ceil(smoothingRadius / sampleSpacing);
  let sheet = 0;
  let interior = 0;
  let halfSpace = 0;
  for (let i = -sampleReach; i <= sampleReach; i++) {
    for (let j = -sampleReach; j <= sampleReach; j++)
      sheet += kernels.density((i * i + j * j) * sampleSpacing ** 2);
  }
  for (let i = -reach; i <= reach; i++) {
    for (let j = -reach; j <= reach; j++) {
      const r2 = (i * i + j * j) * spacing * spacing;
      for (let k = -reach; k <= reach; k++) {
        const w = kernels.density(r2 + k * k * spacing * spacing);
        interior += w;
        if (k >= 0) halfSpace += w;
      }
    }
  }
  const volume = 1 / sheet;
  const wallDensity = (delta: number): number => {
    let sum = 0;
    for (let i = -sampleReach; i <= sampleReach; i++) {
      for (let j = -sampleReach; j <= sampleReach; j++)
        sum += kernels.density((i * i + j * j) * sampleSpacing ** 2 + delta * delta);
    }
    return volume * sum;
  };
  // Wall density falls with distance; find where fluid + wall = ρ0, by bisection. The fluid's mass
  // is calibrated to the lattice (m = ρ0/interior), so its half space gives ρ0·halfSpace/interior.
  const missing = (interior - halfSpace) / interior;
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

/**
 * How far a single Akinci sheet sits behind the surface it stands for: fluid next to a sheet
 * rests at δ = wallRestOffset from it, and the first fluid layer of a lattice that fills a box
 * exactly lies d/2 inside the box. Sheets moved out by δ − d/2 make the fluid's effective surface
 * meet the nominal wall, so a box holds N·d³ of its volume (Adami 2012's layered walls place the
 * first fluid layer at d/2 for the same reason).
 */
export function boundarySheetInset(
  smoothingRadius: number,
  spacing: number,
  sampleSpacing = spacing / BOUNDARY_SAMPLES_PER_SPACING,
): number {
  return Math.max(0, wallRestOffset(smoothingRadius, spacing, sampleSpacing) - spacing / 2);
}

/**
 * β on the Akinci boundary pressure −β Ψ_b (p_i/ρ_i²) ∇W, so that a wall holds the first fluid layer
 * where its density is right (δ = wallRestOffset), not closer. For uniform pressure p the missing
 * fluid behind a wall would push the layer with 2·m·p/ρ²·Σ_missing ∇W (both pair terms, p_i and
 * p_j); the sheet pushes with Ψ·p/ρ²·Σ_sheet ∇W. Without β the layer settled 0.36·d from the wall
 * instead of 0.5·d; with it at 0.53·d, but a 6-column tank then read 10% high and rang, so it is not
 * the default (params.ts): an option for scenes that need the layer exactly at d/2.
 */
export function boundaryPressureCorrection(
  smoothingRadius: number,
  spacing: number,
  sampleSpacing = spacing / BOUNDARY_SAMPLES_PER_SPACING,
): number {
  const h = smoothingRadius;
  const kernels = new SphKernels(h);
  const delta = wallRestOffset(h, spacing, sampleSpacing);
  const normalGradient = (u2: number, z: number): number => {
    const r = Math.sqrt(u2 + z * z);
    return r > 0 && r < h ? ((h - r) ** 2 * z) / r : 0;
  };
  const sampleReach = Math.ceil(h / sampleSpacing);
  let sheetDensity = 0;
  let sheetGradient = 0;
  for (let i = -sampleReach; i <= sampleReach; i++) {
    for (let j = -sampleReach; j <= sampleReach; j++) {
      const u2 = (i * i + j * j) * sampleSpacing ** 2;
      sheetDensity += kernels.density(u2);
      sheetGradient += normalGradient(u2, delta);
    }
  }
  const reach = Math.ceil(h / spacing);
  let lattice = 0;
  let missingGradient = 0;
  for (let i = -reach; i <= reach; i++) {
    for (let j = -reach; j <= reach; j++) {
      const u2 = (i * i + j * j) * spacing ** 2;
      for (let k = -reach; k <= reach; k++) {
        lattice += kernels.density(u2 + k * k * spacing ** 2);
        if (k >= 1) missingGradient += normalGradient(u2, k * spacing);
      }
    }
  }
  // Ψ = ρ0/ΣW_sheet, m = ρ0/ΣW_lattice: ρ0 cancels.
  return (2 * missingGradient * sheetDensity) / (lattice * sheetGradient);
}
