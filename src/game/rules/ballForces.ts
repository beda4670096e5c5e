import { BALL_MATERIALS, ballMass, ballVolume } from './materials';
import { insideFootprint, type Box } from '../../core/box';
import type { Vec3 } from '../../core/vec';
import { GRAVITY, WATER_DENSITY } from '../../core/constants';
import { quatToMatrix, rotate, type Quat } from '../../core/quat';
import type { BallMaterialName } from '../levels/ballMaterialNames';
import { fanForce, type FanColumn } from './airFlow';

/** Extra linear drag in water, 1/s, scaled by the submerged fraction: the ball floats, it doesn't skate. */
export const WATER_DRAG = 2.0;

export interface GeyserZone {
  position: Vec3;
  radius: number;
  height: number;
  acceleration: number;
}

/**
 * Turns a camera-relative stick (+x right, +y forward) into a world push
 * direction in the x/z plane. Heading h turns the view by h quarter turns
 * clockwise seen from above: h = 0 looks along +z, h = 1 along +x.
 * The result has length ≤ 1.
 */
export function pushDirection(moveX: number, moveY: number, heading: number): [number, number] {
  const angle = (heading * Math.PI) / 2;
  const s = Math.round(Math.sin(angle));
  const c = Math.round(Math.cos(angle));
  // forward = (s, c), right = (c, -s) in (x, z)
  let x = moveX * c + moveY * s;
  let z = -moveX * s + moveY * c;
  const len = Math.hypot(x, z);
  if (len > 1) {
    x /= len;
    z /= len;
  }
  return [x, z];
}

/** Volume of a sphere of radius r submerged to depth h (a spherical cap). */
export function submergedVolume(radius: number, depth: number): number {
  const h = Math.min(Math.max(depth, 0), 2 * radius);
  return (Math.PI * h * h * (3 * radius - h)) / 3;
}

/** The fraction of the ball below the surface of any water volume (0..1). */
export function submergedFraction(
  materialName: BallMaterialName,
  position: Vec3,
  waters: readonly Box[],
): number {
  const material = BALL_MATERIALS[materialName];
  let best = 0;
  for (const water of waters) {
    if (!insideFootprint(position, water)) continue;
    const top = water.max[1];
    const bottom = water.min[1];
    if (position[1] + material.radius < bottom) continue;
    const depth = top - (position[1] - material.radius);
    best = Math.max(best, submergedVolume(material.radius, depth) / ballVolume(material));
  }
  return best;
}

export interface BallForceInput {
  material: BallMaterialName;
  position: Vec3;
  velocity: Vec3;
  /** World push direction from pushDirection(), or [0, 0] when the player has no control. */
  push: [number, number];
  waters: readonly Box[];
  geysers: readonly GeyserZone[];
  /** The level's fans (airFlow.ts), and the seconds since the level started for their on/off cycles. */
  fans?: readonly FanColumn[];
  seconds?: number;
}

/**
 * Every force on the ball that Havok does not model (gravity, contacts and
 * linear damping are Havok's): the player's push, quadratic air drag,
 * buoyancy (Archimedes on the submerged cap) with water drag, geysers, and the fans' air.
 */
export function ballForces(input: BallForceInput): Vec3 {
  const material = BALL_MATERIALS[input.material];
  const mass = ballMass(material);
  const v = input.velocity;
  const speed = Math.hypot(v[0], v[1], v[2]);
  const force: Vec3 = [
    input.push[0] * material.pushForce - mass * material.airDrag * speed * v[0],
    -mass * material.airDrag * speed * v[1],
    input.push[1] * material.pushForce - mass * material.airDrag * speed * v[2],
  ];
  const fraction = submergedFraction(input.material, input.position, input.waters);
  if (fraction > 0) {
    force[1] += WATER_DENSITY * fraction * ballVolume(material) * GRAVITY;
    for (let i = 0; i < 3; i++) force[i] -= WATER_DRAG * fraction * mass * v[i];
  }
  for (const g of input.geysers) {
    const dx = input.position[0] - g.position[0];
    const dz = input.position[2] - g.position[2];
    const dy = input.position[1] - g.position[1];
    if (dx * dx + dz * dz <= g.radius * g.radius && dy >= -material.radius && dy <= g.height) {
      force[1] += mass * g.acceleration;
    }
  }
  for (const fan of input.fans ?? []) {
    const f = fanForce(fan, input.position, v, material.radius, input.seconds ?? 0);
    for (let i = 0; i < 3; i++) force[i] += f[i];
  }
  return force;
}

