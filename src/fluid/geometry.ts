import type { Box } from '../core/box';
import { IDENTITY_QUAT, normalizeQuat, quatToMatrix, rotate, rotateInverse, type Quat } from '../core/quat';
import type { Vec3 } from '../core/vec';

/** A box of half extents `halfSize` centred at `center`, turned by `rotation`. */
export interface OrientedBox {
  center: Vec3;
  halfSize: Vec3;
  rotation: Quat;
}

/** The eight corners of an oriented box, in world space. */
export function orientedBoxCorners(box: OrientedBox): Vec3[] {
  const m = quatToMatrix(box.rotation);
  const out: Vec3[] = [];
  for (const sx of [-1, 1])
    for (const sy of [-1, 1])
      for (const sz of [-1, 1]) {
        const r = rotate(m, [sx * box.halfSize[0], sy * box.halfSize[1], sz * box.halfSize[2]]);
        out.push([box.center[0] + r[0], box.center[1] + r[1], box.center[2] + r[2]]);
      }
  return out;
}

export function orientedFromBox(b: Box): OrientedBox {
  return {
    center: [0, 1, 2].map((a) => 0.5 * (b.min[a] + b.max[a])) as Vec3,
    halfSize: [0, 1, 2].map((a) => 0.5 * (b.max[a] - b.min[a])) as Vec3,
    rotation: [...IDENTITY_QUAT],
  };
}

/**
 * A ramp: a slab whose top face runs from `from` to `to` (centre line, world points), `width`
 * across and `thickness` below the top face. Built as an oriented box: its local x runs along the
 * slope, y is the top face's normal.
 */
export function rampBox(from: Vec3, to: Vec3, width: number, thickness: number): OrientedBox {
  const along: Vec3 = [to[0] - from[0], to[1] - from[1], to[2] - from[2]];
  const length = Math.hypot(...along);
  const x: Vec3 = [along[0] / length, along[1] / length, along[2] / length];
  // Across the slope, horizontal: world up × x (x never vertical for a ramp).
  let z: Vec3 = [-x[2], 0, x[0]];
  const zn = Math.hypot(...z) || 1;
  z = [z[0] / zn, z[1] / zn, z[2] / zn];
  const y: Vec3 = [z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2], z[0] * x[1] - z[1] * x[0]];
  const center: Vec3 = [0, 1, 2].map((a) => 0.5 * (from[a] + to[a]) - 0.5 * thickness * y[a]) as Vec3;
  return {
    center,
    halfSize: [length / 2, thickness / 2, width / 2],
    rotation: matrixToQuat([x[0], y[0], z[0], x[1], y[1], z[1], x[2], y[2], z[2]]),
  };
}

/** Unit quaternion of a row-major rotation matrix (Shepperd's method). */
export function matrixToQuat(m: readonly number[]): Quat {
  const trace = m[0] + m[4] + m[8];
  let q: Quat;
  if (trace > 0) {
    const s = 2 * Math.sqrt(trace + 1);
    q = [(m[7] - m[5]) / s, (m[2] - m[6]) / s, (m[3] - m[1]) / s, 0.25 * s];
  } else if (m[0] > m[4] && m[0] > m[8]) {
    const s = 2 * Math.sqrt(1 + m[0] - m[4] - m[8]);
    q = [0.25 * s, (m[1] + m[3]) / s, (m[2] + m[6]) / s, (m[7] - m[5]) / s];
  } else if (m[4] > m[8]) {
    const s = 2 * Math.sqrt(1 + m[4] - m[0] - m[8]);
    q = [(m[1] + m[3]) / s, 0.25 * s, (m[5] + m[7]) / s, (m[2] - m[6]) / s];
  } else {
    const s = 2 * Math.sqrt(1 + m[8] - m[0] - m[4]);
    q = [(m[2] + m[6]) / s, (m[5] + m[7]) / s, 0.25 * s, (m[3] - m[1]) / s];
  }
  return normalizeQuat(q);
}

