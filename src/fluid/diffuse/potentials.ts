import type { GridGeometry } from '../grid';
import type { FluidParams } from '../params';
import type { Box } from '../../core/box';
import { clampMap, type DiffuseParams } from './diffuseParams';

/**
 * What the diffuse material reads from a fluid solver after its step (CpuSolver has every field):
 * the integrated positions and velocities in the slots of the step's sort, whose cellStarts
 * still index them (a particle has moved less than a cell since), the densities of that step, the
 * slots' ids, and the sorted walls. Nothing here is written.
 */
export interface DiffuseFluid {
  readonly count: number;
  readonly positions: Float32Array;
  readonly velocities: Float32Array;
  readonly densities: Float32Array;
  readonly ids: Uint32Array;
  readonly cellStarts: Uint32Array;
  readonly boundary: Float32Array;
  readonly boundaryCellStarts: Uint32Array;
  readonly grid: GridGeometry;
  readonly domain: Box;
  readonly params: FluidParams;
}

/** −45/(π h⁶) in the spiky gradient, as a magnitude: |∇W| = 45/(π h⁶)(h − r)². */
function spikyGradientMagnitude(h: number): number {
  return 45 / (Math.PI * h ** 6);
}

/**
 * The outward surface normal of every fluid particle, unnormalised, vec4 (x, y, z, h·|n|):
 * n_i = −∇c_i = Σ_j V_j |∇W_ij| x̂_ij over fluid (V = m/ρ) and wall samples (V = Ψ/ρ0), so it
 * points away from where the fluid is, and a particle beside a wall is not taken for a surface.
 */
export function surfaceNormals(fluid: DiffuseFluid, rows: Int32Array, out: Float32Array): void {
  const {
    positions: pos,
    densities,
    cellStarts: starts,
    boundary,
    boundaryCellStarts: bStarts,
    grid,
  } = fluid;
  const h = fluid.params.smoothingRadius;
  const h2 = h * h;
  const m = fluid.params.particleMass;
  const invRho0 = 1 / fluid.params.restDensity;
  const gradient = spikyGradientMagnitude(h);
  for (let i = 0; i < fluid.count; i++) {
    const xi = pos[4 * i];
    const yi = pos[4 * i + 1];
    const zi = pos[4 * i + 2];
    const rowCount = grid.neighbourRows(
      grid.axisCell(xi, 0),
      grid.axisCell(yi, 1),
      grid.axisCell(zi, 2),
      rows,
    );
    let nx = 0;
    let ny = 0;
    let nz = 0;
    for (let r = 0; r < rowCount; r++) {
      const first = rows[2 * r];
      const last = rows[2 * r + 1] + 1;
      for (let j = starts[first], end = starts[last]; j < end; j++) {
        const dx = xi - pos[4 * j];
        const dy = yi - pos[4 * j + 1];
        const dz = zi - pos[4 * j + 2];
        const r2 = dx * dx + dy * dy + dz * dz;
        if (r2 >= h2 || r2 === 0) continue;
        const dist = Math.sqrt(r2);
        const scale = ((m / densities[j]) * (h - dist) * (h - dist)) / dist;
        nx += scale * dx;
        ny += scale * dy;
        nz += scale * dz;
      }
      for (let b = bStarts[first], end = bStarts[last]; b < end; b++) {
        const dx = xi - boundary[4 * b];
        const dy = yi - boundary[4 * b + 1];
        const dz = zi - boundary[4 * b + 2];
        const r2 = dx * dx + dy * dy + dz * dz;
        if (r2 >= h2 || r2 === 0) continue;
        const dist = Math.sqrt(r2);
        const scale = (boundary[4 * b + 3] * invRho0 * (h - dist) * (h - dist)) / dist;
        nx += scale * dx;
        ny += scale * dy;
        nz += scale * dz;
      }
    }
    out[4 * i] = gradient * nx;
    out[4 * i + 1] = gradient * ny;
    out[4 * i + 2] = gradient * nz;
    out[4 * i + 3] = h * gradient * Math.hypot(nx, ny, nz);
  }
}

