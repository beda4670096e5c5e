import type { BodyForce, RigidBodyState } from '../../fluid/bodies';
import { CpuSolver } from '../../fluid/cpuSolver';
import { buildScene } from '../../fluid/scene';
import type { Box, Vec3 } from '../../fluid/vec';
import { TICK_SECONDS } from '../rules/tickRate';
import { BALL_BODY, type PoolScene } from './poolScene';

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
  particles: number;
  /** Fluid time simulated since the pool was built (s). */
  simulatedSeconds: number;
  /** Solver steps in the last tick (0: held, see heldTicks). */
  subSteps: number;
  /** Ticks the water stood still because its GPU was behind (it slows down; the game never waits). */
  heldTicks: number;
}

/** The ball as the fluid sees it each tick (from Havok). */
export type BallState = RigidBodyState;

export const ZERO_FORCE: Readonly<BodyForce> = { force: [0, 0, 0], torque: [0, 0, 0], contacts: 0 };

/** One pool's fluid as GameSimulation drives it, whichever solver runs it. */
export interface FluidPool {
  readonly id: string;
  readonly lagTicks: number;
  /** Particles touching the ball in the newest tick whose result has arrived. */
  readonly ballContacts: number;
  /** Whether the last tick was held because the solver's device is behind. */
  readonly behind: boolean;
  /**
   * Advances the fluid by one tick with every coupled body (the ball, then the level's push boxes,
   * in PoolScene.bodyIds order) in the state Havok has it; throws FluidUnstableError.
   */
  tick(bodies: readonly BallState[]): void;
  /** The fluid's force and torque on body k from `lagTicks` ticks ago, or the newest that has arrived. */
  bodyForce(k: number): Readonly<BodyForce>;
  /** Resolves once the force the next tick will apply has arrived (test mode; immediate on the CPU). */
  settle(): Promise<void>;
  info(): PoolInfo;
  dispose(): void;
}

/** Where a body is for the fluid this sub-step: moving along its velocity in reach, else parked. */
export function bodyInFluid(
  body: BallState,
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
    reach: bodies.map((b) => ballReach(domain, smoothingRadius, b.extent)),
  };
}

/** The domain grown by the kernel radius and the ball's radius: closer than this, the ball is in the fluid. */
export function ballReach(domain: Box, smoothingRadius: number, ballExtent: number): Box {
  const margin = smoothingRadius + ballExtent;
  return {
    min: [domain.min[0] - margin, domain.min[1] - margin, domain.min[2] - margin],
    max: [domain.max[0] + margin, domain.max[1] + margin, domain.max[2] + margin],
  };
}

export function insideBox(position: readonly number[], box: Box): boolean {
  return [0, 1, 2].every((a) => position[a] > box.min[a] && position[a] < box.max[a]);
}

/** The CFL sub-step that ends a tick evenly (as CpuSolver.advance splits its end). */
export function nextSubStep(stable: number, remaining: number): number {
  if (stable >= remaining) return remaining;
  if (stable * 1.5 > remaining) return remaining / 2;
  return stable;
}

/**
 * One pool on the CPU reference solver: each tick the bodies' states go in, the fluid advances by
 * one tick in CFL sub-steps with the bodies moving along their velocities, and each body's mean
 * force and torque over the tick (impulse / tick) go into a ring that hands them back L ticks
 * later. A body away from the pool is parked above it, where no particle reaches it.
 */
export class CpuFluidPool implements FluidPool {
  readonly id: string;
  readonly solver: CpuSolver;
  private readonly slots: BodySlots;
  /** ring[tick % (L + 1)][body] */
  private readonly ring: BodyForce[][];
  private tickCount = 0;
  private lastSubSteps = 0;
  /** Particles touching the ball in the newest tick (not lagged: nothing feeds back from it). */
  ballContacts = 0;
  /** The CPU pool runs in the tick's own time: never behind. */
  readonly behind = false;

  constructor(
    pool: PoolScene,
    readonly lagTicks = COUPLING_LAG_TICKS,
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
    this.ring = Array.from({ length: lagTicks + 1 }, () => this.solver.bodies.map(() => ({ ...ZERO_FORCE })));
  }

  tick(bodies: readonly BallState[]): void {
    const s = this.solver;
    const n = s.bodies.length;
    const present = s.bodies.map((_, k) => insideBox(bodies[k].position, this.slots.reach[k]));
    let remaining = TICK_SECONDS;
    let steps = 0;
    const impulses = s.bodies.map(() => [0, 0, 0, 0, 0, 0]);
    let contacts = 0;
    let elapsed = 0;
    while (remaining > TICK_SECONDS * 1e-9) {
      for (let k = 0; k < n; k++)
        s.setBodyState(k, bodyInFluid(bodies[k], elapsed, present[k], this.slots.parked[k]));
      s.updateForces();
      const dt = nextSubStep(s.params.timeStep ?? s.stableTimeStep(), remaining);
      s.bodies.forEach((body, k) => {
        for (let a = 0; a < 3; a++) {
          impulses[k][a] += body.force[a] * dt;
          impulses[k][3 + a] += body.torque[a] * dt;
        }
      });
      contacts = Math.max(contacts, s.bodies[BALL_BODY].contacts);
      s.step(dt);
      remaining -= dt;
      elapsed += dt;
      steps++;
    }
    this.lastSubSteps = steps;
    this.ballContacts = contacts;
    const slot = this.ring[this.tickCount % this.ring.length];
    impulses.forEach((j, k) => {
      slot[k].force = [j[0] / elapsed, j[1] / elapsed, j[2] / elapsed];
      slot[k].torque = [j[3] / elapsed, j[4] / elapsed, j[5] / elapsed];
      slot[k].contacts = s.bodies[k].contacts;
    });
    this.tickCount++;
  }

  bodyForce(k: number): Readonly<BodyForce> {
    if (this.tickCount <= this.lagTicks) return ZERO_FORCE;
    return this.ring[(this.tickCount - 1 - this.lagTicks) % this.ring.length][k];
  }

  settle(): Promise<void> {
    return Promise.resolve();
  }

  dispose(): void {}

  info(): PoolInfo {
    return {
      id: this.id,
      solver: 'cpu',
      particles: this.solver.count,
      simulatedSeconds: this.solver.time,
      subSteps: this.lastSubSteps,
      heldTicks: 0,
    };
  }
}
