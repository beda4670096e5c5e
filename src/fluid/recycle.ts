import type { FaceName } from './geometry';
import type { Box } from './vec';

/**
 * Open faces of a domain: no wall there. A particle that leaves through one is recycled, never
 * clamped into a wall layer or lost: it re-enters at rest at a pseudo-random point of the respawn
 * box (by default a slab just above the initial water), and falls back in like rain. The point
 * comes from a hash of the particle's id and the step, the same integer hash in WGSL
 * (integrate.wgsl), so the GPU twin recycles to the same places.
 */
export interface OpenDomain {
  faces: readonly FaceName[];
  respawn: Box;
}

/** Bit a of `mask`·2 (+1 for the max side): the open faces as the GPU's u32 mask. */
export function openFaceMask(faces: readonly FaceName[]): number {
  let mask = 0;
  for (const f of faces) mask |= 1 << (2 * 'xyz'.indexOf(f[1]) + (f[0] === '+' ? 1 : 0));
  return mask;
}

/** PCG-style 32-bit hash (Jarzynski & Olano 2020, pcg_hash); identical to recycleHash in integrate.wgsl. */
export function recycleHash(value: number): number {
  const state = (Math.imul(value >>> 0, 747796405) + 2891336453) >>> 0;
  const shift = (state >>> 28) + 4;
  const word = Math.imul(((state >>> shift) ^ state) >>> 0, 277803737) >>> 0;
  return ((word >>> 22) ^ word) >>> 0;
}

/** The respawn point of particle `id` recycled at step `step`: three hashed uniforms in [0, 1) across the box. */
export function respawnPoint(
  respawn: Box,
  id: number,
  step: number,
  out: Float32Array,
  offset: number,
): void {
  let h = recycleHash((id ^ Math.imul(step >>> 0, 0x9e3779b9)) >>> 0);
  for (let a = 0; a < 3; a++) {
    h = recycleHash(h);
    const u = h / 4294967296;
    out[offset + a] = respawn.min[a] + u * (respawn.max[a] - respawn.min[a]);
  }
}
