import { PoolWatchdog } from './poolWatchdog';
import type { BodyForce, RigidBodyState } from '../../fluid/bodies';
import { CpuSolver } from '../../fluid/cpuSolver';
import { kineticEnergy } from '../../fluid/diagnostics';
import { DiffuseParticles } from '../../fluid/diffuse/diffuseParticles';
import { FireRelaxation } from '../../fluid/relaxation';
import type { DiffuseCounts, DiffuseParams } from '../../fluid/diffuse/diffuseParams';
import { buildScene } from '../../fluid/scene';
import { nextSubStep } from '../../fluid/params';
import { BALL_BODY, type PoolScene } from './poolScene';
import { InFlightOffsets, type ArrivedForce } from './coupling';
import { TICK_SECONDS } from '../../core/constants';
import { strictlyInsideBox, type Box } from '../../core/box';
import type { Vec3 } from '../../core/vec';

/**
 * The coupling's fixed lag: the force applied to the ball at tick t is the fluid's force computed
 * at tick t − L. The GPU's read-back ring brings a step's force back one or two ticks later, so
 * the CPU path waits as long: both paths then behave alike, and a test's result does not depend
 * on the machine's speed.
 */
export const COUPLING_LAG_TICKS = 2;

/** What `state().water` lists per pool. */
export interface PoolInfo {
  id: string;
  solver: 'gpu' | 'cpu' | 'analytic';
  /** A CPU pool's kernels: 'wasm' (SIMD, src/fluid/wasm) or 'js' (the TypeScript reference). */
  kernels?: 'js' | 'wasm';
  particles: number;
  /** Fluid time simulated since the pool was built (s). */
  simulatedSeconds: number;
  /** Solver steps in the last tick (0: held, see heldTicks). */
  subSteps: number;
  /** Ticks the water stood still because its GPU was behind (it slows down; the game never waits). */
  heldTicks: number;
  /** Why the pool has no water: its rebuild failed, on its solver and on the fallback. */
  failure?: string;
  /** At rest with nobody near: its ticks advance its clock only (PoolSleep). Absent: never sleeps. */
  sleeping?: boolean;
  /** Under `auto` water quality, once chosen: the spacing (× medium's), the cost that chose it, and why. */
  auto?: { spacingScale: number; measuredMs: number; reason: string };
}

/** A pool's solver failed for a reason other than instability (its worker threw): it is rebuilt the same way. */
export class FluidPoolError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'FluidPoolError';
  }
}

/** A coupled body as the fluid sees it each tick (from Havok). */
export type CoupledBodyState = RigidBodyState;

/**
 * What a lock-step pool needs besides the pose to carry a body through its sub-steps: its mass in
 * Havok and the acceleration of everything but the water (gravity, contacts, the player's push)
 * over the last tick. Moved bodies (platforms, gates) have none: the water does not move them.
 */
export interface BodyDynamics {
  mass: number;
  otherAcceleration: Vec3;
  /** World inverse inertia (row-major 3×3) where the body's spin is the in-flight offsets' too (a box). */
  inverseInertia?: readonly number[];
}

/** What a pool hands out before any force has arrived. */
/** What a sleeping pool hands each of its `bodies` for a tick: no force, no torque, no contact. */
export function sleepingForces(bodies: number): BodyForce[] {
  return Array.from({ length: bodies }, () => ({ force: [0, 0, 0], torque: [0, 0, 0], contacts: 0 }));
}

export const NO_FORCE: Readonly<ArrivedForce> = {
  force: [0, 0, 0],
  torque: [0, 0, 0],
  contacts: 0,
  ageTicks: null,
};

/**
 * A pool's handed-out force, flagged `compensated` when the pool moved the bodies by what it hands
 * out in the tick it computed it (lock-step, in-flight offsets): Havok applies it as it is.
 */
export function handedOut(force: Readonly<ArrivedForce>, compensating: boolean): Readonly<ArrivedForce> {
  return compensating && force.ageTicks !== null ? { ...force, compensated: true } : force;
}

/**
 * The forces of the bodies that were out of a pool's reach this tick, dropped: such a body waits
 * parked in the pool's headroom, where a splash or a jet can still reach it (level 6 at high
 * quality: paper "died in water" five metres from any pool), and what touches it there is not
 * the body's, wherever Havok has it.
 */