/**
 * The expected number of diffuse particles fluid slot i spawns in a step of dt (the paper's
 * n = I_k (k_ta I_ta + k_wc I_wc) Δt), from its clamp-mapped potentials:
 * - I_k: kinetic energy per unit mass ½|v_i|²;
 * - I_ta: trapped air, v_diff = Σ_j |v_ij| (1 − v̂_ij·x̂_ij) W̃_ij (large where neighbours approach);
 * - I_wc: wave crests, on the surface (h|n_i| ≥ surfaceThreshold) moving outwards (v̂_i·n̂_i ≥
 *   crestAlignment): κ_i = Σ_j (1 − n̂_i·n̂_j) W̃_ij over neighbours below i (x̂_ji·n̂_i < 0).
 * W̃(r) = 1 − r/h. `normals` from surfaceNormals.
 */
export function expectedSpawns(
  fluid: DiffuseFluid,
  i: number,
  normals: Float32Array,
  params: DiffuseParams,
  dt: number,
  rows: Int32Array,
): number {
  const { positions: pos, velocities: vel, cellStarts: starts, grid } = fluid;
  const vxi = vel[4 * i];
  const vyi = vel[4 * i + 1];
  const vzi = vel[4 * i + 2];
  const speed2 = vxi * vxi + vyi * vyi + vzi * vzi;
  const kinetic = clampMap(0.5 * speed2, params.kineticMin, params.kineticMax);
  if (kinetic <= 0) return 0;
  const h = fluid.params.smoothingRadius;
  const h2 = h * h;
  const xi = pos[4 * i];
  const yi = pos[4 * i + 1];
  const zi = pos[4 * i + 2];
  const normalLength = Math.hypot(normals[4 * i], normals[4 * i + 1], normals[4 * i + 2]);
  const speed = Math.sqrt(speed2);
  const onSurface = normals[4 * i + 3] >= params.surfaceThreshold;
  const nix = onSurface ? normals[4 * i] / normalLength : 0;
  const niy = onSurface ? normals[4 * i + 1] / normalLength : 0;
  const niz = onSurface ? normals[4 * i + 2] / normalLength : 0;
  const crest = onSurface && (vxi * nix + vyi * niy + vzi * niz) / speed >= params.crestAlignment;
  let velocityDifference = 0;
  let curvature = 0;
  const rowCount = grid.neighbourRows(grid.axisCell(xi, 0), grid.axisCell(yi, 1), grid.axisCell(zi, 2), rows);
  for (let r = 0; r < rowCount; r++) {
    for (let j = starts[rows[2 * r]], end = starts[rows[2 * r + 1] + 1]; j < end; j++) {
      const dx = xi - pos[4 * j];
      const dy = yi - pos[4 * j + 1];
      const dz = zi - pos[4 * j + 2];
      const r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= h2 || r2 === 0) continue;
      const dist = Math.sqrt(r2);
      const weight = 1 - dist / h;
      const dvx = vxi - vel[4 * j];
      const dvy = vyi - vel[4 * j + 1];
      const dvz = vzi - vel[4 * j + 2];
      const relative = Math.sqrt(dvx * dvx + dvy * dvy + dvz * dvz);
      if (relative > 0) velocityDifference += (relative - (dvx * dx + dvy * dy + dvz * dz) / dist) * weight;
      if (!crest) continue;
      // x̂_ji·n̂_i < 0: j lies below i's surface, where a convex crest curves away.
      if (-(dx * nix + dy * niy + dz * niz) >= 0) continue;
      // Neighbours inside the fluid count as aligned: their normals are the lattice's noise (in a tank
      // at rest they alternate ±0.27 h⁻¹ layer by layer), which would read a flat surface as curved.
      if (normals[4 * j + 3] < params.surfaceThreshold) continue;
      const njLength = normals[4 * j + 3] / h;
      const alignment =
        (nix * normals[4 * j] + niy * normals[4 * j + 1] + niz * normals[4 * j + 2]) / njLength;
      curvature += (1 - alignment) * weight;
    }
  }
  const trappedAir = clampMap(velocityDifference, params.trappedAirMin, params.trappedAirMax);
  const waveCrest = clampMap(curvature, params.waveCrestMin, params.waveCrestMax);
  return kinetic * (params.trappedAirRate * trappedAir + params.waveCrestRate * waveCrest) * dt;
}
