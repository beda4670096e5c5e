import { CpuSolver, type FluidSetup } from './cpuSolver';

/**
 * Moves the fluid particles next to walls so that each reads its hydrostatic target density at
 * t = 0. The lattice's layer spacing is pre-compressed for the column's weight, but the gap to a
 * wall answers to compression with the wall sheet's own stiffness: left as placed, the bottom layer
 * of a 20-layer tank read 1001.8 kg/m³ where 1005.3 holds the column up, fell at 11 g, and rang
 * for seconds. A few Newton steps on ρ_i(x_i) along ∇ρ_i close that gap (moves of ~0.01·d).
 * `targets[k]` is particle k's target density; NaN leaves it where it is (free-surface particles,
 * whose density is short of neighbours, not of compression). The gradient is the wall term's
 * alone: the particle's fluid neighbours move with it, layer by layer, so only the gap changes.
 */
export function balanceDensityAtWalls(
  setup: FluidSetup,
  targets: Float64Array,
  spacing: number,
  iterations = 4,
): void {
  if (setup.boundary.length === 0) return;
  const maxMove = 0.05 * spacing;
  // One solver for every iteration: each needs only the sort and the densities.
  const solver = new CpuSolver({ ...setup, bodies: [] });
  for (let it = 0; it < iterations; it++) {
    solver.sortParticles();
    solver.computeDensities();
    const { positions: pos, boundary, boundaryCellStarts: bStarts, grid, densities, ids } = solver;
    const { h2, poly6GradientCoefficient: gradC } = solver.kernels;
    const rows = new Int32Array(18);
    for (let i = 0; i < solver.count; i++) {
      const id = ids[i];
      const target = targets[id];
      if (!Number.isFinite(target)) continue;
      const xi = pos[4 * i];
      const yi = pos[4 * i + 1];
      const zi = pos[4 * i + 2];
      const rowCount = grid.neighbourRows(
        grid.axisCell(xi, 0),
        grid.axisCell(yi, 1),
        grid.axisCell(zi, 2),
        rows,
      );
      let gx = 0;
      let gy = 0;
      let gz = 0;
      let nearWall = false;
      for (let r = 0; r < rowCount; r++) {
        const first = rows[2 * r];
        const last = rows[2 * r + 1] + 1;
        for (let b = bStarts[first]; b < bStarts[last]; b++) {
          const dx = xi - boundary[4 * b];
          const dy = yi - boundary[4 * b + 1];
          const dz = zi - boundary[4 * b + 2];
          const q = h2 - (dx * dx + dy * dy + dz * dz);
          if (q <= 0) continue;
          nearWall = true;
          const s = boundary[4 * b + 3] * gradC * q * q;
          gx += s * dx;
          gy += s * dy;
          gz += s * dz;
        }
      }
      const g2 = gx * gx + gy * gy + gz * gz;
      if (!nearWall || g2 === 0) continue;
      const step = (0.5 * (target - densities[i])) / g2;
      let mx = step * gx;
      let my = step * gy;
      let mz = step * gz;
      const length = Math.hypot(mx, my, mz);
      if (length > maxMove) {
        mx *= maxMove / length;
        my *= maxMove / length;
        mz *= maxMove / length;
      }
      // In the solver's own slots: no other particle's step this sweep reads this one's position.
      pos[4 * i] += mx;
      pos[4 * i + 1] += my;
      pos[4 * i + 2] += mz;
    }
  }
  writePositionsBack(solver, setup);
}

/** The solver's positions, in its sorted slots, back into the setup's original particle order. */
function writePositionsBack(solver: CpuSolver, setup: FluidSetup): void {
  const { positions: pos, ids } = solver;
  for (let i = 0; i < solver.count; i++)
    for (let a = 0; a < 3; a++) setup.positions[4 * ids[i] + a] = pos[4 * i + a];
}

/** Rate (1/s) at which settleFluid damps velocities: about the tank's slosh rate, ~7 acoustic periods per 1/e at d = 0.01 m. */
export const SETTLE_DAMPING_RATE = 30;

/**
 * Lets the fluid settle for `seconds` into the discrete equilibrium of its own SPH forces before
 * t = 0: symplectic steps under gravity with every velocity damped by e^(−rate·dt), bodies held
 * where they are, emitters off. The pre-compressed lattice is only near that equilibrium: released
 * as built, a 6-column tank at rest rearranged, then rang at its acoustic period (±50–80% of
 * ρ0·g·depth at a probe) with kinetic energy ~1e-3 J/kg, and α = 0.05 takes seconds to damp it.
 * Settled for 1 s it keeps ~1e-6 J/kg after release. The damper acts only here, never in the run.
 * Writes the settled positions into `setup` (velocities are left as the scene set them).
 */
export function settleFluid(setup: FluidSetup, seconds: number, rate = SETTLE_DAMPING_RATE): void {
  if (seconds <= 0) return;
  const solver = new CpuSolver({ ...setup, velocities: undefined, emitters: [], integrateBodies: false });
  solver.velocityDamping = rate;
  while (solver.time < seconds) solver.step(undefined, seconds - solver.time + 1e-12);
  writePositionsBack(solver, setup);
}
