import { describe, expect, it } from 'vitest';
import { kineticEnergy } from '../../../src/fluid/diagnostics';
import { BALL_MATERIALS, WATER_DENSITY, ballMass } from '../../../src/game/rules/materials';
import { TICK_RATE } from '../../../src/game/rules/tickRate';
import { createHeadlessSimulation } from '../../../src/game/simulation/headless';
import { CpuFluidPool } from '../../../src/game/water/fluidPool';
import { loadHavokNode } from '../../../src/physics/havokNode';
import { waterLevel } from '../fluid/tanks';
import { NONE, POOL_SURFACE, capFraction, poolLevel } from './pools';

/**
 * The coupling's energy budget (docs/water-coupling.md): a wood ball set down 5 cm above a pool at
 * rest (2 × 2 × 1 m, d = 0.125 m, CPU fluid) must come to rest with the water. The total kinetic
 * energy of water and ball, per kilogram of water, is measured each second; the ball's speed is
 * taken from its displacement per tick (what the player sees).
 */
const R = BALL_MATERIALS.wood.radius;
const SPACING = 0.125;
/**
 * "Within noise of zero": 1e-3 J/kg is the whole pool moving at 4.5 cm/s rms, a fifth of what a
 * freshly settled pool may keep (poolSettling.test.ts allows 5e-3). Measured from 5 s on: the
 * lock-step pool ≤ 2.1e-4, falling to 1e-5 by 13 s; the two-tick lag 3.0e-2–3.4e-2, not falling.
 */
const NOISE_J_PER_KG = 1e-3;

interface Run {
  /** Total kinetic energy per kg of water, mean of each second after the set-down. */
  energy: number[];
  /** The ball's rms speed (m/s) over each second, from its displacement. */
  ballSpeed: number[];
  /** Submerged fraction over the last second, against the water level away from the ball. */
  submerged: number;
  /** The ball's squared speed each tick, from its displacement. */
  speeds2: number[];
}

/** Seconds after the set-down until the ball's rms speed over every later quarter second stays under 0.02 m/s. */
function settleSeconds(run: Run): number {
  const window = TICK_RATE / 4;
  let last = 0;
  for (let t = window; t <= run.speeds2.length; t++) {
    const rms = Math.sqrt(run.speeds2.slice(t - window, t).reduce((a, b) => a + b, 0) / window);
    if (rms >= 0.02) last = t;
  }
  return last / TICK_RATE;
}

async function setDown(lagTicks: number, seconds: number, inFlight = true): Promise<Run> {
  const level = poolLevel('wood', 30, { spacing: SPACING });
  const { sim, dispose } = await createHeadlessSimulation(
    level,
    await loadHavokNode(),
    {},
    { water: (pool) => Promise.resolve(new CpuFluidPool(pool, lagTicks, inFlight)) },
  );
  try {
    const solver = (sim.fluidPools[0] as CpuFluidPool).solver;
    const waterMass = solver.count * solver.params.particleMass;
    const mass = ballMass(BALL_MATERIALS.wood);
    // The ball held far above while the pool settles (1.5 s), then set down 5 cm above the water.
    for (let t = 0; t < 1.6 * TICK_RATE; t++) {
      sim.placeBall([0, 30, 0]);
      sim.tick(NONE);
    }
    sim.placeBall([0, POOL_SURFACE + R + 0.05, 0]);
    const run: Run = { energy: [], ballSpeed: [], submerged: 0, speeds2: [] };
    let last = sim.snapshot().ball.position;
    let energy = 0;
    let speed2 = 0;
    let fraction = 0;
    for (let t = 1; t <= seconds * TICK_RATE; t++) {
      sim.tick(NONE);
      const ball = sim.snapshot().ball.position;
      const v2 = ball.reduce((sum, x, a) => sum + ((x - last[a]) * TICK_RATE) ** 2, 0);
      last = ball;
      run.speeds2.push(v2);
      speed2 += v2;
      energy += (kineticEnergy(solver, solver.params.particleMass) + 0.5 * mass * v2) / waterMass;
      if (t > (seconds - 1) * TICK_RATE && t % 12 === 0) {
        const surface = waterLevel(solver, SPACING, (x, z) => Math.hypot(x - ball[0], z - ball[2]) > R + 0.3);
        fraction += capFraction(R, surface - (ball[1] - R)) / 10;
      }
      if (t % TICK_RATE === 0) {
        run.energy.push(energy / TICK_RATE);
        run.ballSpeed.push(Math.sqrt(speed2 / TICK_RATE));
        energy = 0;
        speed2 = 0;
      }
    }
    run.submerged = fraction;
    return run;
  } finally {
    dispose();
  }
}

const show = (values: number[]) => values.map((v) => v.toExponential(1)).join(' ');
const mean = (values: number[]) => values.reduce((a, b) => a + b, 0) / values.length;

/** The energy test: from 5 s on, every second's mean stays within noise of zero. */
const atRest = (run: Run) => run.energy.slice(5).every((e) => e < NOISE_J_PER_KG);

describe('the water coupling does not pump energy (CPU fluid, a wood ball set down in a pool at rest)', () => {
  const ratio = BALL_MATERIALS.wood.density / WATER_DENSITY;
  const report = (name: string, run: Run) =>
    console.log(
      `${name}: energy per second ${show(run.energy)} J/kg; ball rms speed ${show(run.ballSpeed)} m/s; settled after ${settleSeconds(run).toFixed(2)} s; submerged ${run.submerged.toFixed(3)} (Archimedes ${ratio})`,
    );
  const expectAtRest = (run: Run) => {
    expect(atRest(run)).toBe(true);
    // It does not grow: the last five seconds hold no more than the five after the set-down settled.
    expect(mean(run.energy.slice(15))).toBeLessThanOrEqual(mean(run.energy.slice(5, 10)));
    expect(Math.max(...run.ballSpeed.slice(5))).toBeLessThan(0.02);
    expect(settleSeconds(run)).toBeLessThan(3);
    // Archimedes within 5% (measured 0.682 against 0.7: the SPH surface is d/2 soft).
    expect(Math.abs(run.submerged - ratio) / ratio).toBeLessThan(0.05);
  };
  const lockStep = setDown(0, 20);

  it("the game's coupling (the force two ticks late, the fluid seeing the impulses in flight): water and ball come to rest for 20 s, where lock-step does", async () => {
    const game = await setDown(2, 20);
    report('two-tick lag with in-flight offsets', game);
    expectAtRest(game);
    // Lag does not matter: the float depth as lock-step's within 2%, the settling time within 20%.
    const reference = await lockStep;
    report('lock-step', reference);
    expectAtRest(reference);
    expect(Math.abs(game.submerged - reference.submerged) / reference.submerged).toBeLessThan(0.02);
    expect(Math.abs(settleSeconds(game) - settleSeconds(reference))).toBeLessThan(
      0.2 * settleSeconds(reference),
    );
  });

  it('the plain two-tick lag (what the game had) fails the same test: the ball bounces on the water and keeps it churning', async () => {
    const run = await setDown(2, 8, false);
    report('plain two-tick lag', run);
    expect(atRest(run)).toBe(false);
    expect(settleSeconds(run)).toBeGreaterThan(7);
    expect(mean(run.energy.slice(5))).toBeGreaterThan(5 * NOISE_J_PER_KG);
  });
});
