import type { Box } from '../../core/box';
import type { Vec3 } from '../../core/vec';

/**
 * The shapes the coupling knows, how much of each is under a water box's rest surface, and the
 * added mass (the water a body drags along as it accelerates) that coupling.ts's WaterCoupling carries
 * in Havok's inertia.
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
