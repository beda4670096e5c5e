import type { BodyForce } from '../../fluid/bodies';
import { ADDED_MASS_COEFFICIENT, bodyVolume, submergedShare, type CoupledShape } from './addedMass';
import type { CoupledBodyState, BodyDynamics } from './fluidPool';
import { TICK_SECONDS, GRAVITY, WATER_DENSITY } from '../../core/constants';
import type { Box } from '../../core/box';
import type { Vec3 } from '../../core/vec';
import { normalizeQuat, quatToMatrix, rotate, type Quat } from '../../core/quat';

/**
 * The two-way coupling of Havok's bodies (the ball, push boxes, planks, rafts) to the pools'
 * fluid: what each body gets from the water each tick (docs/water-coupling.md).
 *
 * - A lock-step pool (the CPU pool at lag 0) carries the body through its sub-steps under the
 *   fluid's force of each sub-step plus what Havok applied besides (`dynamics`), and hands the
 *   tick's mean force back in the same tick: applied as it is.
 * - A lagged pool with in-flight offsets (the game's CPU, GPU and worker pools) shows the fluid
 *   each body moved by the impulses Havok has not applied yet (InFlightOffsets) and hands out the
 *   force of tick t − age: applied as it is too.
 * - A lagged pool without them (given no dynamics, or the plain lag of tests) hands out a force
 *   computed `age` ticks ago. A body accelerating through water drags water along: the fluid's force holds a term
 *   −m_a·a, and answering an old acceleration it overshoots when m_a exceeds the body's mass
 *   (paper: 52 kg against 262 kg; a 128 kg raft against about 200 kg). So Havok's inertia is
 *   raised by an estimate m̂_a, and the body gets F_fluid(t − age) + m̂_a·a(t − age) + m̂_a·g: the
 *   old acceleration's share is replaced by the current one (carried by the raised inertia), and
 *   the weight Havok puts on m̂_a is given back. At rest the body feels exactly F_fluid − m·g.
 *   This keeps light bodies from shaking apart; it does not stop the lag pumping energy through
 *   the fluid's stiff contact with a body (measured in docs/water-coupling.md): the in-flight
 *   offsets and lock-step do.
 */

/**
 * How long an in-flight offset lasts (s). It must outlast the fluid's contact bounce (a wood ball
 * at d = 0.1–0.125 m: 8 Hz, 0.125 s), which it answers at once; and give Havok's share back to the
 * lagged loop soon enough: at 1 s the ball first sank 0.1 m too deep and crept back over seconds,
 * at 0.3 s it floated where lock-step floats it (docs/water-coupling.md).
 */
export const IN_FLIGHT_SECONDS = 0.3;

/**
 * A lagged pool's view of its bodies: Havok's state moved by the fluid's impulses that Havok has
 * not applied yet. Havok applies the force of tick t − age in tick t, so its body lags the water
 * by the difference of what the fluid pushed and what Havok got: per tick
 *   Δv ← (Δv + (F_fluid(t) − F_applied(t))·Δt/m)·λ,   Δx ← (Δx + Δv·Δt)·λ,   λ = e^(−Δt/T),
 * and for a body whose turning moves its surface (a box: a sphere's pressure passes through its
 * centre) the same for the spin, through Havok's world inverse inertia:
 *   Δω ← (Δω + I⁻¹(τ_fluid(t) − τ_applied(t))·Δt)·λ,   Δθ ← (Δθ + Δω·Δt)·λ.
 * The fluid sees the body at x + Δx turned by Δθ, moving at v + Δv and spinning at ω + Δω, as if
 * Havok had applied each force in the tick the fluid computed it: the fluid's stiff contact
 * (docs/water-coupling.md) is answered at once, not ticks late. Without the spin's half a plank
 * kept rocking at 0.06 rad/s where lock-step brings it to rest. The leak λ (T = IN_FLIGHT_SECONDS)
 * hands the offset back to Havok's own state over a fraction of a second, so the two never drift
 * apart (without it, the first L ticks' missing forces would stay in the offset for good). Exact
 * bookkeeping, no model of the force.
 */
export class InFlightOffsets {
  /** Per body: Δx, Δv, Δθ (a rotation vector), Δω. */
  private readonly offsets: Float64Array;

  constructor(
    readonly bodies: number,
    readonly seconds = IN_FLIGHT_SECONDS,
  ) {
    this.offsets = new Float64Array(OFFSET_STRIDE * bodies);
  }

