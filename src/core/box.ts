import type { Vec3 } from './vec';

/**
 * The one axis-aligned box: its lowest and highest corners. Every layer uses it (the fluid's
 * scene format has always been written this way); a box given by its centre and full size, as
 * levels give them, becomes one through `boxAround`.
 */
export interface Box {
  min: Vec3;
  max: Vec3;
}

/** The box of full size `size` centred at `center`. */
export function boxAround(center: readonly number[], size: readonly number[]): Box {
  return {
    min: [center[0] - size[0] / 2, center[1] - size[1] / 2, center[2] - size[2] / 2],
    max: [center[0] + size[0] / 2, center[1] + size[1] / 2, center[2] + size[2] / 2],
  };
}

/** Whether a point lies in a box. The edge rule: a point on a face is inside (closed box). */
export function insideBox(p: readonly number[], box: Box): boolean {
  for (let a = 0; a < 3; a++) if (p[a] < box.min[a] || p[a] > box.max[a]) return false;
  return true;
}

/** Whether a point lies strictly inside a box: a point on a face is outside (open box). */
export function strictlyInsideBox(p: readonly number[], box: Box): boolean {
  for (let a = 0; a < 3; a++) if (!(p[a] > box.min[a] && p[a] < box.max[a])) return false;
  return true;
}

/** `insideBox` seen from above: x and z only (faces count as inside), any height. */
export function insideFootprint(p: readonly number[], box: Box): boolean {
  return p[0] >= box.min[0] && p[0] <= box.max[0] && p[2] >= box.min[2] && p[2] <= box.max[2];
}

/** Whether a sphere overlaps a box (closest-point test; touching counts). */
export function sphereOverlapsBox(center: readonly number[], radius: number, box: Box): boolean {
  let d2 = 0;
  for (let i = 0; i < 3; i++) {
    const c = center[i];
    const d = c < box.min[i] ? box.min[i] - c : c > box.max[i] ? c - box.max[i] : 0;
    d2 += d * d;
  }
  return d2 <= radius * radius;
}
