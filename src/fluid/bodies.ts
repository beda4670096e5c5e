import { BODY_SAMPLES_PER_SPACING, boundarySheetInset, createBoundaryParticles } from './boundary';
import type { Box } from '../core/box';
import { normalizeQuat, quatToMatrix, rotate, rotateInverse, type Quat } from '../core/quat';
import { vec3FromVec4s, type Vec3 } from '../core/vec';
import { sampleLocalBoxSurface, sampleSphereSurface } from './geometry';
import type { FluidParams } from './params';

/** A rigid body as the solver receives it (scene bodies, or the game's ball and boxes). */
export interface RigidBodySetup {
  shape: 'sphere' | 'box';
  /** Sphere radius (m). */
  radius?: number;
  /** Box half extents (m). */
  halfSize?: Vec3;
  density: number;
  position: Vec3;
  orientation?: Quat;
  velocity?: Vec3;
  angularVelocity?: Vec3;
  /** Held in place: the fluid's force is measured, the body does not move. */
  fixed?: boolean;
}

/** What the game writes each tick (setBodyState). */
export interface RigidBodyState {
  position: Vec3;
  orientation: Quat;
  velocity: Vec3;
  angularVelocity: Vec3;
}

/** The fluid's force (N) and torque about the centre of mass (N·m) on one body, over the last step. */
export interface BodyForce {
  force: Vec3;
  torque: Vec3;
  /** Fluid particles with a sample of the body within h in that step (contact, e.g. for paper). */
  contacts: number;
}

const cross = (a: readonly number[], b: readonly number[]): Vec3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
const dot = (a: readonly number[], b: readonly number[]): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/** Restitution and Coulomb friction of a body against the domain's walls (headless runs). */
export const BODY_WALL_RESTITUTION = 0.2;
export const BODY_WALL_FRICTION = 0.5;

/**
 * One body as a boundary model (Akinci et al. 2012): its surface sampled with boundary
 * particles, each with its own Ψ = ρ0·V (V from the body's own samples), fixed in the body's
 * frame and moved with it, sampled at d/2. The sheet sits δ − d/2 inside the surface, as the walls' does, so the
 * fluid's effective surface meets the body's nominal one. It owns the force and torque the fluid
 * exerts on it, summed by the solver every step.
 */
export class RigidBody {
  readonly shape: 'sphere' | 'box';
  readonly radius: number;
  readonly halfSize: Vec3;
  readonly mass: number;
  /** Principal moments of inertia in the body frame (kg·m²). */
  readonly inertia: Vec3;
  /** Body-frame samples, vec4 (x, y, z, Ψ). */
  readonly localSamples: Float32Array;
  /** Radius of the smallest sphere about the centre holding the body (collision, CFL). */
  readonly extent: number;
  fixed: boolean;
  position: Vec3;
  orientation: Quat;
  velocity: Vec3;
  angularVelocity: Vec3;
  readonly force: Vec3 = [0, 0, 0];
  readonly torque: Vec3 = [0, 0, 0];
  /** Fluid particles that felt the body in the last force pass (BodyForce.contacts). */
  contacts = 0;
  /** Last particle slot counted in `contacts`, so a particle near several samples counts once. */
  lastContact = -1;

