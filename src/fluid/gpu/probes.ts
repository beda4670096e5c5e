import type { GridGeometry } from '../grid';
import type { Vec3 } from '../vec';
import type { GpuFluidState } from './gpuSolver';

/**
 * diagnostics.probePressure on a GPU read-back (that one takes a CpuSolver): the Shepard-
 * normalised average Σ V_j p_j W / Σ V_j W, V_j = m/ρ_j, over the grid neighbourhood of the
 * point; NaN when no particle is within h. Needs a state read after updateForces().
 */
export function probePressureOf(state: GpuFluidState, grid: GridGeometry, h2: number, point: Vec3): number {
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