export function outOfReachDropped(forces: BodyForce[], present: readonly boolean[]): BodyForce[] {
  return forces.map((f, k) => (present[k] ? f : { force: [0, 0, 0], torque: [0, 0, 0], contacts: 0 }));
}

/** What a pool runs beside its fluid. */
export interface PoolOptions {
  /**
   * Spray, foam and bubbles (fluid/diffuse), stepped once a tick after the fluid: true for the
   * defaults, or parameters to override. Off by default on the CPU (tests, replays), on on the GPU.
   */
  diffuse?: boolean | Partial<DiffuseParams>;
}

/** The diffuse parameters a pool's option asks for, or null for none. */
export function diffuseOverrides(option: PoolOptions['diffuse']): Partial<DiffuseParams> | null {
  if (!option) return null;
  return option === true ? {} : option;
}

/** One pool's fluid as GameSimulation drives it, whichever solver runs it. */
export interface FluidPool {
  readonly id: string;
  readonly lagTicks: number;
  /** Particles touching the ball in the newest tick whose result has arrived. */
  readonly ballContacts: number;
  /** Whether the last tick was held because the solver's device is behind. */
  readonly behind: boolean;
  /**
   * Advances the fluid by one tick with every coupled body (the ball, the push boxes, planks and
   * rafts, then the moving platforms and gates in water: PoolScene.bodyIds order) in the state
   * Havok has it; throws FluidUnstableError.
   */
  tick(bodies: readonly CoupledBodyState[], dynamics?: readonly BodyDynamics[]): void;
  /**
   * The fluid's force and torque on body k from `lagTicks` ticks ago, or the newest that has
   * arrived, with its age (WaterCoupling corrects it for what the body did since).
   */
  bodyForce(k: number): Readonly<ArrivedForce>;
  /** The resident floaters (body indices) damped while the pool relaxed in its newest tick: PoolRelaxation. */
  readonly relaxingResidents: readonly number[];
  /** Resolves once the force the next tick will apply has arrived (test mode; immediate on the CPU). */
  awaitForces(): Promise<void>;
  info(): PoolInfo;
  /**
   * What the fluid cost in its latest measured tick (ms), for `auto` quality (autoQuality.ts): a CPU
   * pool's step time, here or in its worker; on the GPU, from a tick's submission to the read-back
   * of its forces. null until one is measured.
   */
  readonly fluidMs: number | null;
  dispose(): void;
}

/** Where a body is for the fluid this sub-step: moving along its velocity in reach, else parked. */
export function bodyInFluid(
  body: CoupledBodyState,
  elapsed: number,
  present: boolean,
  parked: Vec3,
): RigidBodyState {
  if (!present)
    return { position: parked, orientation: [0, 0, 0, 1], velocity: [0, 0, 0], angularVelocity: [0, 0, 0] };
  return {
    position: [0, 1, 2].map((a) => body.position[a] + body.velocity[a] * elapsed) as Vec3,
    orientation: body.orientation,
    velocity: body.velocity,
    angularVelocity: body.angularVelocity,
  };
}

/** Each coupled body's parking place and the box within which it is in the fluid. */
export interface BodySlots {
  parked: Vec3[];
  reach: Box[];
}

export function bodySlots(
  bodies: readonly { extent: number }[],
  parked: readonly Vec3[],
  domain: Box,
  smoothingRadius: number,
): BodySlots {
  return {
    parked: parked.map((p) => [...p] as Vec3),
    reach: bodies.map((b) => bodyReach(domain, smoothingRadius, b.extent)),
  };
}

/** The domain grown by the kernel radius and a body's extent: closer than this, the body is in the fluid. */
export function bodyReach(domain: Box, smoothingRadius: number, extent: number): Box {
  const margin = smoothingRadius + extent;
  return {
    min: [domain.min[0] - margin, domain.min[1] - margin, domain.min[2] - margin],
    max: [domain.max[0] + margin, domain.max[1] + margin, domain.max[2] + margin],
  };
}