  constructor(
    setup: RigidBodySetup,
    spacing: number,
    params: Pick<FluidParams, 'smoothingRadius' | 'restDensity' | 'densityKernelScale'>,
  ) {
    const { smoothingRadius, restDensity, densityKernelScale } = params;
    this.shape = setup.shape;
    const sampleSpacing = spacing / BODY_SAMPLES_PER_SPACING;
    const inset = boundarySheetInset(smoothingRadius, spacing, sampleSpacing);
    let points: Vec3[];
    if (setup.shape === 'sphere') {
      const r = setup.radius ?? 0;
      this.radius = r;
      this.halfSize = [r, r, r];
      this.mass = setup.density * (4 / 3) * Math.PI * r ** 3;
      const i = 0.4 * this.mass * r * r;
      this.inertia = [i, i, i];
      this.extent = r;
      points = sampleSphereSurface(Math.max(r - inset, 0.5 * r), sampleSpacing);
    } else {
      const hs = setup.halfSize ?? [0, 0, 0];
      this.halfSize = [...hs];
      this.radius = Math.min(...hs);
      this.mass = setup.density * 8 * hs[0] * hs[1] * hs[2];
      const [a, b, c] = hs.map((v) => 2 * v);
      this.inertia = [
        (this.mass * (b * b + c * c)) / 12,
        (this.mass * (a * a + c * c)) / 12,
        (this.mass * (a * a + b * b)) / 12,
      ];
      this.extent = Math.hypot(...hs);
      points = sampleLocalBoxSurface(
        hs.map((v) => Math.max(v - inset, 0.25 * v)),
        sampleSpacing,
      );
    }
    this.localSamples = createBoundaryParticles(points, smoothingRadius, restDensity, densityKernelScale);
    this.fixed = setup.fixed ?? false;
    this.position = [...setup.position];
    this.orientation = normalizeQuat(setup.orientation ?? [0, 0, 0, 1]);
    this.velocity = [...(setup.velocity ?? [0, 0, 0])];
    this.angularVelocity = [...(setup.angularVelocity ?? [0, 0, 0])];
  }

  get sampleCount(): number {
    return this.localSamples.length / 4;
  }

  setState(state: RigidBodyState): void {
    this.position = [...state.position];
    this.orientation = normalizeQuat(state.orientation);
    this.velocity = [...state.velocity];
    this.angularVelocity = [...state.angularVelocity];
  }

  /**
   * Writes the samples in world space into `positions` (x, y, z, Ψ) and their velocities
   * v + ω × r into `velocities`, from slot `offset`.
   */
  writeWorldSamples(positions: Float32Array, velocities: Float32Array, offset: number): void {
    const m = quatToMatrix(this.orientation);
    const local = this.localSamples;
    const [wx, wy, wz] = this.angularVelocity;
    for (let s = 0; s < this.sampleCount; s++) {
      const r = rotate(m, vec3FromVec4s(local, s));
      const o = 4 * (offset + s);
      positions[o] = this.position[0] + r[0];
      positions[o + 1] = this.position[1] + r[1];
      positions[o + 2] = this.position[2] + r[2];
      positions[o + 3] = local[4 * s + 3];
      velocities[o] = this.velocity[0] + wy * r[2] - wz * r[1];
      velocities[o + 1] = this.velocity[1] + wz * r[0] - wx * r[2];
      velocities[o + 2] = this.velocity[2] + wx * r[1] - wy * r[0];
    }
  }

  /** I⁻¹·v in world space: R · diag(1/I) · Rᵀ · v. */
  private inverseInertiaTimes(m: readonly number[], v: readonly number[]): Vec3 {
    const local = rotateInverse(m, v);
    return rotate(m, [local[0] / this.inertia[0], local[1] / this.inertia[1], local[2] / this.inertia[2]]);
  }

  /**
   * Headless integration: gravity plus the fluid's force and torque (symplectic Euler, the
   * gyroscopic term included), then contact with the domain's walls.
   */
  integrate(dt: number, gravity: readonly number[], walls: Box): void {
    if (this.fixed) return;
    const m = quatToMatrix(this.orientation);
    for (let a = 0; a < 3; a++) this.velocity[a] += (this.force[a] / this.mass + gravity[a]) * dt;
    const w = this.angularVelocity;
    const local = rotateInverse(m, w);
    const angularMomentum = rotate(m, [
      local[0] * this.inertia[0],
      local[1] * this.inertia[1],
      local[2] * this.inertia[2],
    ]);
    const gyro = cross(w, angularMomentum);
    const dw = this.inverseInertiaTimes(m, [
      this.torque[0] - gyro[0],
      this.torque[1] - gyro[1],
      this.torque[2] - gyro[2],
    ]);
    for (let a = 0; a < 3; a++) w[a] += dw[a] * dt;
    for (let a = 0; a < 3; a++) this.position[a] += this.velocity[a] * dt;
    const [qx, qy, qz, qw] = this.orientation;
    const h = 0.5 * dt;
    this.orientation = normalizeQuat([
      qx + h * (w[0] * qw + w[1] * qz - w[2] * qy),
      qy + h * (w[1] * qw + w[2] * qx - w[0] * qz),
      qz + h * (w[2] * qw + w[0] * qy - w[1] * qx),
      qw - h * (w[0] * qx + w[1] * qy + w[2] * qz),
    ]);
    this.collideWithWalls(walls);
  }

