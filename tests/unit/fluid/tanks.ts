import { parseScene } from '../../../src/fluid/scene';
import type { Vec3 } from '../../../src/core/vec';

/**
 * Tanks of 6, 10 and 40 spacings across, 24 deep (6 thick): narrow tanks read 18–31% low before
 * the walls were placed where the scene says and sampled at d/2. Depth is measured from the fluid
 * box's top, since the box now holds its volume. The fluid relaxes for `relaxSeconds` before t = 0
 * (the scene's FIRE relaxation), so the tank starts at rest instead of ringing.
 */
export function hydrostaticTank(
  columns: number,
  d = 0.01,
  depthSpacings = 24,
  thicknessSpacings = 6,
  relaxSeconds = 1,
) {
  const width = columns * d;
  const depth = depthSpacings * d;
  const thickness = thicknessSpacings * d;
  const probes: Vec3[] = [
    [width / 2, depth / 4, thickness / 2],
    [width / 2, depth / 2, thickness / 2],
  ];
  const scene = parseScene({
    domain: { min: [0, 0, 0], max: [width, depth + 6 * d, thickness] },
    spacing: d,
    fluid: [{ min: [0, 0, 0], max: [width, depth, thickness] }],
    relaxSeconds,
    duration: 0.6,
    recordEvery: 0.01,
    probes: { pressure: probes },
  });
  return { scene, probes, depth };
}

/**
 * Archimedes' pool: a sphere of radius 5·d dropped from 0.2 R above the still surface of a pool 4
 * radii wide and deep (the issue's minimum sizes).
 */
export function poolWithDroppedSphere(density: number, d = 0.01) {
  const R = 5 * d;
  const W = 4 * R;
  const scene = parseScene({
    domain: { min: [0, 0, 0], max: [W, W + 3 * R, W] },
    spacing: d,
    fluid: [{ min: [0, 0, 0], max: [W, W, W] }],
    bodies: [{ shape: 'sphere', radius: R, density, position: [W / 2, W + 0.2 * R, W / 2] }],
    duration: 1,
    recordEvery: 1,
  });
  return { scene, R, depth: W };
}

/**
 * The free surface measured where `away(x, z)` holds (far from a floating body): the median over
 * lattice columns of each column's top particle, plus d/2. The water rises by what a body displaces
 * and falls by what was cut out for it at the start, so the box's top is not the level.
 */
export function waterLevel(
  state: { count: number; positions: Float32Array },
  d: number,
  away: (x: number, z: number) => boolean,
): number {
  const columnTops = new Map<number, number>();
  for (let i = 0; i < state.count; i++) {
    const x = state.positions[4 * i];
    const z = state.positions[4 * i + 2];
    if (!away(x, z)) continue;
    const key = Math.floor(x / d) * 100_003 + Math.floor(z / d);
    columnTops.set(key, Math.max(columnTops.get(key) ?? -Infinity, state.positions[4 * i + 1]));
  }
  const tops = [...columnTops.values()].sort((a, b) => a - b);
  return tops[Math.floor(tops.length / 2)] + d / 2;
}

/**
 * Martin & Moyce (1952), n² = 2 (a column of width a and height 2a): surge front Z/a against
 * T = t·√(2g/a), from their table.
 */
export const MARTIN_MOYCE_N2_2: readonly (readonly [number, number])[] = [
  [0.41, 1.11],
  [0.84, 1.22],
  [1.19, 1.44],
  [1.43, 1.67],
  [1.63, 1.89],
  [1.83, 2.11],
  [1.98, 2.33],
  [2.2, 2.56],
  [2.32, 2.78],
  [2.51, 3.0],
  [2.65, 3.22],
  [2.83, 3.44],
  [2.98, 3.67],
];
