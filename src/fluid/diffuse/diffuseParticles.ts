import { vec3FromVec4s, type Vec3 } from '../../core/vec';
import {
  DiffuseKind,
  dragShare,
  resolveDiffuseParams,
  type DiffuseCounts,
  type DiffuseParams,
} from './diffuseParams';
import { diffuseRandom } from './diffuseRandom';
import { expectedSpawns, surfaceNormals, type DiffuseFluid } from './potentials';

/** Random draws per spawned particle: radius, angle, height in the cylinder, lifetime. */
const DRAWS_PER_SPAWN = 4;

/**
 * Spray, foam and bubbles as their own light particles (Ihmsen et al. 2012), on the CPU: the
 * reference of gpu/gpuDiffuse.ts. One step, after the fluid's:
 *   1. spawn: each fluid particle with enough kinetic energy spawns floor(n + u) particles, n from
 *      its trapped-air and wave-crest potentials (potentials.ts), u a seeded draw; they appear in a
 *      cylinder of radius r_V around its velocity, one step's travel long, with its velocity;
 *   2. classify by the fluid neighbours within h: spray (few), foam (between), bubbles (many);
 *   3. advect: spray ballistically under gravity (exact for constant g), foam with the fluid's
 *      kernel-averaged velocity, bubbles by buoyancy −k_b·g and drag k_d toward that velocity;
 *   4. age foam only; remove what outlived its lifetime or left the domain.
 * State is a ring buffer of `capacity` slots: a new particle takes the slot after the last one,
 * replacing the oldest. Layout as the GPU's: `positions` vec4 (x, y, z, lifetime left in s),
 * `velocities` vec4 (vx, vy, vz, DiffuseKind; 0 = empty slot).
 */
export class DiffuseParticles {
  readonly params: DiffuseParams;
  readonly capacity: number;
  readonly positions: Float32Array;
  readonly velocities: Float32Array;
  /** Particles spawned (or added) since the start; the next one goes to slot head % capacity. */
  head = 0;
  stepCount = 0;
  private normals = new Float32Array(0);
  private readonly rows = new Int32Array(18);
  private readonly live: DiffuseCounts = { spray: 0, foam: 0, bubbles: 0, spawned: 0 };

  constructor(params: DiffuseParams) {
    if (!(params.capacity > 0))
      throw new RangeError(`diffuse capacity must be positive, got ${params.capacity}`);
    this.params = params;
    this.capacity = params.capacity;
    this.positions = new Float32Array(4 * this.capacity);
    this.velocities = new Float32Array(4 * this.capacity);
  }

  /** The defaults for a fluid of `spacing` (m) with `fluidCount` particles (capacity from the count). */
  static forFluid(
    spacing: number,
    fluidCount: number,
    overrides: Partial<DiffuseParams> = {},
  ): DiffuseParticles {
    return new DiffuseParticles(resolveDiffuseParams(spacing, fluidCount, overrides));
  }

  /** Live particles by kind after the last step, and how many were ever spawned. */
  counts(): DiffuseCounts {
    return { ...this.live, spawned: this.head };
  }

  /** Puts one particle at the ring's head (tests, scripted sources); it is classified at the next step. */
  add(position: Vec3, velocity: Vec3, lifetime: number): number {
    const slot = this.head % this.capacity;
    this.positions.set([position[0], position[1], position[2], lifetime], 4 * slot);
    this.velocities.set([velocity[0], velocity[1], velocity[2], DiffuseKind.spray], 4 * slot);
    this.head++;
    return slot;
  }

  /** One step of `dt` after the fluid's step (see the class comment). */
  step(fluid: DiffuseFluid, dt: number): void {
    this.spawn(fluid, dt);
    this.advect(fluid, dt);
    this.stepCount++;
  }

  private spawn(fluid: DiffuseFluid, dt: number): void {
    const { velocities: vel, count } = fluid;
    const threshold = 2 * this.params.kineticMin;
    let moving = false;
    for (let i = 0; i < count && !moving; i++)
      moving = vel[4 * i] ** 2 + vel[4 * i + 1] ** 2 + vel[4 * i + 2] ** 2 > threshold;
    // Still water: no potential anywhere, and no normals to compute.
    if (!moving) return;
    if (this.normals.length < 4 * count) this.normals = new Float32Array(4 * count);
    surfaceNormals(fluid, this.rows, this.normals);
    for (let i = 0; i < count; i++) {
      const expected = expectedSpawns(fluid, i, this.normals, this.params, dt, this.rows);
      if (expected <= 0) continue;
      const id = fluid.ids[i];
      const spawns = Math.floor(expected + diffuseRandom(this.params.seed, this.stepCount, id, 0));
      for (let k = 0; k < spawns; k++) this.emit(fluid, i, id, k, dt);
    }
  }