  /** Contact points that can touch a wall: the sphere's nearest point, or the box's corners. */
  private contactPoints(m: readonly number[]): Vec3[] {
    if (this.shape === 'sphere') return [];
    const out: Vec3[] = [];
    for (const sx of [-1, 1])
      for (const sy of [-1, 1])
        for (const sz of [-1, 1])
          out.push(rotate(m, [sx * this.halfSize[0], sy * this.halfSize[1], sz * this.halfSize[2]]));
    return out;
  }

  private collideWithWalls(walls: Box): void {
    const m = quatToMatrix(this.orientation);
    for (let a = 0; a < 3; a++) {
      for (const side of [-1, 1]) {
        const n: Vec3 = [0, 0, 0];
        n[a] = -side; // the wall's normal, into the domain
        const wall = side < 0 ? walls.min[a] : walls.max[a];
        const arms =
          this.shape === 'sphere'
            ? [[0, 0, 0].map((_, k) => (k === a ? side * this.radius : 0)) as Vec3]
            : this.contactPoints(m);
        let deepest: Vec3 | null = null;
        let depth = 0;
        for (const r of arms) {
          const penetration = side * (this.position[a] + r[a] - wall);
          if (penetration > depth) {
            depth = penetration;
            deepest = r;
          }
        }
        if (!deepest) continue;
        this.position[a] -= side * depth;
        this.applyContactImpulse(m, deepest, n);
      }
    }
  }

  private applyContactImpulse(m: readonly number[], r: Vec3, n: Vec3): void {
    const v = this.velocity;
    const w = this.angularVelocity;
    const relative = [0, 1, 2].map((a) => v[a] + cross(w, r)[a]);
    const vn = dot(relative, n);
    if (vn >= 0) return;
    const rn = cross(r, n);
    const normalMass = 1 / this.mass + dot(cross(this.inverseInertiaTimes(m, rn), r), n);
    const jn = (-(1 + BODY_WALL_RESTITUTION) * vn) / normalMass;
    const tangent = [0, 1, 2].map((a) => relative[a] - vn * n[a]);
    const speed = Math.hypot(...tangent);
    const impulse: Vec3 = [jn * n[0], jn * n[1], jn * n[2]];
    if (speed > 1e-9) {
      const t = tangent.map((c) => c / speed);
      const rt = cross(r, t);
      const tangentMass = 1 / this.mass + dot(cross(this.inverseInertiaTimes(m, rt), r), t);
      const jt = Math.min(speed / tangentMass, BODY_WALL_FRICTION * jn);
      for (let a = 0; a < 3; a++) impulse[a] -= jt * t[a];
    }
    for (let a = 0; a < 3; a++) v[a] += impulse[a] / this.mass;
    const dw = this.inverseInertiaTimes(m, cross(r, impulse));
    for (let a = 0; a < 3; a++) w[a] += dw[a];
  }

  /** Largest speed of any point of the body (for the CFL step). */
  get maxPointSpeed(): number {
    return Math.hypot(...this.velocity) + Math.hypot(...this.angularVelocity) * this.extent;
  }
}

/**
 * Every body's samples at its current pose into `positions` (x, y, z, Ψ) and `motion`
 * (v + ω × r, body index), one body after another; returns how many were written.
 */
export function writeBodySamples(
  bodies: readonly RigidBody[],
  positions: Float32Array,
  motion: Float32Array,
): number {
  let offset = 0;
  bodies.forEach((body, k) => {
    body.writeWorldSamples(positions, motion, offset);
    for (let s = 0; s < body.sampleCount; s++) motion[4 * (offset + s) + 3] = k;
    offset += body.sampleCount;
  });
  return offset;
}