/** What a pool's solver offers the tick loop (CpuSolver and GpuSolver both do). */
interface TickSolver {
  readonly params: { timeStep: number | null };
  readonly bodies: readonly unknown[];
  stableTimeStep(): number;
  setBodyState(k: number, state: RigidBodyState): void;
  step(dt: number): number;
}

/**
 * One tick of a pool: CFL sub-steps to TICK_SECONDS, every body placed along its velocity (or
 * parked) before each. `prepare` runs after the bodies are placed (the CPU computes its forces
 * there, which the stable step needs); `beforeStep` sees each sub-step's dt and whether it is
 * the tick's last. Returns the number of sub-steps.
 */
export function runTick(
  solver: TickSolver,
  bodies: readonly CoupledBodyState[],
  slots: BodySlots,
  hooks: {
    prepare?: () => void;
    beforeStep?: (dt: number, last: boolean) => void;
    /** Where body k is `elapsed` into the tick (default: along its velocity from the tick's start). */
    bodyAt?: (k: number, elapsed: number) => CoupledBodyState;
  } = {},
): number {
  const present = solver.bodies.map((_, k) => strictlyInsideBox(bodies[k].position, slots.reach[k]));
  const bodyAt =
    hooks.bodyAt ?? ((k: number, elapsed: number) => bodyInFluid(bodies[k], elapsed, true, slots.parked[k]));
  let remaining = TICK_SECONDS;
  let elapsed = 0;
  let steps = 0;
  while (remaining > TICK_SECONDS * 1e-9) {
    for (let k = 0; k < present.length; k++)
      solver.setBodyState(
        k,
        present[k] ? bodyAt(k, elapsed) : bodyInFluid(bodies[k], 0, false, slots.parked[k]),
      );
    hooks.prepare?.();
    const dt = nextSubStep(solver.params.timeStep ?? solver.stableTimeStep(), remaining);
    hooks.beforeStep?.(dt, remaining - dt <= TICK_SECONDS * 1e-9);
    solver.step(dt);
    remaining -= dt;
    elapsed += dt;
    steps++;
  }
  return steps;
}

/** Pool seconds a new pool relaxes for, while every body but its residents is out of its reach. */
export const POOL_RELAX_SECONDS = 3;

/**
 * Kinetic energy per kg below which still water may sleep. A wave of amplitude a on water of depth
 * H carries g·a²/(4H) of kinetic energy per kg, so 2e-4 J/kg is a 1 cm wave on a 1 m pool; a relaxed
 * pool's own jitter is 5e-5–1.5e-4 J/kg (docs/water-coupling.md).
 */
export const SLEEP_KINETIC_ENERGY = 2e-4;
/** Ticks the water must stay below SLEEP_KINETIC_ENERGY, with nobody near, before it sleeps (0.5 s). */
export const SLEEP_AFTER_TICKS = 60;

/**
 * Whether a pool sleeps: its water at rest (SLEEP_KINETIC_ENERGY for SLEEP_AFTER_TICKS), no body
 * in its reach, no emitter on, not relaxing. A sleeping pool does not step: its state is exactly
 * the one it fell asleep in, so waking (a body coming into reach, an emitter turning on) has no
 * start-up transient. Level 3's far pools sleep while the ball is in the first.
 */
export class PoolSleep {
  private quietTicks = 0;
  asleep = false;

  /**
   * Whether the next tick sleeps; `quiet`: nobody near and no emitter on; `kineticPerKg`: the
   * water's now, asked for only while it is quiet and awake (a pass over every particle).
   */
  update(quiet: boolean, kineticPerKg: () => number): boolean {
    if (!quiet) {
      this.quietTicks = 0;
      this.asleep = false;
      return false;
    }
    if (!this.asleep) this.quietTicks = kineticPerKg() < SLEEP_KINETIC_ENERGY ? this.quietTicks + 1 : 0;
    this.asleep = this.quietTicks >= SLEEP_AFTER_TICKS;
    return this.asleep;
  }
}

/** Rate (1/s) at which GameSimulation damps a relaxing pool's residents: about a plank's bobbing rate. */
export const RESIDENT_DAMPING_RATE = 30;

