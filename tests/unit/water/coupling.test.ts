import { describe, expect, it } from 'vitest';
import { kineticEnergy } from '../../../src/fluid/diagnostics';
import { BALL_MATERIALS, ballMass } from '../../../src/game/rules/materials';
import { createHeadlessSimulation } from '../../../src/game/simulation/headless';
import {
  CpuFluidPool,
  POOL_RELAX_SECONDS,
  SLEEP_KINETIC_ENERGY,
  type CoupledBodyState,
} from '../../../src/game/water/fluidPool';
import {
  IN_FLIGHT_SECONDS,
  InFlightOffsets,
  WaterCoupling,
  boxInverseInertia,
  turnedBy,
} from '../../../src/game/water/coupling';
import { quatToMatrix, rotate } from '../../../src/core/quat';
import type { Vec3 } from '../../../src/core/vec';
import { loadHavokNode } from '../../../src/physics/havokNode';
import { waterLevel } from '../fluid/tanks';
import { poolScenes } from '../../../src/game/water/poolScene';
import { NONE, POOL_SURFACE, capFraction, poolLevel } from './pools';
import { TICK_RATE, WATER_DENSITY, GRAVITY } from '../../../src/core/constants';

/**
 * The coupling's energy budget (docs/water-coupling.md): a wood ball set down 5 cm above a pool at
 * rest (2 × 2 × 1 m, d = 0.125 m, CPU fluid) must come to rest with the water. The total kinetic
 * energy of water and ball, per kilogram of water, is measured each second; the ball's speed is
 * taken from its displacement per tick (what the player sees).
 */
const R = BALL_MATERIALS.wood.radius;
const SPACING = 0.125;
/**
 * "Within noise of zero": 2e-4 J/kg, the level below which a pool counts as still and may sleep
 * (SLEEP_KINETIC_ENERGY: a 1 cm wave on 1 m of water). Measured from 5 s on: the game's coupling
 * 3.7e-5 falling to 3e-6 J/kg, lock-step the same; the plain two-tick lag 3e-3–8e-3, not falling.
 * (Before the still-water solver, docs/water-coupling.md, the noise was 1e-3 and the lag 3e-2.)
 */
