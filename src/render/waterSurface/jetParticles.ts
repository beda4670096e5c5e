import { GRAVITY } from '../../core/constants';
import { nozzleDisk } from '../../fluid/emitters';
import { dutyCycleOn } from '../../core/dutyCycle';

/**
 * The water of a geyser on dry land, where no fluid runs: the game pushes the ball with a column of
 * air (levelSchema's `acceleration`), and this draws that column as water. Particles leave the
 * nozzle in discs at √(2·g·height), fly ballistically (no fluid forces: a jet in air is ballistic
 * until it breaks), fan out a little, and fall back just past the top. Every position is a function
 * of the time alone, so a frame, a fixed test step and a rewind all draw the same jet. Pure
 * TypeScript: the surface pass uploads the two arrays as one more of its sources.
 */
export interface JetShape {
  /** The nozzle: the centre of the geyser's base (m). */
  position: readonly [number, number, number];
  radius: number;
  /** How high the core's water rises (m). */
  height: number;
  /** Seconds of one on/off cycle; absent: always on. */
  period?: number;
  /** Share of each period that it is on (default 0.5 with a period, as the fluid's emitters). */
  duty?: number;
}

/** Particles per jet at most: a column drawn from 3k spheres reads as water at any quality. */
export const JET_PARTICLE_BUDGET = 3072;
/** Sideways speed at the rim, as a share of the jet's speed: the column widens as it rises. */
const SPREAD = 0.08;
/** The water falls back for this share of its rise time past the top before it is taken away. */
const FALL_SHARE = 0.35;
/**
 * Each particle leaves a little slower than the jet, by up to this share, as water does whose
 * column breaks up: the top frays into drops instead of ending in a flat cap.
 */
export const JET_BREAK_UP = 0.2;
/** Where hidden particles wait: far below the jet, out of every view. */
const HIDDEN_DEPTH = 1e4;

export class JetParticles {
  /** Spacing of the particles at the nozzle (m): the sprites' radius. */
  readonly spacing: number;
  readonly count: number;
  /** vec4 per particle, as the solvers' buffers. */
  readonly positions: Float32Array<ArrayBuffer>;
  readonly velocities: Float32Array<ArrayBuffer>;
  /** Speed at the nozzle (m/s). */
  readonly speed: number;
  private readonly rings: number;
  private readonly perRing: number;
  private readonly ringInterval: number;
  /** Per slot, fixed for its life: the offset from the nozzle's axis (x, z), the sideways velocity (x, z) and the upward speed. */
  private readonly slots: Float64Array;

  constructor(
    readonly jet: JetShape,
    readonly gravity = GRAVITY,
    budget = JET_PARTICLE_BUDGET,
    readonly breakUp = JET_BREAK_UP,
  ) {
    if (!(jet.radius > 0 && jet.height > 0 && gravity > 0))
      throw new RangeError('a jet needs a positive radius, height and gravity');
    this.speed = Math.sqrt(2 * gravity * jet.height);
    const lifetime = (1 + FALL_SHARE) * (this.speed / gravity);
    const area = Math.PI * jet.radius ** 2;
    // Discs of area/s² points every s of travel for the lifetime: budget = (lifetime·v/s)·(area/s²).
    this.spacing = Math.cbrt((lifetime * this.speed * area) / budget);
    // The fluid's own nozzle disc (a sunflower spiral, even area per point), turned a little each ring.
    const disk = nozzleDisk(jet.radius, this.spacing, [0, 1, 0]);
    this.perRing = disk.length;
    this.ringInterval = this.spacing / this.speed;
    this.rings = Math.max(1, Math.floor(budget / this.perRing));
    this.count = this.rings * this.perRing;
    this.positions = new Float32Array(4 * this.count);
    this.velocities = new Float32Array(4 * this.count);
    this.slots = new Float64Array(5 * this.count);
    for (let ring = 0; ring < this.rings; ring++) {
      const cos = Math.cos(ring * 1.3);
      const sin = Math.sin(ring * 1.3);
      disk.forEach(([dx, , dz], j) => {
        const k = 5 * (ring * this.perRing + j);
        const x = cos * dx - sin * dz;
        const z = sin * dx + cos * dz;
        // A fixed share per slot (a hash, squared so most of the column keeps nearly full speed).
        const slower = fract(Math.sin((ring + 1) * 12.9898 + (j + 1) * 78.233) * 43758.5453);
        this.slots.set(
          [x, z, (SPREAD * this.speed * x) / jet.radius, (SPREAD * this.speed * z) / jet.radius],
          k,
        );
        this.slots[k + 4] = this.speed * (1 - breakUp * slower * slower);
      });
    }
  }

  isOn(seconds: number): boolean {
    return dutyCycleOn(seconds, this.jet.period ?? null, this.jet.duty ?? 0.5);
  }

  /** Fills positions and velocities for the jet at `seconds`. */
  update(seconds: number): void {
    const { positions: pos, velocities: vel, slots, perRing, ringInterval, rings, gravity } = this;
    const [nx, ny, nz] = this.jet.position;
    const cycle = rings * ringInterval;
    for (let ring = 0; ring < rings; ring++) {
      // Each ring's slot is reused once a cycle: its newest disc left the nozzle at `emitted`.
      const emitted = ring * ringInterval + Math.floor((seconds - ring * ringInterval) / cycle) * cycle;
      const age = seconds - emitted;
      const visible = emitted >= 0 && this.isOn(emitted);
      for (let j = 0; j < perRing; j++) {
        const slot = ring * perRing + j;
        const k = 4 * slot;
        const up = slots[5 * slot + 4];
        const y = ny + up * age - 0.5 * gravity * age * age;
        if (!visible || y < ny) {
          pos[k] = nx;
          pos[k + 1] = ny - HIDDEN_DEPTH;
          pos[k + 2] = nz;
          vel[k] = vel[k + 1] = vel[k + 2] = 0;
          continue;
        }
        const x = slots[5 * slot];
        const z = slots[5 * slot + 1];
        const vx = slots[5 * slot + 2];
        const vz = slots[5 * slot + 3];
        pos[k] = nx + x + vx * age;
        pos[k + 1] = y;
        pos[k + 2] = nz + z + vz * age;
        vel[k] = vx;
        vel[k + 1] = up - gravity * age;
        vel[k + 2] = vz;
      }
    }
  }
}

function fract(x: number): number {
  return x - Math.floor(x);
}