/**
 * A new pool's relaxation: FIRE (fluid/relaxation.ts) for its first POOL_RELAX_SECONDS while no
 * body but its residents is within reach, then a free run for good. Seeded, a pool is only near
 * the minimum of its SPH energy: a 6 × 1.6 × 14 m pool rang at ~1e-2 J/kg (rms 0.15 m/s) for
 * seconds, more at level geometry inside it. Relaxed, it is at rest by the time the player arrives.
 * - No body ever meets relaxing water: relaxation ends the moment one comes within reach (a ball
 *   or push box dropped in at the start sees none).
 * - The residents (PoolScene.residents: a bridge's planks, a raft, floating in the water from the
 *   start) come to rest with the water: GameSimulation damps them at RESIDENT_DAMPING_RATE while
 *   `residentsDamped` lists them. Left free, they kept the pool ringing, and the pool rocked them
 *   at 0.1 m/s for good.
 */
export class PoolRelaxation {
  private done = false;

  constructor(
    private readonly residents: readonly number[],
    private readonly reaches: readonly Box[],
  ) {}

  /** Whether the tick that starts at `poolSeconds` relaxes, with the bodies where Havok has them. */
  relaxing(poolSeconds: number, bodies: readonly CoupledBodyState[]): boolean {
    if (
      !this.done &&
      // (A microsecond's slack: the pool's clock is a sum of sub-steps, rounded.)
      (poolSeconds >= POOL_RELAX_SECONDS - 1e-6 ||
        this.reaches.some(
          (reach, k) => !this.residents.includes(k) && strictlyInsideBox(bodies[k].position, reach),
        ))
    )
      this.done = true;
    return !this.done;
  }

  /** The residents damped while the water relaxed in the newest tick (none once it is done). */
  get residentsDamped(): readonly number[] {
    return this.done ? [] : this.residents;
  }
}

/**
 * Every body's force per tick as it arrives, handed back with the coupling's fixed lag: the force
 * of tick t − L once it is there, else the newest there is (a GPU or worker that is late).
 */
export class LaggedForces {
  private readonly byTick = new Map<number, readonly BodyForce[]>();
  private newest = -1;
  /** Ticks kept: enough for the lag, and for read-backs that bunch up. */
  private readonly keep: number;

  constructor(readonly lagTicks: number) {
    this.keep = Math.max(8, lagTicks + 1);
  }

  /** The forces computed in `tick` (older arrivals than the newest are ignored). */
  record(tick: number, forces: readonly BodyForce[]): void {
    if (tick <= this.newest) return;
    this.byTick.set(tick, forces);
    this.newest = tick;
    for (const t of this.byTick.keys()) if (t < tick - this.keep) this.byTick.delete(t);
  }

  get newestTick(): number {
    return this.newest;
  }

  /** Body k's force to apply after `ticks` ticks have run: that of tick ticks − 1 − L, with its age. */
  forBody(k: number, ticks: number): Readonly<ArrivedForce> {
    const wanted = ticks - 1 - this.lagTicks;
    if (wanted < 0) return NO_FORCE;
    const tick = this.byTick.has(wanted) ? wanted : this.newest;
    const force = this.byTick.get(tick)?.[k];
    return force ? { ...force, ageTicks: ticks - 1 - tick } : NO_FORCE;
  }
}

/**
 * One pool on the CPU reference solver. Each tick the bodies' states go in and the fluid advances
 * by one tick in CFL sub-steps; each body's mean force and torque over the tick (impulse / tick)
 * come out. A body away from the pool is parked above it, where no particle reaches it.
 *
 * Lock-step (lagTicks 0, with the bodies' dynamics given): the bodies in reach move through the
 * sub-steps under the fluid's force of each sub-step plus the rest of what Havok applied last
 * tick, and the force goes to Havok in the same tick. The fluid's contact with a body is stiff (a
 * wood ball in a 2 m pool at d = 0.1 m bounces on it at 8 Hz): resolved at the fluid's own step it
 * is part of the SPH, answered ticks late it pumps energy (docs/water-coupling.md).
 * Lagged (lagTicks L > 0, the game's default, as a GPU's read-back ring): the force of tick t − L
 * is handed out. With the dynamics given, the bodies move along their velocities shifted by their
 * in-flight offsets (coupling.ts): the fluid sees each body as if Havok had already applied what
 * the fluid pushed, so the stiff contact is answered at once and the lag pumps nothing. Without
 * them (or `useInFlight` false), the plain lag of before.
 */
