import type { Box } from '../core/box';
import type { Vec3 } from '../core/vec';
import { dutyCycleOn } from '../core/dutyCycle';

/** A nozzle that injects fluid (the game's geysers), as the solver receives it. */
export interface EmitterSetup {
  position: Vec3;
  /** Direction of the jet (normalised here). */
  direction: Vec3;
  radius: number;
  /** Jet speed while on (m/s). */
  speed: number;
  /** Seconds of one on/off cycle; absent: always on. */
  period?: number;
  /** Fraction of each period that it is on (default 0.5 with a period, 1 without). */
  duty?: number;
  /** Particles are taken from inside this box; absent (or empty): the particles farthest from the nozzle. */
  sink?: Box;
}

/** Offsets in the nozzle's disk, n = round(πr²/d²) of them on a sunflower (Vogel) spiral: even area per point. */
export function nozzleDisk(radius: number, spacing: number, direction: Vec3): Vec3[] {
  const n = Math.max(1, Math.round((Math.PI * radius * radius) / (spacing * spacing)));
  // Two unit vectors across the jet.
  const helper: Vec3 = Math.abs(direction[1]) < 0.9 ? [0, 1, 0] : [1, 0, 0];
  const u = normalize(cross(direction, helper));
  const v = cross(direction, u);
  const golden = Math.PI * (3 - Math.sqrt(5));
  const out: Vec3[] = [];
  for (let k = 0; k < n; k++) {
    const r = radius * Math.sqrt((k + 0.5) / n);
    const a = golden * k;
    const cu = r * Math.cos(a);
    const cv = r * Math.sin(a);
    out.push([cu * u[0] + cv * v[0], cu * u[1] + cv * v[1], cu * u[2] + cv * v[2]]);
  }
  return out;
}

function cross(a: Vec3, b: Vec3): Vec3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

function normalize(a: Vec3): Vec3 {
  const n = Math.hypot(...a) || 1;
  return [a[0] / n, a[1] / n, a[2] / n];
}

/**
 * A nozzle: while on, it emits one disk of n particles each time the jet has moved one spacing,
 * so the volume flux is n·d²·v ≈ A·v (n = round(A/d²)). Particles are recycled, never created:
 * the count is conserved and nothing is allocated per step. Particles inside the nozzle's first
 * two spacings are held at the jet's velocity (a piston), so the flux does not depend on what the
 * jet pushes against.
 */
export class Emitter {
  readonly position: Vec3;
  readonly direction: Vec3;
  readonly radius: number;
  readonly speed: number;
  readonly period: number | null;
  readonly duty: number;
  readonly sink: Box | null;
  /** Disk offsets from the nozzle's centre. */
  readonly disk: Vec3[];
  readonly pistonLength: number;
  /** Distance the jet has moved since the last disk. */
  travelled = 0;
  /** Particles emitted so far. */
  emitted = 0;
  /** CPU: the slots held by the piston or just emitted this step (reused, cleared every step). */
  readonly held = new Set<number>();

  constructor(
    setup: EmitterSetup,
    readonly spacing: number,
  ) {
    this.position = [...setup.position];
    this.direction = normalize(setup.direction);
    this.radius = setup.radius;
    this.speed = setup.speed;
    this.period = setup.period ?? null;
    this.duty = setup.duty ?? (setup.period ? 0.5 : 1);
    this.sink = setup.sink ?? null;
    this.disk = nozzleDisk(setup.radius, spacing, this.direction);
    this.pistonLength = 2 * spacing;
  }

  isOn(time: number): boolean {
    return dutyCycleOn(time, this.period, this.duty);
  }

  /**
   * The schedule of a step of `dt` ending at `time`, the same for the CPU and the GPU solver: while
   * on, the jet moves speed·dt, and each whole spacing it has moved releases one disk. Disk j of
   * this step lies firstOffset − j·d along the jet from the nozzle (the older, the further out).
   */
  schedule(dt: number, time: number): { on: boolean; disks: number; firstOffset: number } {
    if (!this.isOn(time)) return { on: false, disks: 0, firstOffset: 0 };
    this.travelled += this.speed * dt;
    const disks = Math.floor(this.travelled / this.spacing);
    const firstOffset = this.travelled - this.spacing;
    this.travelled -= disks * this.spacing;
    return { on: true, disks, firstOffset };
  }

  /** Whether the point at `offset` in `p` lies in the piston: the first two spacings of the jet's cylinder. */
  inPiston(p: ArrayLike<number>, offset: number): boolean {
    const dx = p[offset] - this.position[0];
    const dy = p[offset + 1] - this.position[1];
    const dz = p[offset + 2] - this.position[2];
    const along = dx * this.direction[0] + dy * this.direction[1] + dz * this.direction[2];
    if (along < 0 || along >= this.pistonLength) return false;
    return dx * dx + dy * dy + dz * dz - along * along <= this.radius * this.radius;
  }
}

/**
 * The `count` slots to recycle, never one already in `taken` (the picks are added to it): with a
 * `sink`, only particles inside it, so fewer when it holds too few (as the GPU's claims do); without
 * one, those farthest from `from`, O(N log count) with a small heap. Falling back to the farthest
 * ones when a sink ran short took the water from under whatever floated at a pool's far end (a raft
 * there sank 0.9 m in a second).
 */
export function pickRecycled(
  positions: Float32Array,
  n: number,
  count: number,
  from: Vec3,
  sink: Box | null,
  taken: Set<number>,
): number[] {
  const picked: number[] = [];
  if (sink) {
    for (let i = 0; i < n && picked.length < count; i++) {
      if (taken.has(i)) continue;
      let inside = true;
      for (let a = 0; a < 3; a++) {
        const x = positions[4 * i + a];
        if (x < sink.min[a] || x > sink.max[a]) inside = false;
      }
      if (inside) {
        picked.push(i);
        taken.add(i);
      }
    }
  }
  if (sink) return picked;
  const want = count - picked.length;
  if (want <= 0) return picked;
  // Min-heap of (distance², slot) holding the `want` farthest so far.
  const heapD: number[] = [];
  const heapI: number[] = [];
  const siftDown = (k: number): void => {
    for (;;) {
      const l = 2 * k + 1;
      const r = l + 1;
      let m = k;
      if (l < heapD.length && heapD[l] < heapD[m]) m = l;
      if (r < heapD.length && heapD[r] < heapD[m]) m = r;
      if (m === k) return;
      [heapD[k], heapD[m]] = [heapD[m], heapD[k]];
      [heapI[k], heapI[m]] = [heapI[m], heapI[k]];
      k = m;
    }
  };
  for (let i = 0; i < n; i++) {
    if (taken.has(i)) continue;
    const dx = positions[4 * i] - from[0];
    const dy = positions[4 * i + 1] - from[1];
    const dz = positions[4 * i + 2] - from[2];
    const d2 = dx * dx + dy * dy + dz * dz;
    if (heapD.length < want) {
      heapD.push(d2);
      heapI.push(i);
      for (let k = heapD.length - 1; k > 0;) {
        const parent = (k - 1) >> 1;
        if (heapD[parent] <= heapD[k]) break;
        [heapD[k], heapD[parent]] = [heapD[parent], heapD[k]];
        [heapI[k], heapI[parent]] = [heapI[parent], heapI[k]];
        k = parent;
      }
    } else if (d2 > heapD[0]) {
      heapD[0] = d2;
      heapI[0] = i;
      siftDown(0);
    }
  }
  for (const i of heapI) taken.add(i);
  return picked.concat(heapI);
}
