import type { ElementOf } from '../levels/levelSchema';
import type { Vec3 } from '../../core/vec';
import { AIR_DENSITY } from '../../core/constants';
import { dutyCycleOn } from '../../core/dutyCycle';

/**
 * Drag coefficient of a sphere in subcritical flow (Reynolds numbers 10³ to ~2·10⁵). A 1 m ball in
 * a 50 m/s stream is at Re = u·d/ν ≈ 3·10⁶, past the drag crisis, where a real sphere's C_d drops
 * to 0.1–0.4 depending on its roughness; we keep the textbook 0.47 (one constant, and the fans'
 * air speeds are chosen with it), so a level's airSpeed is "the speed that would give this push
 * on a subcritical sphere".
 */
export const SPHERE_DRAG_COEFFICIENT = 0.47;

/** A fan's air column as the rules use it: world axis, grille centre and the air speed there. */
export interface FanColumn {
  /** Centre of the grille (the column's base face). */
  origin: Vec3;
  /** Unit world axis the air moves along. */
  axis: Vec3;
  width: number;
  length: number;
  /** m/s at the grille. */
  airSpeed: number;
  period: number | null;
  duty: number;
}

export const FAN_AXES: Record<ElementOf<'fan'>['direction'], Vec3> = {
  up: [0, 1, 0],
  down: [0, -1, 0],
  '+x': [1, 0, 0],
  '-x': [-1, 0, 0],
  '+z': [0, 0, 1],
  '-z': [0, 0, -1],
};

export function fanColumn(el: ElementOf<'fan'>): FanColumn {
  return {
    origin: [...el.position],
    axis: FAN_AXES[el.direction],
    width: el.width,
    length: el.length,
    airSpeed: el.airSpeed,
    period: el.period ?? null,
    duty: el.period === undefined ? 1 : (el.duty ?? 0.5),
  };
}

/** Depth of a fan's housing behind its grille, m (a solid block: a floor tile when the fan blows up). */
export const FAN_HOUSING_DEPTH = 0.5;

/** The fan's housing: the axis-aligned box behind the grille (its collider). */
export function fanHousing(el: ElementOf<'fan'>): { center: Vec3; size: Vec3 } {
  const axis = FAN_AXES[el.direction];
  return {
    center: el.position.map((o, k) => o - (axis[k] * FAN_HOUSING_DEPTH) / 2) as Vec3,
    size: axis.map((a) => (a !== 0 ? FAN_HOUSING_DEPTH : el.width)) as Vec3,
  };
}

/** Whether the fan blows at `seconds` into the level. */
export function fanOn(fan: FanColumn, seconds: number): boolean {
  return dutyCycleOn(seconds, fan.period, fan.duty);
}

/**
 * The air speed along the axis `s` metres in front of the grille. The jet spreads into the still
 * air around it and slows as it goes (a free jet's dynamic pressure falls with distance as it
 * entrains air); we take the simplest such profile, the dynamic pressure ½ρu² falling linearly to
 * zero at the column's end, u = u₀·√(1 − s/L). It has no step where a ball leaves the column, and a
 * ball that the air can lift settles where lift equals weight (a stable hover: higher, less lift).
 */
export function fanAirSpeed(fan: FanColumn, s: number): number {
  if (s < 0 || s > fan.length) return 0;
  return fan.airSpeed * Math.sqrt(1 - s / fan.length);
}

/**
 * The share of a ball's cross-section (its projected square, 2r across) inside the column's
 * square: 1 well inside, falling linearly to 0 as the ball slides out across an edge.
 */
function coverage(offset: number, halfWidth: number, radius: number): number {
  return Math.min(1, Math.max(0, (halfWidth + radius - Math.abs(offset)) / (2 * radius)));
}

/**
 * The fan's push on a ball (N): aerodynamic drag of the air moving past it,
 * F = ½·ρ_air·C_d·A·|w|·w along the axis, with w = u − v·axis the air's speed relative to the ball
 * (so a ball already moving with the air feels less, and one outrunning it is held back) and A the
 * ball's cross-section πr² times its share inside the column. The same force on every material of
 * one size: the acceleration F/m is what differs (paper 52 kg, wood 367 kg, rock 1361 kg).
 */
export function fanForce(
  fan: FanColumn,
  position: Vec3,
  velocity: Vec3,
  radius: number,
  seconds: number,
): Vec3 {
  if (!fanOn(fan, seconds)) return [0, 0, 0];
  const d: Vec3 = [position[0] - fan.origin[0], position[1] - fan.origin[1], position[2] - fan.origin[2]];
  const a = fan.axis;
  const s = d[0] * a[0] + d[1] * a[1] + d[2] * a[2];
  const u = fanAirSpeed(fan, s);
  if (u === 0) return [0, 0, 0];
  // The two lateral offsets: the axis is a world axis, so they are the other two components.
  const half = fan.width / 2;
  let share = 1;
  for (let k = 0; k < 3; k++) if (a[k] === 0) share *= coverage(d[k], half, radius);
  if (share === 0) return [0, 0, 0];
  const along = velocity[0] * a[0] + velocity[1] * a[1] + velocity[2] * a[2];
  const w = u - along;
  const area = Math.PI * radius * radius * share;
  const f = 0.5 * AIR_DENSITY * SPHERE_DRAG_COEFFICIENT * area * Math.abs(w) * w;
  return [f * a[0], f * a[1], f * a[2]];
}
