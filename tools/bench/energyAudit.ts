/**
 * npm run bench:energy [-- --quick]
 * The CPU solver's energy budget with every dissipation off (α = 0, μ = 0, no damping): a report, not a
 * test. An SPH whose forces derive from its density estimate conserves E = KE + PE + c·U, with
 * U = Σ k·(ln(ρ/ρ0) + ρ0/ρ − 1) per kg (the internal energy of p = k(ρ − ρ0), clamped p ≥ 0) and c the
 * global pressure-gradient factor. The solver's density and pressure use one kernel (spiky), so E
 * should hold; Müller's pair (poly6 density, spiky gradient), which the solver used before, drifted
 * by 0.05 W/kg (docs/water-coupling.md, "Where the still water's energy comes from").
 *   1. A closed box, no gravity, the lattice at a uniform 2% over-pressure, jittered by 0.01·d.
 *   2. A still pool (4.5 × 1.2 × 3 m, d = 0.125 m) under gravity, relaxed for 1.5 s (FIRE), then released.
 */
import { CpuSolver, type FluidSetup } from '../../src/fluid/cpuSolver';
import { kineticEnergy } from '../../src/fluid/diagnostics';
import { FireRelaxation } from '../../src/fluid/relaxation';
import { buildScene } from '../../src/fluid/scene';
import { parseCli } from '../cli';
import { describeMachine, printTable } from './machine';
import { xorshift32 } from '../../src/core/random';

const { values } = parseCli('usage: npm run bench:energy [-- --quick]', {
  options: { quick: { type: 'boolean', default: false } },
});
const quick = values.quick;
const SPACING = 0.125;

function energies(solver: CpuSolver): { kinetic: number; potential: number; internal: number } {
  solver.updateForces();
  const { stiffness: k, restDensity: rho0, gravity, pressureGradientCorrection: c } = solver.params;
  let potential = 0;
  let internal = 0;
  const x = solver.positions;
  for (let i = 0; i < solver.count; i++) {
    potential -= gravity[0] * x[4 * i] + gravity[1] * x[4 * i + 1] + gravity[2] * x[4 * i + 2];
    const rho = solver.densities[i];
    if (rho > rho0 || !solver.params.clampNegativePressure)
      internal += k * (Math.log(rho / rho0) + rho0 / rho - 1);
  }
  const n = solver.count;
  // Every particle has the same mass: a unit mass over the count is the energy per kg.
  return { kinetic: kineticEnergy(solver, 1) / n, potential: potential / n, internal: (c * internal) / n };
}

function audit(name: string, solver: CpuSolver, seconds: number, every: number): (string | number)[][] {
  const start = energies(solver);
  const total0 = start.kinetic + start.potential + start.internal;
  const t0 = solver.time;
  const rows: (string | number)[][] = [];
  for (let s = 1; s * every <= seconds + 1e-9; s++) {
    while (solver.time < t0 + s * every - 1e-9) solver.advance(1 / 120);
    const e = energies(solver);
    const drift = e.kinetic + e.potential + e.internal - total0;
    rows.push([
      name,
      (solver.time - t0).toFixed(2),
      e.kinetic.toExponential(2),
      (e.potential - start.potential).toExponential(2),
      (e.internal - start.internal).toExponential(2),
      drift.toExponential(2),
      (drift / (solver.time - t0)).toExponential(2),
    ]);
  }
  return rows;
}

function undamped(setup: FluidSetup, overrides: Partial<FluidSetup['params']> = {}): CpuSolver {
  return new CpuSolver({
    ...setup,
    params: { ...setup.params, artificialViscosity: 0, viscosity: 0, ...overrides },
  });
}

console.log(`command: npm run bench:energy -- ${process.argv.slice(2).join(' ')}`.trimEnd());
console.log(`machine: ${describeMachine()}`);
const rows: (string | number)[][] = [];

// 1. Closed, weightless, over-pressured: only the pressure force acts; a perfect lattice is in balance.
const side = quick ? 1 : 1.5;
const box = buildScene({
  domain: { min: [0, 0, 0], max: [side, side, side] },
  spacing: SPACING,
  fluid: [{ min: [0, 0, 0], max: [side, side, side] }],
  duration: 0,
  recordEvery: 1,
});
const random = xorshift32(7);
for (let i = 0; i < box.positions.length / 4; i++)
  for (let a = 0; a < 3; a++) box.positions[4 * i + a] += (random() - 0.5) * 0.02 * SPACING;
const closed = undamped(box, { gravity: [0, 0, 0], restDensity: box.params.restDensity * 0.98 });
rows.push(...audit('closed box, g = 0', closed, quick ? 0.2 : 0.5, 0.1));

// 2. A still pool: relaxed as the game relaxes its pools, then every dissipation off.
const [x, y, z] = quick ? [2, 1, 2] : [4.5, 1.2, 3];
const pool = buildScene({
  domain: { min: [0, 0, 0], max: [x, y + 0.5, z] },
  spacing: SPACING,
  fluid: [{ min: [0, 0, 0], max: [x, y, z] }],
  duration: 0,
  recordEvery: 1,
});
const settling = new CpuSolver(pool);
settling.relaxation = new FireRelaxation();
while (settling.time < 1.5 - 1e-9) settling.advance(1 / 120);
const released = undamped({
  ...pool,
  positions: settling.positions.slice(),
  velocities: settling.velocities.slice(),
});
rows.push(...audit(`pool ${x}×${y}×${z} m, released`, released, quick ? 0.2 : 0.5, 0.1));

console.log('\nEnergy per kg of water with α = μ = 0 (J/kg; a conservative solver keeps ΔE ≈ 0)');
printTable(['case', 't s', 'KE', 'ΔPE', 'Δ(c·U)', 'ΔE', 'ΔE/t W/kg'], rows);
