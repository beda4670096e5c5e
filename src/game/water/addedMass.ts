import type { Box, Vec3 } from '../../fluid/vec';
import { GRAVITY, WATER_DENSITY } from '../rules/materials';
import { TICK_SECONDS } from '../rules/tickRate';

/**
 * Stable coupling of light bodies to lagged fluid forces (the added-mass correction of
 * partitioned fluid–structure solvers).
 *
 * A body accelerating through water drags water along: the fluid's force holds a term −m_a·a, with
 * m_a the added mass (half the displaced water's mass for a sphere). Havok applies the fluid's
 * force L ticks late. That term then answers an old acceleration, and when m_a exceeds the body's
 * own mass (paper: 52 kg against 262 kg; a 128 kg raft against about 200 kg) each answer
 * overshoots the last, so the body shakes itself apart.
 *
 * So each tick the body's inertia in Havok is raised by an estimate m̂_a of the added mass, and
 * the force it receives is
 *   F = F_fluid(t − L) + m̂_a·a(t − L) + m̂_a·g.
 * The first two terms replace the old acceleration's share of the fluid's force by the current
 * one (which the raised inertia carries implicitly). The third gives back the weight Havok now
 * puts on m̂_a. At rest (a = 0) the body feels exactly F_fluid − m·g, so what floats and how deep
 * is untouched. Only the part of the real added mass that m̂_a misses stays explicit, a ratio
 * (m_a − m̂_a)/(m + m̂_a), well below 1.
 */

/** m̂_a as a share of the submerged volume's water mass: a sphere's heave added mass is ½ρV. */
export const ADDED_MASS_COEFFICIENT = { sphere: 0.5, box: 1 } as const;

export type CoupledShape = { shape: 'sphere'; radius: number } | { shape: 'box'; halfSize: Vec3 };

/** Share of the body below the top of a water box it stands in (0 outside its footprint). */
export function submergedShare(shape: CoupledShape, position: readonly number[], water: Box): number {
  const inFootprint =
    position[0] > water.min[0] &&
    position[0] < water.max[0] &&
    position[2] > water.min[2] &&
    position[2] < water.max[2];
  if (!inFootprint) return 0;
  const half = shape.shape === 'sphere' ? shape.radius : shape.halfSize[1];
  const depth = Math.min(Math.max(water.max[1] - (position[1] - half), 0), 2 * half);
  if (position[1] + half < water.min[1]) return 0;
  if (shape.shape === 'box') return depth / (2 * half);
  const r = shape.radius;
  return (depth * depth * (3 * r - depth)) / (4 * r ** 3);
}

export function bodyVolume(shape: CoupledShape): number {
  return shape.shape === 'sphere'
    ? (4 / 3) * Math.PI * shape.radius ** 3
    : 8 * shape.halfSize[0] * shape.halfSize[1] * shape.halfSize[2];
}

/** One body's correction: its velocity history and the estimate of its added mass. */
export class AddedMassCorrection {
  /** Velocity at the start of each recent tick, newest last (what the fluid saw that tick). */
  private readonly history: Vec3[] = [];

  constructor(
    readonly shape: CoupledShape,
    readonly lagTicks: number,
  ) {}

  /** m̂_a for a body with `share` of its volume under water. */
  addedMass(share: number): number {
    return ADDED_MASS_COEFFICIENT[this.shape.shape] * WATER_DENSITY * bodyVolume(this.shape) * share;
  }

  /**
   * Records this tick's starting velocity and returns the force to add to the lagged fluid force,
   * m̂_a·(a(t − L) + g·up), for a body whose inertia in Havok is raised by `addedMass`.
   */
  correction(velocity: Vec3, addedMass: number): Vec3 {
    this.history.push([...velocity]);
    if (this.history.length > this.lagTicks + 2) this.history.shift();
    const lagged = this.history.length - 1 - this.lagTicks;
    const a: Vec3 =
      lagged >= 1
        ? ([0, 1, 2].map(
            (k) => (this.history[lagged][k] - this.history[lagged - 1][k]) / TICK_SECONDS,
          ) as Vec3)
        : [0, 0, 0];
    return [addedMass * a[0], addedMass * (a[1] + GRAVITY), addedMass * a[2]];
  }

  /** A teleport (respawn) breaks the velocity history. */
  reset(): void {
    this.history.length = 0;
  }
}