/** Signed distance from p to the box's surface (negative inside). */
export function boxSignedDistance(box: OrientedBox, p: readonly number[]): number {
  return boxDistanceFunction(box)(p);
}

/** boxSignedDistance of one box with its rotation computed once, for loops over many points. */
export function boxDistanceFunction(box: OrientedBox): (p: readonly number[]) => number {
  const m = quatToMatrix(box.rotation);
  return (p) => {
    const local = rotateInverse(m, [p[0] - box.center[0], p[1] - box.center[1], p[2] - box.center[2]]);
    const q = local.map((c, a) => Math.abs(c) - box.halfSize[a]);
    const outside = Math.hypot(Math.max(q[0], 0), Math.max(q[1], 0), Math.max(q[2], 0));
    return outside + Math.min(Math.max(q[0], q[1], q[2]), 0);
  };
}

/** Faces of a box by outward normal: '-x', '+x', '-y', '+y', '-z', '+z'. */
export type FaceName = '-x' | '+x' | '-y' | '+y' | '-z' | '+z';

/**
 * Points on the surface of an axis-aligned box of half extents `halfSize` about the origin, about
 * `spacing` apart, edges and corners once each. Each axis is divided evenly so samples land on the
 * edges. Faces listed in `open` are left out (their rims stay, as parts of the other faces).
 */
export function sampleLocalBoxSurface(
  halfSize: readonly number[],
  spacing: number,
  open: readonly FaceName[] = [],
): Vec3[] {
  const n = [0, 1, 2].map((a) => Math.max(1, Math.round((2 * halfSize[a]) / spacing)));
  const isOpen = (axis: number, side: number): boolean =>
    open.includes(`${side < 0 ? '-' : '+'}${'xyz'[axis]}` as FaceName);
  const points: Vec3[] = [];
  const index = [0, 0, 0];
  for (index[2] = 0; index[2] <= n[2]; index[2]++) {
    for (index[1] = 0; index[1] <= n[1]; index[1]++) {
      const onYZFace = [1, 2].some(
        (a) => (index[a] === 0 && !isOpen(a, -1)) || (index[a] === n[a] && !isOpen(a, 1)),
      );
      for (index[0] = 0; index[0] <= n[0]; index[0]++) {
        const onXFace = (index[0] === 0 && !isOpen(0, -1)) || (index[0] === n[0] && !isOpen(0, 1));
        if (!onYZFace && !onXFace) {
          // Inside a row that crosses the box: only its two ends can lie on a face.
          if (index[0] > 0 && index[0] < n[0] - 1) index[0] = n[0] - 1;
          continue;
        }
        points.push([0, 1, 2].map((a) => -halfSize[a] + (index[a] * 2 * halfSize[a]) / n[a]) as Vec3);
      }
    }
  }
  return points;
}

/** Surface samples of an oriented box, in world space. */
export function sampleOrientedBoxSurface(
  box: OrientedBox,
  spacing: number,
  open: readonly FaceName[] = [],
): Vec3[] {
  const m = quatToMatrix(box.rotation);
  return sampleLocalBoxSurface(box.halfSize, spacing, open).map((p) => {
    const r = rotate(m, p);
    return [r[0] + box.center[0], r[1] + box.center[1], r[2] + box.center[2]];
  });
}

/**
 * Points on a sphere of radius r about the origin, about `spacing` apart: a Fibonacci lattice
 * (even area per point), with the count rounded from the surface area, 4πr²/spacing².
 */
export function sampleSphereSurface(radius: number, spacing: number): Vec3[] {
  const count = Math.max(12, Math.round((4 * Math.PI * radius * radius) / (spacing * spacing)));
  const golden = Math.PI * (3 - Math.sqrt(5));
  const points: Vec3[] = [];
  for (let i = 0; i < count; i++) {
    const y = 1 - (2 * (i + 0.5)) / count;
    const ring = Math.sqrt(1 - y * y);
    const phi = golden * i;
    points.push([radius * ring * Math.cos(phi), radius * y, radius * ring * Math.sin(phi)]);
  }
  return points;
}
