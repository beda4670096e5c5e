/**
 * Seeded random numbers: the same seed gives the same stream on every machine.
 *
 * `mulberry32` is the one generator of the game: the music, the ball's voice, the nature's
 * placement and trees and the material textures draw from it. `xorshift32` stays beside it only
 * because the fluid's jittered lattices (scene `jitter`) and the test clouds were made with it,
 * and a scene must keep its particles where they were: it is not for new uses.
 *
 * (The diffuse particles' `diffuseRandom` is not a stream but a hash of (seed, step, particle,
 * draw) that the WGSL repeats, and the textures' lattice noise hashes its cells: both stay where
 * they are used.)
 */

/** mulberry32: a uniform stream in [0, 1). */
export function mulberry32(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** mulberry32 with helpers for picking: ranges, integers, items and weighted items. */
export class SeededRandom {
  /** Uniform in [0, 1). */
  readonly next: () => number;

  constructor(seed: number) {
    this.next = mulberry32(seed);
  }

  range(low: number, high: number): number {
    return low + (high - low) * this.next();
  }

  int(low: number, highExclusive: number): number {
    return low + Math.floor(this.next() * (highExclusive - low));
  }

  pick<T>(items: readonly T[]): T {
    return items[Math.floor(this.next() * items.length)];
  }

  /** One of `items`, chosen with probability proportional to `weight(item)`. */
  weighted<T>(items: readonly T[], weight: (item: T) => number): T {
    const total = items.reduce((sum, item) => sum + Math.max(0, weight(item)), 0);
    let r = this.next() * total;
    for (const item of items) {
      r -= Math.max(0, weight(item));
      if (r < 0) return item;
    }
    return items[items.length - 1];
  }
}

/** xorshift32 in [0, 1): the fluid's jittered lattices and test clouds only (see above). */
export function xorshift32(seed: number): () => number {
  let s = seed >>> 0 || 1;
  return () => {
    s ^= s << 13;
    s >>>= 0;
    s ^= s >>> 17;
    s ^= s << 5;
    s >>>= 0;
    return s / 4294967296;
  };
}

/** A 32-bit hash of a string (FNV-1a), to seed a stream from a name (a level's id). */
export function hashString(text: string): number {
  let h = 0x811c9dc5;
  for (let i = 0; i < text.length; i++) {
    h ^= text.charCodeAt(i);
    h = Math.imul(h, 0x01000193);
  }
  return h >>> 0;
}
