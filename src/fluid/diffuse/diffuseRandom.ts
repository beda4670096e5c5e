/**
 * Counter-based random numbers for spawning: one hash of (seed, step, particle id, draw), not a
 * sequence (random.ts's xorshift32), because GPU threads draw in no order. The same u32 arithmetic
 * runs in diffuseSpawn.wgsl, so the CPU and the GPU draw the same numbers for the same particle.
 */

/** PCG's output permutation as a hash (Jarzynski and Olano 2020, "Hash functions for GPU rendering"). */
export function pcgHash(value: number): number {
  const state = (Math.imul(value >>> 0, 747796405) + 2891336453) >>> 0;
  const word = Math.imul(((state >>> ((state >>> 28) + 4)) ^ state) >>> 0, 277803737) >>> 0;
  return ((word >>> 22) ^ word) >>> 0;
}

/** Draw `draw` of fluid particle `id` at diffuse step `step`, in [0, 1) with 24 bits (exact in f32). */
export function diffuseRandom(seed: number, step: number, id: number, draw: number): number {
  const h = pcgHash((id + pcgHash((draw + pcgHash((step + pcgHash(seed)) >>> 0)) >>> 0)) >>> 0);
  return (h >>> 8) / 16777216;
}