/** Caps the horizontal speed at maxSpeed, keeping the direction and the vertical part. */
export function clampHorizontalSpeed(v: Vec3, maxSpeed: number): Vec3 {
  const h = Math.hypot(v[0], v[2]);
  if (h <= maxSpeed) return v;
  const k = maxSpeed / h;
  return [v[0] * k, v[1], v[2] * k];
}

/** Columns per side of the box's footprint that the analytic float sums Archimedes over. */
const FLOAT_COLUMNS = 4;

/**
 * The analytic fallback's water force and torque on a floating box (a push box, a plank, a raft)
 * where no fluid runs: Archimedes column by column. The box is cut into FLOAT_COLUMNS² columns along
 * its own height; each column, tilted with the box, holds up the water its submerged length displaces,
 * at the middle of that length. So a load off centre tips the box only as far as the water's righting
 * moment lets it (the level-box version had none: a raft tipped over under a ball at its end). The
 * same linear drag as the ball's, and a matching drag on its spin. `orientation` is [x, y, z, w].
 */
export function boxWaterForce(
  size: Vec3,
  mass: number,
  position: Vec3,
  velocity: Vec3,
  angularVelocity: Vec3,
  waters: readonly Box[],
  orientation: readonly number[] = [0, 0, 0, 1],
): { force: Vec3; torque: Vec3 } {
  const force: Vec3 = [0, 0, 0];
  const torque: Vec3 = [0, 0, 0];
  // Every water box under the box's centre; each column floats in the one it is deepest in.
  const under = waters
    .filter((w) => insideFootprint(position, w))
    .map((w) => ({ top: w.max[1], bottom: w.min[1] }));
  if (under.length === 0) return { force, torque };
  const [hx, hy, hz] = [size[0] / 2, size[1] / 2, size[2] / 2];
  const turn = quatToMatrix(orientation as Quat);
  const up = rotate(turn, [0, 1, 0]);
  const columnVolume = (size[0] * size[1] * size[2]) / (FLOAT_COLUMNS * FLOAT_COLUMNS);
  let wet = 0;
  for (let i = 0; i < FLOAT_COLUMNS; i++) {
    for (let k = 0; k < FLOAT_COLUMNS; k++) {
      const local: Vec3 = [hx * ((2 * i + 1) / FLOAT_COLUMNS - 1), 0, hz * ((2 * k + 1) / FLOAT_COLUMNS - 1)];
      const arm = rotate(turn, local);
      // The column runs from its centre − hy·up to + hy·up; the submerged part is below `top`.
      const lowY = position[1] + arm[1] - hy * Math.abs(up[1]);
      const highY = position[1] + arm[1] + hy * Math.abs(up[1]);
      let share = 0;
      for (const { top, bottom } of under) {
        if (highY < bottom) continue;
        const s = highY > lowY ? Math.min(1, Math.max(0, (top - lowY) / (highY - lowY))) : top > lowY ? 1 : 0;
        share = Math.max(share, s);
      }
      if (share <= 0) continue;
      wet += share;
      const lift = WATER_DENSITY * columnVolume * share * GRAVITY;
      // At the middle of the submerged length, along the column.
      const along = hy * (share - 1) * Math.sign(up[1] || 1);
      const r: Vec3 = [arm[0] + up[0] * along, arm[1] + up[1] * along, arm[2] + up[2] * along];
      force[1] += lift;
      torque[0] += -r[2] * lift;
      torque[2] += r[0] * lift;
    }
  }
  const fraction = wet / (FLOAT_COLUMNS * FLOAT_COLUMNS);
  const spin = (mass * (size[0] ** 2 + size[1] ** 2 + size[2] ** 2)) / 12;
  for (let a = 0; a < 3; a++) {
    force[a] -= WATER_DRAG * fraction * mass * velocity[a];
    torque[a] -= WATER_DRAG * fraction * spin * angularVelocity[a];
  }
  return { force, torque };
}
