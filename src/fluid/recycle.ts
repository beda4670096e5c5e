import type { FaceName } from './geometry';
import type { Box } from '../core/box';
import type { Vec3 } from '../core/vec';

/**
 * Open faces of a domain: no wall there. A particle that leaves through one is recycled, never
 * clamped into a wall layer or lost: it re-enters at the next of the respawn box's slots (a lattice
 * of spacing d, taken round-robin), moving down at √(2·|g|·d) as if dropped from one spacing above,
 * and rains back in. Round-robin, not random: two hashed points could land nearly on top of each
 * other, and the pair then blew apart at 5 m/s through a wall. The GPU takes the slot from the
 * atomic counter of recycled particles, so within one step its slots may go to other particles
 * than on the CPU; the set of positions is the same.
 */
export interface OpenDomain {
  faces: readonly FaceName[];
  respawn: Box;
}

/** Bit 2a (min side) or 2a + 1 (max side) of axis a: the open faces as the GPU's u32 mask. */
export function openFaceMask(faces: readonly FaceName[]): number {
  let mask = 0;
  for (const f of faces) mask |= 1 << (2 * 'xyz'.indexOf(f[1]) + (f[0] === '+' ? 1 : 0));
  return mask;
}

/** Slots per axis of the respawn box at spacing d (at least one). */
export function respawnDims(respawn: Box, spacing: number): Vec3 {
  return [0, 1, 2].map((a) => Math.max(1, Math.floor((respawn.max[a] - respawn.min[a]) / spacing))) as Vec3;
}

/** Position of slot k (taken modulo the slot count), as respawnSlot in integrate.wgsl. */
export function respawnSlot(
  respawn: Box,
  dims: Vec3,
  spacing: number,
  k: number,
  out: Float32Array,
  offset: number,
): void {
  const slot = k % (dims[0] * dims[1] * dims[2]);
  const index = [
    slot % dims[0],
    Math.floor(slot / dims[0]) % dims[1],
    Math.floor(slot / (dims[0] * dims[1])),
  ];
  for (let a = 0; a < 3; a++) out[offset + a] = respawn.min[a] + (index[a] + 0.5) * spacing;
}

/** Re-entry velocity: along gravity, as if dropped from one spacing above the slot. */
export function respawnVelocity(gravity: readonly number[], spacing: number): Vec3 {
  const g = Math.hypot(gravity[0], gravity[1], gravity[2]);
  if (g === 0) return [0, 0, 0];
  const speed = Math.sqrt(2 * g * spacing);
  return [0, 1, 2].map((a) => (speed * gravity[a]) / g) as Vec3;
}