const NOISE_J_PER_KG = SLEEP_KINETIC_ENERGY;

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
    // The ball held far above while the pool relaxes, then set down 5 cm above the water.
    for (let t = 0; t < (POOL_RELAX_SECONDS + 0.1) * TICK_RATE; t++) {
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

  it("the game's coupling (the force two ticks late, the fluid seeing the impulses in flight): water and ball come to rest for 20 s, where lock-step does", async () => {
    const game = await setDown(2, 20);
    report('two-tick lag with in-flight offsets', game);
    expectAtRest(game);
    // Lag does not matter: the float depth as lock-step's within 2%, the settling time within 20%.
    const reference = await setDown(0, 20);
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

describe('the in-flight offsets and WaterCoupling (bookkeeping, no fluid)', () => {
  const dt = 1 / TICK_RATE;
  const at = (y: number, vy = 0): CoupledBodyState => ({
    position: [0, y, 0],
    orientation: [0, 0, 0, 1],
    velocity: [0, vy, 0],
    angularVelocity: [0, 0, 0],
  });

  it('an offset holds what the fluid pushed beyond what Havok applied, and hands it back over IN_FLIGHT_SECONDS', () => {
    const offsets = new InFlightOffsets(1);
    const push = (y: number) => ({ force: [0, y, 0] as Vec3, torque: [0, 0, 0] as Vec3 });
    const ball = { mass: 100 };
    // Havok applies what the fluid pushes: nothing is in flight.
    for (let t = 0; t < 10; t++) offsets.advance(0, dt, push(500), push(500), ball);
    expect(offsets.offset(0).velocity[1]).toBe(0);
    // The fluid pushes 100 N more than Havok got, for one tick: Δv = 100 N · dt / 100 kg, then the leak.
    offsets.advance(0, dt, push(600), push(500), ball);
    const keep = Math.exp(-dt / IN_FLIGHT_SECONDS);
    expect(offsets.offset(0).velocity[1]).toBeCloseTo(dt * keep, 12);
    expect(offsets.offset(0).position[1]).toBeCloseTo(dt * keep * dt * keep, 12);
    // Havok then gets it (two ticks late, as the pool hands it out): the offset leaks to nothing.
    for (let t = 0; t < TICK_RATE; t++) offsets.advance(0, dt, push(500), push(500), ball);
    expect(offsets.offset(0).velocity[1]).toBeCloseTo(
      dt * Math.exp((-(TICK_RATE + 1) * dt) / IN_FLIGHT_SECONDS),
      12,
    );
    expect(offsets.shifted(0, at(1)).position[1]).toBeCloseTo(1 + offsets.offset(0).position[1], 12);
    offsets.reset(0);
    expect(offsets.offset(0)).toEqual({
      position: [0, 0, 0],
      velocity: [0, 0, 0],
      rotation: [0, 0, 0],
      spin: [0, 0, 0],
    });
  });

  it("a box's spin is in flight too: the torque Havok has not applied turns it through its inverse inertia", () => {
    // A 0.6 × 0.6 × 3 m plank of 600 kg/m³ (level 4's), turned 90° about y: its long side along x.
    const halfSize = [0.3, 0.3, 1.5];
    const mass = 600 * 0.6 * 0.6 * 3;
    const yaw90: [number, number, number, number] = [0, Math.SQRT1_2, 0, Math.SQRT1_2];
    const inverse = boxInverseInertia(halfSize, mass, yaw90);
    // Its long side lies along world x: about world z its inertia is m(0.6² + 3²)/12, about world
    // x (its long axis) m(0.6² + 0.6²)/12, and the tensor has no cross terms.
    expect(1 / inverse[8]).toBeCloseTo((mass * (0.36 + 9)) / 12, 6);
    expect(1 / inverse[0]).toBeCloseTo((mass * (0.36 + 0.36)) / 12, 6);
    expect(Math.abs(inverse[1]) + Math.abs(inverse[2]) + Math.abs(inverse[5])).toBeLessThan(1e-9);
    const offsets = new InFlightOffsets(1);
    const plank = { mass, inverseInertia: inverse };
    // The fluid rolls it about its long axis with 50 N·m more than Havok applied, for one tick.
    offsets.advance(
      0,
      dt,
      { force: [0, 0, 0], torque: [50, 0, 0] },
      { force: [0, 0, 0], torque: [0, 0, 0] },
      plank,
    );
    const keep = Math.exp(-dt / IN_FLIGHT_SECONDS);
    const spin = 50 * inverse[0] * dt * keep;
    expect(offsets.offset(0).spin[0]).toBeCloseTo(spin, 12);
    expect(offsets.offset(0).rotation[0]).toBeCloseTo(spin * dt * keep, 12);
    expect(offsets.offset(0).velocity).toEqual([0, 0, 0]);
    // The fluid sees it turned by Δθ about world x and spinning faster.
    const seen = offsets.shifted(0, { ...at(0), orientation: yaw90 });
    const expected = turnedBy(yaw90, [spin * dt * keep, 0, 0]);
    seen.orientation.forEach((c, i) => expect(c).toBeCloseTo(expected[i], 12));
    expect(seen.angularVelocity[0]).toBeCloseTo(spin, 12);
    // A 90° turn about x by turnedBy takes +y to +z.
    const quarter = turnedBy([0, 0, 0, 1], [Math.PI / 2, 0, 0]);
    expect(rotate(quatToMatrix(quarter), [0, 1, 0]).map((c) => Math.round(c * 1e9) / 1e9)).toEqual([0, 0, 1]);
    // Without an inverse inertia (a sphere) the spin stays Havok's.
    const ballOffsets = new InFlightOffsets(1);
    ballOffsets.advance(
      0,
      dt,
      { force: [0, 0, 0], torque: [50, 0, 0] },
      { force: [0, 0, 0], torque: [0, 0, 0] },
      { mass },
    );
    expect(ballOffsets.offset(0).spin).toEqual([0, 0, 0]);
  });

  it('a compensated force goes to Havok as it is; an uncompensated one gets the added-mass correction of its own age', () => {
    const water = {
      min: [-5, -2, -5] as [number, number, number],
      max: [5, 0, 5] as [number, number, number],
    };
    const coupling = new WaterCoupling([{ shape: 'sphere', radius: R }], [water]);
    // The ball half under the surface, its velocity jumping from 0 to −0.12 m/s two ticks ago.
    for (const v of [0, -0.12, -0.12]) coupling.startTick([at(0, v)]);
    const force = {
      force: [0, 3000, 0] as [number, number, number],
      torque: [0, 0, 0] as [number, number, number],
      contacts: 10,
    };
    const compensated = coupling.forBody(0, [{ ...force, ageTicks: 2, compensated: true }]);
    expect(compensated).toEqual({ force: [0, 3000, 0], torque: [0, 0, 0], extraMass: 0 });
    // Half a sphere: ½ρV of it as added mass; the tick the force is from started with a = −0.12 / dt.
    const plain = coupling.forBody(0, [{ ...force, ageTicks: 1 }]);
    const added = 0.5 * WATER_DENSITY * ((4 / 3) * Math.PI * R ** 3) * 0.5;
    expect(plain.extraMass).toBeCloseTo(added, 9);
    expect(plain.force[1]).toBeCloseTo(3000 + added * (-0.12 / dt + GRAVITY), 6);
    // Two ticks old: the tick before the jump, a = 0.
    expect(coupling.forBody(0, [{ ...force, ageTicks: 2 }]).force[1]).toBeCloseTo(3000 + added * GRAVITY, 6);
  });
});

describe("the worker's pool keeps the offsets from the forces its page applies", () => {
  it('a lag-0 pool told what Havok applies tracks the offsets of the lag-2 pool that hands those forces out', () => {
    const [scene] = poolScenes(poolLevel('wood', 0, { spacing: 0.125 }));
    const page = new CpuFluidPool(scene, 2);
    const worker = new CpuFluidPool(scene, 0);
    const dynamics = [{ mass: 300, otherAcceleration: [0, -GRAVITY, 0] as [number, number, number] }];
    // The ball lowered into the water at 0.5 m/s: the lift rises every tick, so forces are in flight.
    for (let t = 0; t < 40; t++) {
      const ball: CoupledBodyState = {
        position: [0, 0.1 - t / 240, 0],
        orientation: [0, 0, 0, 1],
        velocity: [0, -0.5, 0],
        angularVelocity: [0, 0, 0],
      };
      // What the page applies in this tick: the force it hands out next (as WorkerFluidPool sends it).
      page.tick([ball], dynamics);
      worker.tick([ball], dynamics, [page.bodyForce(0)]);
    }
    const [p, w] = [page.inFlightOffset(0).velocity[1], worker.inFlightOffset(0).velocity[1]];
    console.log(
      `in-flight offset after 40 ticks: page's pool ${(p * 1e3).toFixed(3)} mm/s, worker's ${(w * 1e3).toFixed(3)} mm/s`,
    );
    expect(p).toBeGreaterThan(0);
    expect(w).toBeCloseTo(p, 9);
  });
});