export class CpuFluidPool implements FluidPool {
  readonly id: string;
  readonly solver: CpuSolver;
  private readonly slots: BodySlots;
  private readonly forces: LaggedForces;
  private tickCount = 0;
  fluidMs: number | null = null;
  private watchdog: PoolWatchdog | null = null;
  private lastSubSteps = 0;
  private readonly relaxation: PoolRelaxation;
  private readonly sleep = new PoolSleep();
  /** Particles touching the ball in the newest tick (not lagged: nothing feeds back from it). */
  ballContacts = 0;
  /** The CPU pool runs in the tick's own time: never behind. */
  readonly behind = false;
  /** Spray, foam and bubbles, when the options ask for them. */
  readonly diffuse: DiffuseParticles | null;

  constructor(
    pool: PoolScene,
    readonly lagTicks = COUPLING_LAG_TICKS,
    /** Lagged: show the fluid the impulses Havok has not applied yet (default true; false: the old plain lag). */
    private readonly useInFlight = true,
    options: PoolOptions = {},
  ) {
    this.id = pool.id;
    const setup = buildScene(pool.scene);
    this.solver = new CpuSolver({ ...setup, integrateBodies: false });
    this.slots = bodySlots(
      this.solver.bodies,
      pool.parked,
      this.solver.domain,
      this.solver.params.smoothingRadius,
    );
    this.forces = new LaggedForces(lagTicks);
    this.relaxation = new PoolRelaxation(pool.residents, this.slots.reach);
    this.inFlight = new InFlightOffsets(this.solver.bodies.length);
    const diffuse = diffuseOverrides(options.diffuse);
    this.diffuse = diffuse ? DiffuseParticles.forFluid(pool.scene.spacing, this.solver.count, diffuse) : null;
  }

  /** Live spray, foam and bubbles after the newest tick (null without them). */
  diffuseCounts(): DiffuseCounts | null {
    return this.diffuse?.counts() ?? null;
  }

  get relaxingResidents(): readonly number[] {
    return this.relaxation.residentsDamped;
  }

  /** The fluid's impulses Havok has not applied yet (lagged ticks with dynamics). */
  private readonly inFlight: InFlightOffsets;
  /** Whether the last tick moved the bodies by what it hands out (lock-step or in-flight offsets). */
  private compensating = false;

  /** Body k's in-flight offset (tests: the GPU pool's twin). */
  inFlightOffset(k: number): ReturnType<InFlightOffsets['offset']> {
    return this.inFlight.offset(k);
  }

  /** Whether a tick carries the bodies through its sub-steps (see the class comment). */
  get lockStep(): boolean {
    return this.lagTicks === 0;
  }

