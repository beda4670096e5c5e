/** A 3-vector as a plain tuple: the same type in every layer, no engine type (no Babylon Vector3). */
export type Vec3 = [number, number, number];

export function lerp(a: Vec3, b: Vec3, t: number): Vec3 {
  return [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t];
}

export function spheresOverlap(a: Vec3, ra: number, b: Vec3, rb: number): boolean {
  const d = [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  return d[0] * d[0] + d[1] * d[1] + d[2] * d[2] <= (ra + rb) * (ra + rb);
}

/**
 * Where the fluid engine's flat arrays begin: its particle and body buffers hold one vec4 per item
 * (16-byte stride, the GPU's alignment). Item `index` of such an array as a Vec3.
 */
export function vec3FromVec4s(array: ArrayLike<number>, index: number): Vec3 {
  return [array[4 * index], array[4 * index + 1], array[4 * index + 2]];
}