  /** Body k as the fluid should see it. */
  shifted(k: number, state: CoupledBodyState): CoupledBodyState {
    const o = this.offsets.subarray(OFFSET_STRIDE * k, OFFSET_STRIDE * (k + 1));
    const turned = o[6] !== 0 || o[7] !== 0 || o[8] !== 0;
    return {
      position: [0, 1, 2].map((a) => state.position[a] + o[a]) as Vec3,
      orientation: turned ? turnedBy(state.orientation, [o[6], o[7], o[8]]) : state.orientation,
      velocity: [0, 1, 2].map((a) => state.velocity[a] + o[3 + a]) as Vec3,
      angularVelocity: [0, 1, 2].map((a) => state.angularVelocity[a] + o[9 + a]) as Vec3,
    };
  }

  /**
   * After a tick of `seconds` in which the fluid pushed `fluid` (mean N, N·m) and Havok applied
   * `applied`; the spin's half only for a body whose dynamics carry an inverse inertia.
   */
  advance(
    k: number,
    seconds: number,
    fluid: Readonly<Pick<BodyForce, 'force' | 'torque'>>,
    applied: Readonly<Pick<BodyForce, 'force' | 'torque'>>,
    dynamics: Readonly<Pick<BodyDynamics, 'mass' | 'inverseInertia'>>,
  ): void {
    const o = this.offsets.subarray(OFFSET_STRIDE * k, OFFSET_STRIDE * (k + 1));
    const keep = Math.exp(-seconds / this.seconds);
    for (let a = 0; a < 3; a++) {
      o[3 + a] = (o[3 + a] + ((fluid.force[a] - applied.force[a]) * seconds) / dynamics.mass) * keep;
      o[a] = (o[a] + o[3 + a] * seconds) * keep;
    }
    const inverse = dynamics.inverseInertia;
    if (!inverse) return;
    const spin = rotate(
      inverse,
      [0, 1, 2].map((a) => fluid.torque[a] - applied.torque[a]),
    );
    for (let a = 0; a < 3; a++) {
      o[9 + a] = (o[9 + a] + spin[a] * seconds) * keep;
      o[6 + a] = (o[6 + a] + o[9 + a] * seconds) * keep;
    }
  }

  /** Body k left the water or was teleported: Havok's state is the water's again. */
  reset(k: number): void {
    this.offsets.fill(0, OFFSET_STRIDE * k, OFFSET_STRIDE * (k + 1));
  }

  /** Body k's offset: Δx, Δv, Δθ and Δω (tests). */
  offset(k: number): { position: Vec3; velocity: Vec3; rotation: Vec3; spin: Vec3 } {
    const o = this.offsets.subarray(OFFSET_STRIDE * k, OFFSET_STRIDE * (k + 1));
    return {
      position: [o[0], o[1], o[2]],
      velocity: [o[3], o[4], o[5]],
      rotation: [o[6], o[7], o[8]],
      spin: [o[9], o[10], o[11]],
    };
  }
}

const OFFSET_STRIDE = 12;

/** `q` turned further by the rotation vector θ (world frame): exp(θ/2) ⊗ q. */
export function turnedBy(q: Quat, theta: readonly number[]): Quat {
  const angle = Math.hypot(theta[0], theta[1], theta[2]);
  if (angle === 0) return q;
  const s = Math.sin(angle / 2) / angle;
  const [x, y, z, w] = [theta[0] * s, theta[1] * s, theta[2] * s, Math.cos(angle / 2)];
  return normalizeQuat([
    w * q[0] + x * q[3] + y * q[2] - z * q[1],
    w * q[1] - x * q[2] + y * q[3] + z * q[0],
    w * q[2] + x * q[1] - y * q[0] + z * q[3],
    w * q[3] - x * q[0] - y * q[1] - z * q[2],
  ]);
}

/**
 * The world inverse inertia R·diag(1/I)·Rᵀ (row-major 3×3) of a uniform box of `mass` kg: Havok's
 * own, which scales the box shape's unit-mass inertia, (b² + c²)/12…, by the body's mass.
 */
export function boxInverseInertia(halfSize: readonly number[], mass: number, orientation: Quat): number[] {
  const [x, y, z] = halfSize.map((h) => h * h);
  const inverse = [3 / (mass * (y + z)), 3 / (mass * (x + z)), 3 / (mass * (x + y))];
  const r = quatToMatrix(orientation);
  const out = new Array<number>(9).fill(0);
  for (let i = 0; i < 3; i++)
    for (let j = 0; j < 3; j++)
      for (let c = 0; c < 3; c++) out[3 * i + j] += r[3 * i + c] * inverse[c] * r[3 * j + c];
  return out;
}

/** The coupled bodies' states kept per tick: enough for the oldest force a pool may still hand out. */
const HISTORY_TICKS = 16;

/** A pool's force on one body as it arrived, and how many ticks ago the fluid computed it. */
export interface ArrivedForce extends BodyForce {
  /** 0: during this tick; null: no force has arrived yet. */
  ageTicks: number | null;
  /**
   * The pool already moved the body by this force in the tick it computed it (lock-step, or an
   * in-flight offset): applied as it is, with no added-mass correction.
   */
  compensated?: boolean;
}

