/** Plain 3-vectors as tuples: the rules layer stays engine-free (no Babylon Vector3). */
export type Vec3 = [number, number, number];

export function add(a: Vec3, b: Vec3): Vec3 {
  return [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
}

export function sub(a: Vec3, b: Vec3): Vec3 {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}

export function scale(a: Vec3, s: number): Vec3 {
  return [a[0] * s, a[1] * s, a[2] * s];
}

export function length(a: Vec3): number {
  return Math.hypot(a[0], a[1], a[2]);
}

export function lerp(a: Vec3, b: Vec3, t: number): Vec3 {
  return [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t];
}

/** An axis-aligned box given by its centre and full size. */
export interface Aabb {
  center: Vec3;
  size: Vec3;
}

/** Whether a sphere overlaps an axis-aligned box (closest-point test). */
export function sphereOverlapsBox(center: Vec3, radius: number, box: Aabb): boolean {
  let d2 = 0;
  for (let i = 0; i < 3; i++) {
    const half = box.size[i] / 2;
    const lo = box.center[i] - half;
    const hi = box.center[i] + half;
    const c = center[i];
    const d = c < lo ? lo - c : c > hi ? c - hi : 0;
    d2 += d * d;
  }
  return d2 <= radius * radius;
}

/** Whether a point lies inside an axis-aligned box. */
export function pointInBox(p: Vec3, box: Aabb): boolean {
  for (let i = 0; i < 3; i++) {
    if (Math.abs(p[i] - box.center[i]) > box.size[i] / 2) return false;
  }
  return true;
}

export function spheresOverlap(a: Vec3, ra: number, b: Vec3, rb: number): boolean {
  const d = sub(a, b);
  return d[0] * d[0] + d[1] * d[1] + d[2] * d[2] <= (ra + rb) * (ra + rb);
}
