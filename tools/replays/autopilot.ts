import { NEUTRAL_INPUT, type InputFrame } from '../../src/core/input';
import type { GameSnapshot } from '../../src/game/simulation/GameSimulation';
import { quantizeAxis } from '../../src/game/replay/replayFormat';
import { GRAVITY, TICK_RATE } from '../../src/core/constants';

/**
 * A scripted player: follows a route of waypoints by steering the ball's
 * velocity towards "along the current leg at `speed`, pulled back onto the
 * leg's line", and turns that world push into camera-relative stick input
 * for the current view heading — the same input a person would give.
 */
export type RouteStep =
  /** Roll to (x, z) along the line from the previous point; `speed` m/s; `radius` m counts as reached. */
  | { to: [number, number]; speed?: number; radius?: number; stop?: boolean }
  /** Hold still (braking) for `ticks`. */
  | { wait: number }
  /** Turn the view by a quarter turn. */
  | { rotate: -1 | 1 }
  /** Wait until the ball's height is above `y` (e.g. riding a geyser), steering to hover at (x, z). */
  | { riseAbove: number; at: [number, number] }
  /** Brake until a moving platform of `period` s is at `phase` (0 = at its `from`, 0.5 = at its `to`). */
  | { waitPhase: number; period: number }
  /** Stay on the centre of a moving platform until it reaches `untilPhase`. */
  | { ride: { from: [number, number]; to: [number, number]; period: number }; untilPhase: number }
  /** Push box `push` until its centre is within `radius` of (x, z), keeping the ball on the line box → target. */
  | { push: string; to: [number, number]; speed: number; radius?: number }
  /**
   * Airborne (a bounce pad's throw): steer so the ball comes down on (x, z) at height `landY` (its
   * centre as it lands), by the horizontal speed that covers the distance in the time the fall
   * still takes; done when it bounces back up within 1 m of the point.
   */
  | { hopTo: [number, number]; landY: number };

/** Where each push box's centre is now, (x, z) by id. */
export type BoxPositions = ReadonlyMap<string, [number, number]>;

/** Where a moving platform's cycle is at a tick, 0..1 (same easing as the game's movingPlatform). */
function phaseAt(tick: number, period: number): number {
  const t = tick / (TICK_RATE * period);
  return t - Math.floor(t);
}

function platformAt(from: [number, number], to: [number, number], phase: number): [number, number] {
  const k = (1 - Math.cos(2 * Math.PI * phase)) / 2;
  return [from[0] + (to[0] - from[0]) * k, from[1] + (to[1] - from[1]) * k];
}

const STEER_GAIN = 0.8; // stick per m/s of velocity error
const LINE_GAIN = 1.5; // m/s of correction per metre off the leg's line
const PUSH_LINE_GAIN = 6; // the same while pushing a box: keeping behind its centre matters more

export class Autopilot {
  private index = 0;
  private waited = 0;
  private legStart: [number, number] | null = null;
  /** A hop has seen the ball coming down (so rising again means it bounced). */
  private falling = false;
  finished = false;

  constructor(private readonly route: RouteStep[]) {}

  next(state: GameSnapshot, boxes: BoxPositions = new Map()): InputFrame {
    const input: InputFrame = { ...NEUTRAL_INPUT };
    const step = this.route[this.index];
    const [px, , pz] = state.ball.position;
    const [vx, , vz] = state.ball.velocity;
    if (!step) {
      this.finished = true;
      return this.steer(input, state, -vx, -vz);
    }
    this.legStart ??= [px, pz];
    if ('rotate' in step) {
      input.rotateView = step.rotate;
      this.advance(px, pz);
      return input;
    }
    if ('wait' in step) {
      if (++this.waited >= step.wait) this.advance(px, pz);
      return this.steer(input, state, -vx, -vz);
    }
    if ('riseAbove' in step) {
      if (state.ball.position[1] > step.riseAbove) this.advance(px, pz);
      return this.steer(input, state, (step.at[0] - px) * 2 - vx, (step.at[1] - pz) * 2 - vz);
    }
    if ('waitPhase' in step) {
      const phase = phaseAt(state.tick, step.period);
      if (phase >= step.waitPhase && phase < step.waitPhase + 0.02) this.advance(px, pz);
      return this.steer(input, state, -vx, -vz);
    }
    if ('ride' in step) {
      const { from, to, period } = step.ride;
      const phase = phaseAt(state.tick, period);
      if (phase >= step.untilPhase && phase < step.untilPhase + 0.02) this.advance(px, pz);
      const [cx, cz] = platformAt(from, to, phase);
      const [nx, nz] = platformAt(from, to, phase + 1 / (TICK_RATE * period));
      // Feed forward the platform's velocity, pull towards its centre.
      const wantX = (nx - cx) * TICK_RATE + (cx - px) * 2;
      const wantZ = (nz - cz) * TICK_RATE + (cz - pz) * 2;
      return this.steer(input, state, wantX - vx, wantZ - vz);
    }
    if ('push' in step) return this.push(step, input, state, boxes);
    if ('hopTo' in step) return this.hop(step, input, state);
    const [tx, tz] = step.to;
    const [sx, sz] = this.legStart;
    const dx = tx - px;
    const dz = tz - pz;
    const dist = Math.hypot(dx, dz);
    if (dist < (step.radius ?? 0.6)) {
      this.advance(px, pz, step.to);
      return this.steer(input, state, 0, 0);
    }
    // Unit vector along the leg, and the ball's signed offset from its line.
    const lx = tx - sx;
    const lz = tz - sz;
    const len = Math.hypot(lx, lz) || 1;
    const ux = lx / len;
    const uz = lz / len;
    const off = (px - sx) * -uz + (pz - sz) * ux;
    let speed = step.speed ?? 5;
    if (step.stop) speed = Math.min(speed, dist * 1.2 + 0.3);
    const wantX = ux * speed + uz * off * LINE_GAIN;
    const wantZ = uz * speed - ux * off * LINE_GAIN;
    return this.steer(input, state, wantX - vx, wantZ - vz);
  }