export interface CouplingOptions {
  /** For lagged pools: raise Havok's inertia by the added mass and correct the force (default true). */
  addedMass?: boolean;
}

/** What Havok gets for one body this tick. */
export interface CoupledForce {
  force: Vec3;
  torque: Vec3;
  /** Added mass to carry in Havok's inertia (kg). */
  extraMass: number;
}

export class WaterCoupling {
  /** Every coupled body's state at the start of recent ticks, newest last. */
  private readonly history: CoupledBodyState[][] = [];
  /** What each body got last tick: force and added mass (for the acceleration of the rest). */
  private readonly applied: (CoupledForce | null)[] = [];
  private readonly withAddedMass: boolean;

  constructor(
    /** Body 0 is the ball, then the floaters (the order of the pools' bodies). */
    private readonly bodies: readonly CoupledShape[],
    /** Each pool's water box. */
    private readonly waters: readonly Box[],
    options: CouplingOptions = {},
  ) {
    this.withAddedMass = options.addedMass ?? true;
  }

  /** Records the states the pools are given this tick (call once per tick, before forBody). */
  startTick(states: readonly CoupledBodyState[]): void {
    this.history.push(states.slice(0, this.bodies.length).map((s) => ({ ...s })));
    if (this.history.length > HISTORY_TICKS) this.history.shift();
  }

  /** A teleport (respawn) breaks every body's history: the old states say nothing about the new one. */
  reset(): void {
    this.history.length = 0;
    this.applied.length = 0;
  }

  /** Body b's state `age` ticks before the newest, or null when not kept. */
  private stateAt(b: number, age: number): CoupledBodyState | null {
    const i = this.history.length - 1 - age;
    return i >= 0 ? this.history[i][b] : null;
  }

  /**
   * Body b's dynamics for a lock-step pool this tick: its mass, and the acceleration Havok gave it
   * last tick beyond the water's force (gravity, contacts, the push): Δv/Δt − F_water/m; for a box,
   * its world inverse inertia (the in-flight offsets' spin).
   */
  dynamics(b: number, mass: number): BodyDynamics {
    const now = this.stateAt(b, 0);
    const before = this.stateAt(b, 1);
    const last = this.applied[b];
    const shape = this.bodies[b];
    // A box's turning moves its surface; a sphere's does not (its pressure passes through its centre).
    const spin =
      shape.shape === 'box' && now
        ? { inverseInertia: boxInverseInertia(shape.halfSize, mass, now.orientation) }
        : {};
    if (!now || !before || !last) return { mass, otherAcceleration: [0, -GRAVITY, 0], ...spin };
    const inertia = mass + last.extraMass;
    return {
      mass,
      ...spin,
      otherAcceleration: [0, 1, 2].map(
        (a) => (now.velocity[a] - before.velocity[a]) / TICK_SECONDS - last.force[a] / inertia,
      ) as Vec3,
    };
  }

  /** Body b's force, torque and added mass for this tick from every pool's arrived force (pool order). */
  forBody(b: number, arrived: readonly ArrivedForce[]): CoupledForce {
    const out = this.combine(b, arrived);
    this.applied[b] = out;
    return out;
  }

  private combine(b: number, arrived: readonly ArrivedForce[]): CoupledForce {
    const now = this.stateAt(b, 0);
    if (!now) throw new Error('WaterCoupling.forBody before startTick');
    const force: Vec3 = [0, 0, 0];
    const torque: Vec3 = [0, 0, 0];
    for (const f of arrived)
      for (let a = 0; a < 3; a++) {
        force[a] += f.force[a];
        torque[a] += f.torque[a];
      }
    if (!this.withAddedMass || arrived.every((f) => f.compensated)) return { force, torque, extraMass: 0 };
    const shape = this.bodies[b];
    const share = Math.max(0, ...this.waters.map((w) => submergedShare(shape, now.position, w)));
    const extraMass = ADDED_MASS_COEFFICIENT[shape.shape] * WATER_DENSITY * bodyVolume(shape) * share;
    // The acceleration the fluid answered: the velocity jump into the tick its force comes from.
    const age = arrived.find((f) => f.ageTicks !== null && !f.compensated)?.ageTicks ?? null;
    const then = age === null ? null : this.stateAt(b, age);
    const before = age === null ? null : this.stateAt(b, age + 1);
    const a: Vec3 =
      then && before
        ? ([0, 1, 2].map((k) => (then.velocity[k] - before.velocity[k]) / TICK_SECONDS) as Vec3)
        : [0, 0, 0];
    const correction = [extraMass * a[0], extraMass * (a[1] + GRAVITY), extraMass * a[2]];
    for (let k = 0; k < 3; k++) force[k] += correction[k];
    return { force, torque, extraMass };
  }
}
