import type { GridGeometry } from './grid';
import type { Vec3 } from '../core/vec';

/** What the reference solver exposes for measuring: the CPU solver, or a GPU solver's read-back. */
export interface FluidSnapshot {
  count: number;
  positions: Float32Array;
  velocities: Float32Array;
  densities: Float32Array;
  pressures: Float32Array;
}

/** Σ ½ m |v|² (J). */
export function kineticEnergy(s: Pick<FluidSnapshot, 'count' | 'velocities'>, particleMass: number): number {
  let sum = 0;
  for (let i = 0; i < s.count; i++) {
    const vx = s.velocities[4 * i];
    const vy = s.velocities[4 * i + 1];
    const vz = s.velocities[4 * i + 2];
    sum += vx * vx + vy * vy + vz * vz;
  }
  return 0.5 * particleMass * sum;
}

/** m Σ v (kg·m/s). */
export function totalMomentum(s: FluidSnapshot, particleMass: number): Vec3 {
  const p: Vec3 = [0, 0, 0];
  for (let i = 0; i < s.count; i++) for (let a = 0; a < 3; a++) p[a] += s.velocities[4 * i + a];
  return [p[0] * particleMass, p[1] * particleMass, p[2] * particleMass];
}

/** Largest x of any fluid particle: the front of a dam break. */
export function frontX(s: FluidSnapshot): number {
  let front = -Infinity;
  for (let i = 0; i < s.count; i++) front = Math.max(front, s.positions[4 * i]);
  return front;
}

/**
 * The `fraction` quantile of the particles' x (0.99: frontX99). The largest x follows single
 * droplets thrown ahead; Martin & Moyce measured the surge's leading edge.
 */
export function frontPercentile(s: FluidSnapshot, fraction: number): number {
  const xs = new Float32Array(s.count);
  for (let i = 0; i < s.count; i++) xs[i] = s.positions[4 * i];
  xs.sort();
  return xs[Math.min(s.count - 1, Math.max(0, Math.floor(fraction * (s.count - 1))))] ?? NaN;
}

/**
 * Compression error (ρ − ρ0)/ρ0, counted as 0 where ρ < ρ0: particles at a free surface
 * have incomplete neighbourhoods and read low without being wrong.
 */
export function densityErrors(s: FluidSnapshot, restDensity: number): { max: number; mean: number } {
  let max = 0;
  let sum = 0;
  for (let i = 0; i < s.count; i++) {
    const e = Math.max(0, (s.densities[i] - restDensity) / restDensity);
    sum += e;
    if (e > max) max = e;
  }
  return { max, mean: s.count > 0 ? sum / s.count : 0 };
}

/** Count of NaN/±Inf among positions, velocities, densities and pressures. */
export function countNonFinite(s: FluidSnapshot): number {
  let bad = 0;
  for (let i = 0; i < 4 * s.count; i++) {
    if (!Number.isFinite(s.positions[i])) bad++;
    if (!Number.isFinite(s.velocities[i])) bad++;
  }
  for (let i = 0; i < s.count; i++) {
    if (!Number.isFinite(s.densities[i])) bad++;
    if (!Number.isFinite(s.pressures[i])) bad++;
  }
  return bad;
}

/** A sorted particle state with its cell starts: the CPU solver itself, or a GPU solver's read-back. */
export interface SortedFluidState extends FluidSnapshot {
  /** Cell c holds slots [cellStarts[c], cellStarts[c + 1]) of the grid the state was sorted on. */
  cellStarts: Uint32Array;
}

/**
 * Pressure at a point: the Shepard-normalised kernel average Σ V_j p_j W / Σ V_j W with
 * V_j = m/ρ_j, so a probe near a wall or the surface is not biased by missing neighbours.
 * NaN when no particle is within h (the probe is in air). Needs densities of the sorted state.
 */
export function probePressure(state: SortedFluidState, grid: GridGeometry, h2: number, point: Vec3): number {
  const { positions: pos, densities, pressures, cellStarts } = state;
  const rows = new Int32Array(18);
  const rowCount = grid.neighbourRows(
    grid.axisCell(point[0], 0),
    grid.axisCell(point[1], 1),
    grid.axisCell(point[2], 2),
    rows,
  );
  let weighted = 0;
  let weights = 0;
  for (let r = 0; r < rowCount; r++) {
    for (let j = cellStarts[rows[2 * r]], end = cellStarts[rows[2 * r + 1] + 1]; j < end; j++) {
      const dx = point[0] - pos[4 * j];
      const dy = point[1] - pos[4 * j + 1];
      const dz = point[2] - pos[4 * j + 2];
      const q = h2 - (dx * dx + dy * dy + dz * dz);
      if (q <= 0) continue;
      const w = (q * q * q) / densities[j];
      weighted += w * pressures[j];
      weights += w;
    }
  }
  return weights > 0 ? weighted / weights : NaN;
}