  /** Diffuse particle k of fluid slot i: in the cylinder around its velocity (the paper's section 4.2). */
  private emit(fluid: DiffuseFluid, i: number, id: number, k: number, dt: number): void {
    const { seed, spawnRadius, lifetimeMin, lifetimeMax } = this.params;
    const draw = (n: number): number => diffuseRandom(seed, this.stepCount, id, 1 + DRAWS_PER_SPAWN * k + n);
    const v = vec3FromVec4s(fluid.velocities, i);
    const speed = Math.hypot(v[0], v[1], v[2]);
    const axis: Vec3 = [v[0] / speed, v[1] / speed, v[2] / speed];
    const [e1, e2] = across(axis);
    const radius = spawnRadius * Math.sqrt(draw(0));
    const angle = 2 * Math.PI * draw(1);
    const along = draw(2) * speed * dt;
    const lifetime = lifetimeMin + (lifetimeMax - lifetimeMin) * draw(3);
    const c = radius * Math.cos(angle);
    const s = radius * Math.sin(angle);
    const slot = this.head % this.capacity;
    for (let a = 0; a < 3; a++) {
      const radial = c * e1[a] + s * e2[a];
      this.positions[4 * slot + a] = fluid.positions[4 * i + a] + radial + along * axis[a];
      // As the paper: the radial offset also spreads the velocity (by r_V per second at most).
      this.velocities[4 * slot + a] = v[a] + radial;
    }
    this.positions[4 * slot + 3] = lifetime;
    this.velocities[4 * slot + 3] = DiffuseKind.spray;
    this.head++;
  }

  private advect(fluid: DiffuseFluid, dt: number): void {
    const { positions: pos, velocities: vel, capacity } = this;
    const { positions: fluidPos, velocities: fluidVel, cellStarts: starts, grid, domain } = fluid;
    const { sprayMaxNeighbours, bubbleMinNeighbours, buoyancy } = this.params;
    const drag = dragShare(this.params, dt);
    const g = fluid.params.gravity;
    const h2 = fluid.params.smoothingRadius ** 2;
    const rows = this.rows;
    const live = this.live;
    live.spray = live.foam = live.bubbles = 0;
    for (let p = 0; p < capacity; p++) {
      if (vel[4 * p + 3] === DiffuseKind.none) continue;
      const x = pos[4 * p];
      const y = pos[4 * p + 1];
      const z = pos[4 * p + 2];
      let neighbours = 0;
      let weights = 0;
      let ux = 0;
      let uy = 0;
      let uz = 0;
      const rowCount = grid.neighbourRows(
        grid.axisCell(x, 0),
        grid.axisCell(y, 1),
        grid.axisCell(z, 2),
        rows,
      );
      for (let r = 0; r < rowCount; r++) {
        for (let j = starts[rows[2 * r]], end = starts[rows[2 * r + 1] + 1]; j < end; j++) {
          const dx = x - fluidPos[4 * j];
          const dy = y - fluidPos[4 * j + 1];
          const dz = z - fluidPos[4 * j + 2];
          const q = h2 - (dx * dx + dy * dy + dz * dz);
          if (q <= 0) continue;
          const w = q * q * q; // poly6 up to its constant, which the average divides out
          neighbours++;
          weights += w;
          ux += w * fluidVel[4 * j];
          uy += w * fluidVel[4 * j + 1];
          uz += w * fluidVel[4 * j + 2];
        }
      }
      const kind =
        neighbours < sprayMaxNeighbours
          ? DiffuseKind.spray
          : neighbours > bubbleMinNeighbours
            ? DiffuseKind.bubble
            : DiffuseKind.foam;
      if (weights > 0) {
        ux /= weights;
        uy /= weights;
        uz /= weights;
      }
      let lifetime = pos[4 * p + 3];
      for (let a = 0; a < 3; a++) {
        const fluidVelocity = a === 0 ? ux : a === 1 ? uy : uz;
        let v = vel[4 * p + a];
        let step: number;
        if (kind === DiffuseKind.spray) {
          // Exact for constant gravity: x + v dt + ½ g dt², then v + g dt.
          step = v * dt + 0.5 * g[a] * dt * dt;
          v += g[a] * dt;
        } else if (kind === DiffuseKind.foam) {
          v = fluidVelocity;
          step = v * dt;
        } else {
          v += -buoyancy * g[a] * dt + drag * (fluidVelocity - v);
          step = v * dt;
        }
        vel[4 * p + a] = v;
        pos[4 * p + a] += step;
      }
      if (kind === DiffuseKind.foam) lifetime -= dt;
      pos[4 * p + 3] = lifetime;
      let inside = lifetime > 0;
      for (let a = 0; a < 3 && inside; a++)
        inside = pos[4 * p + a] >= domain.min[a] && pos[4 * p + a] <= domain.max[a];
      vel[4 * p + 3] = inside ? kind : DiffuseKind.none;
      if (!inside) continue;
      if (kind === DiffuseKind.spray) live.spray++;
      else if (kind === DiffuseKind.foam) live.foam++;
      else live.bubbles++;
    }
  }
}

/** Two unit vectors across `axis` (unit), as diffuseSpawn.wgsl makes them. */
export function across(axis: Vec3): [Vec3, Vec3] {
  const helper: Vec3 = Math.abs(axis[1]) < 0.9 ? [0, 1, 0] : [1, 0, 0];
  const c: Vec3 = [
    axis[1] * helper[2] - axis[2] * helper[1],
    axis[2] * helper[0] - axis[0] * helper[2],
    axis[0] * helper[1] - axis[1] * helper[0],
  ];
  const n = Math.hypot(c[0], c[1], c[2]);
  const e1: Vec3 = [c[0] / n, c[1] / n, c[2] / n];
  const e2: Vec3 = [
    axis[1] * e1[2] - axis[2] * e1[1],
    axis[2] * e1[0] - axis[0] * e1[2],
    axis[0] * e1[1] - axis[1] * e1[0],
  ];
  return [e1, e2];
}
