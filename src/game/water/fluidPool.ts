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
  /** Solver steps in the last tick. */
  subSteps: number;
}

/** The ball as the fluid sees it each tick (from Havok). */
export type BallState = RigidBodyState;

const ZERO_FORCE: Readonly<BodyForce> = { force: [0, 0, 0], torque: [0, 0, 0], contacts: 0 };

/**
 * One pool on the CPU reference solver: each tick the ball's state goes in, the fluid advances by
 * one tick in CFL sub-steps with the ball moving along its velocity, and the tick's mean force
 * and torque on the ball (impulse / tick) go into a ring that hands them back L ticks later.
 * Away from the pool the ball is parked above it, where no particle reaches it.
 */
export class CpuFluidPool {
  readonly id: string;
  readonly solver: CpuSolver;
  /** The domain grown by the kernel radius and the ball's radius: closer than this, the ball is in the fluid. */
  private readonly reach: Box;
  private readonly parked: Vec3;
  private readonly ring: BodyForce[];
  private tickCount = 0;
  private lastSubSteps = 0;
  /** Particles touching the ball in the newest tick (not lagged: nothing feeds back from it). */
  ballContacts = 0;

  constructor(
    pool: PoolScene,
    readonly lagTicks = COUPLING_LAG_TICKS,
  ) {
    this.id = pool.id;
    const setup = buildScene(pool.scene);
    this.solver = new CpuSolver({ ...setup, integrateBodies: false });
    const body = this.solver.bodies[BALL_BODY];
    this.parked = [...body.position];
    const margin = this.solver.params.smoothingRadius + body.extent;
    const { min, max } = this.solver.domain;
    this.reach = {
      min: [min[0] - margin, min[1] - margin, min[2] - margin],
      max: [max[0] + margin, max[1] + margin, max[2] + margin],
    };
    this.ring = Array.from({ length: lagTicks + 1 }, () => ({ ...ZERO_FORCE }));
  }

  /** Whether the ball at `position` can touch this pool's fluid. */
  near(position: readonly number[]): boolean {
    const { min, max } = this.reach;
    return [0, 1, 2].every((a) => position[a] > min[a] && position[a] < max[a]);
  }

  /** Advances the fluid by one tick with the ball in the state Havok has it. */
  tick(ball: BallState): void {
    const present = this.near(ball.position);
    const s = this.solver;
    let remaining = TICK_SECONDS;
    let steps = 0;
    const impulse: [number, number, number, number, number, number] = [0, 0, 0, 0, 0, 0];
    let contacts = 0;
    let elapsed = 0;
    while (remaining > TICK_SECONDS * 1e-9) {
      const p = present
        ? ([0, 1, 2].map((a) => ball.position[a] + ball.velocity[a] * elapsed) as Vec3)
        : this.parked;
      s.setBodyState(BALL_BODY, {
        position: p,
        orientation: ball.orientation,
        velocity: present ? ball.velocity : [0, 0, 0],
        angularVelocity: present ? ball.angularVelocity : [0, 0, 0],
      });
      s.updateForces();
      let dt = s.params.timeStep ?? s.stableTimeStep();
      if (dt >= remaining) dt = remaining;
      else if (dt * 1.5 > remaining) dt = remaining / 2;
      const body = s.bodies[BALL_BODY];
      for (let a = 0; a < 3; a++) {
        impulse[a] += body.force[a] * dt;
        impulse[3 + a] += body.torque[a] * dt;
      }
      contacts = Math.max(contacts, body.contacts);
      s.step(dt);
      remaining -= dt;
      elapsed += dt;
      steps++;
    }
    this.lastSubSteps = steps;
    this.ballContacts = contacts;
    const slot = this.ring[this.tickCount % this.ring.length];
    slot.force = [impulse[0] / elapsed, impulse[1] / elapsed, impulse[2] / elapsed];
    slot.torque = [impulse[3] / elapsed, impulse[4] / elapsed, impulse[5] / elapsed];
    slot.contacts = contacts;
    this.tickCount++;
  }

  /** The force and torque on the ball computed `lagTicks` ticks ago (zero before that). */
  ballForce(): Readonly<BodyForce> {
    if (this.tickCount <= this.lagTicks) return ZERO_FORCE;
    return this.ring[(this.tickCount - 1 - this.lagTicks) % this.ring.length];
  }

  info(): PoolInfo {
    return {
      id: this.id,
      solver: 'cpu',
      particles: this.solver.count,
      simulatedSeconds: this.solver.time,
      subSteps: this.lastSubSteps,
    };
  }
}
