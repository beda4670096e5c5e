import { CpuSolver, type FluidSetup } from './cpuSolver';
import { FireRelaxation } from './relaxation';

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
  // One solver for every iteration: each needs only the sort and the densities. On the reference
  // kernels, as relaxFluid: a scene's initial state does not depend on which kernels load.
  const solver = new CpuSolver({ ...setup, bodies: [], kernels: 'js' });
  for (let it = 0; it < iterations; it++) {
    solver.sortParticles();
    solver.computeDensities();
    const { positions: pos, boundary, boundaryCellStarts: bStarts, grid, densities, ids } = solver;
    const { h, h2, densityGradientCoefficient: gradC } = solver.kernels;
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
          const r2 = dx * dx + dy * dy + dz * dz;
          if (r2 >= h2 || r2 === 0) continue;
          nearWall = true;
          // ∇W = gradC (h − r)² r⃗/r, the density kernel's gradient.
          const r = Math.sqrt(r2);
          const s = (boundary[4 * b + 3] * gradC * (h - r) * (h - r)) / r;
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

/**
 * Relaxes the fluid for `seconds` of solver time toward a minimum of its own SPH energy before
 * t = 0 (FIRE, relaxation.ts): bodies held where they are, emitters off. The pre-compressed lattice
 * is only near that minimum: released as built, a 6-column tank at rest rearranged, then rang at
 * its acoustic period (±50–80% of ρ0·g·depth at a probe) with kinetic energy ~1e-3 J/kg.
 * Writes the relaxed positions into `setup` (velocities are left as the scene set them).
 * Game pools relax in their own solver instead (CpuFluidPool), on whatever kernels it runs.
 */
export function relaxFluid(setup: FluidSetup, seconds: number): void {
  if (seconds <= 0) return;
  // On the TypeScript reference kernels whatever the setup asks: FIRE's path to the minimum is
  // chaotic (positions moved by 1e-7 m before relaxing moved a 6-column tank's probes by up to 2%
  // of ρ0·g·depth afterwards), so on the f32 WASM kernels a scene would settle into another state,
  // and the same scene would start differently where WASM loads and where it does not.
  const solver = new CpuSolver({
    ...setup,
    velocities: undefined,
    emitters: [],
    integrateBodies: false,
    kernels: 'js',
  });
  solver.relaxation = new FireRelaxation();
  while (solver.time < seconds) solver.step(undefined, seconds - solver.time + 1e-12);
  writePositionsBack(solver, setup);
}