  /**
   * Like a player pushing a crate: roll along box → target at `speed`, and steer
   * sideways onto that line through the box's centre, so the push stays central.
   */
  private push(
    step: { push: string; to: [number, number]; speed: number; radius?: number },
    input: InputFrame,
    state: GameSnapshot,
    boxes: BoxPositions,
  ): InputFrame {
    const [px, , pz] = state.ball.position;
    const [vx, , vz] = state.ball.velocity;
    const box = boxes.get(step.push);
    if (!box) throw new Error(`route pushes unknown box ${step.push}`);
    const [cx, cz] = box;
    const [tx, tz] = step.to;
    const len = Math.hypot(tx - cx, tz - cz);
    if (len < (step.radius ?? 0.3)) {
      this.advance(px, pz);
      return this.steer(input, state, -vx, -vz);
    }
    const ux = (tx - cx) / len;
    const uz = (tz - cz) / len;
    const off = (px - cx) * -uz + (pz - cz) * ux; // ball's signed offset from the line through the box
    const wantX = ux * step.speed + uz * off * PUSH_LINE_GAIN;
    const wantZ = uz * step.speed - ux * off * PUSH_LINE_GAIN;
    return this.steer(input, state, wantX - vx, wantZ - vz);
  }

  private hop(step: { hopTo: [number, number]; landY: number }, input: InputFrame, state: GameSnapshot): InputFrame {
    const [px, py, pz] = state.ball.position;
    const [vx, vy, vz] = state.ball.velocity;
    const [tx, tz] = step.hopTo;
    const near = Math.hypot(tx - px, tz - pz) < 1;
    // Bounced: rising again off the target (the pad threw it), or rolling on it.
    if (near && vy > 1 && this.falling) {
      this.advance(px, pz, step.hopTo);
      return this.steer(input, state, 0, 0);
    }
    if (vy < 0) this.falling = true;
    // Time until the centre is back down at landY: y + vy·t − g·t²/2 = landY (drag neglected).
    const drop = Math.max(0, py - step.landY);
    const t = Math.max(0.15, (vy + Math.sqrt(vy * vy + 2 * GRAVITY * drop)) / GRAVITY);
    return this.steer(input, state, (tx - px) / t - vx, (tz - pz) / t - vz);
  }

  private advance(px: number, pz: number, at?: [number, number]): void {
    this.index++;
    this.waited = 0;
    this.falling = false;
    this.legStart = at ?? [px, pz];
  }

  /** World-space velocity error → camera-relative stick, inverting pushDirection's rotation. */
  private steer(input: InputFrame, state: GameSnapshot, ex: number, ez: number): InputFrame {
    let wx = ex * STEER_GAIN;
    let wz = ez * STEER_GAIN;
    const len = Math.hypot(wx, wz);
    if (len > 1) {
      wx /= len;
      wz /= len;
    }
    const angle = (state.viewHeading * Math.PI) / 2;
    const s = Math.round(Math.sin(angle));
    const c = Math.round(Math.cos(angle));
    // pushDirection: world = (mx·c + my·s, −mx·s + my·c); the inverse is its transpose.
    input.moveX = quantizeAxis(wx * c - wz * s);
    input.moveY = quantizeAxis(wx * s + wz * c);
    return input;
  }
}