  /**
   * `applied`: the force Havok applies in this tick per body, where the caller applies the forces
   * with a lag of its own (the worker's page); absent, what this pool hands out next.
   */
  tick(
    bodies: readonly CoupledBodyState[],
    dynamics?: readonly BodyDynamics[],
    applied?: readonly Pick<BodyForce, 'force' | 'torque'>[],
  ): void {
    const started = performance.now();
    const s = this.solver;
    const relaxing = this.relaxation.relaxing(s.time, bodies);
    if (relaxing !== (s.relaxation !== null)) s.relaxation = relaxing ? new FireRelaxation() : null;
    const present = bodies.map((b, k) => strictlyInsideBox(b.position, this.slots.reach[k]));
    const quiet = !relaxing && !present.includes(true) && !s.emitters.some((e) => e.isOn(s.time));
    if (this.sleep.update(quiet, () => kineticEnergy(s, 1) / Math.max(1, s.count))) {
      // Asleep: the clock runs (emitters' schedules read it), nothing moves, no force on anyone.
      s.time += TICK_SECONDS;
      this.lastSubSteps = 0;
      this.forces.record(this.tickCount, sleepingForces(s.bodies.length));
      this.compensating = dynamics !== undefined;
      this.tickCount++;
      return;
    }
    const impulses = s.bodies.map(() => [0, 0, 0, 0, 0, 0]);
    let contacts = 0;
    let elapsed = 0;
    const lockStep = this.lockStep && !applied;
    const carried =
      lockStep && dynamics ? bodies.map((b) => ({ ...b, velocity: [...b.velocity] as Vec3 })) : null;
    const offsets = lockStep || !dynamics || !this.useInFlight ? null : this.inFlight;
    present.forEach((inReach, k) => !inReach && this.inFlight.reset(k));
    // Where the fluid sees each body at the tick's start: moved by its in-flight offset when it has one.
    const seen = bodies.map((b, k) => (offsets && dynamics?.[k] ? offsets.shifted(k, b) : b));
    this.lastSubSteps = runTick(s, bodies, this.slots, {
      prepare: () => s.updateForces(),
      // Bodies without dynamics (moved by script), and every body when lagged, move along their velocity.
      bodyAt: (k, at) =>
        carried && dynamics?.[k] ? carried[k] : bodyInFluid(seen[k], at, true, this.slots.parked[k]),
      beforeStep: (dt) => {
        s.bodies.forEach((body, k) => {
          for (let a = 0; a < 3; a++) {
            impulses[k][a] += body.force[a] * dt;
            impulses[k][3 + a] += body.torque[a] * dt;
          }
          // Symplectic Euler with this sub-step's fluid force, as the fluid's own particles move.
          // (The spin stays Havok's for the tick: a rolling ball's is not the water's to change.)
          const d = dynamics?.[k];
          if (!carried || !d) return;
          const v = carried[k].velocity;
          const p = [...carried[k].position] as Vec3;
          for (let a = 0; a < 3; a++) {
            v[a] += (body.force[a] / d.mass + d.otherAcceleration[a]) * dt;
            p[a] += v[a] * dt;
          }
          carried[k].position = p;
        });
        if (present[BALL_BODY]) contacts = Math.max(contacts, s.bodies[BALL_BODY].contacts);
        elapsed += dt;
      },
    });
    this.ballContacts = contacts;
    // Once a tick, from the last sub-step's state (it reads the fluid, never writes it).
    this.diffuse?.step(s, elapsed);
    this.compensating = dynamics !== undefined && (lockStep || this.useInFlight);
    this.forces.record(
      this.tickCount,
      outOfReachDropped(
        impulses.map((j, k) => ({
          force: [j[0] / elapsed, j[1] / elapsed, j[2] / elapsed],
          torque: [j[3] / elapsed, j[4] / elapsed, j[5] / elapsed],
          contacts: s.bodies[k].contacts,
        })),
        present,
      ),
    );
    // What Havok applies in this tick (the force handed out next), against what the fluid pushed.
    if (offsets && dynamics)
      dynamics.forEach((d, k) => {
        if (!present[k]) return;
        const fluid = {
          force: [0, 1, 2].map((a) => impulses[k][a] / elapsed) as Vec3,
          torque: [3, 4, 5].map((a) => impulses[k][a] / elapsed) as Vec3,
        };
        offsets.advance(k, elapsed, fluid, applied?.[k] ?? this.forces.forBody(k, this.tickCount + 1), d);
      });
    this.tickCount++;
    this.fluidMs = performance.now() - started;
    this.watch();
  }

  bodyForce(k: number): Readonly<ArrivedForce> {
    return handedOut(this.forces.forBody(k, this.tickCount), this.compensating);
  }

  awaitForces(): Promise<void> {
    return Promise.resolve();
  }

  dispose(): void {}

  /** The watchdog (poolWatchdog.ts) on this tick's largest density and the escapes so far. */
  private watch(): void {
    const s = this.solver;
    this.watchdog ??= new PoolWatchdog(s.params.restDensity, s.count);
    let maxDensity = 0;
    for (let i = 0; i < s.count; i++) if (!(s.densities[i] <= maxDensity)) maxDensity = s.densities[i];
    const why = this.watchdog.update({ maxDensity, escapedParticles: s.escapedParticles });
    if (why) throw new FluidPoolError(`the watchdog stopped it: ${why}`);
  }

  info(): PoolInfo {
    return {
      id: this.id,
      solver: 'cpu',
      kernels: this.solver.kernelBackend,
      particles: this.solver.count,
      simulatedSeconds: this.solver.time,
      subSteps: this.lastSubSteps,
      heldTicks: 0,
      sleeping: this.sleep.asleep,
    };
  }
}
