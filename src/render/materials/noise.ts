/**
 * Seeded, tileable value noise and fractal sums of it, for textures generated
 * once on the CPU (no GPU, no Babylon: unit-tested in Node). Every function is
 * periodic over `period` lattice cells, so a texture built from it tiles.
 */

/** A small fast hash of integers to [0, 1). */
function hash3(x: number, y: number, seed: number): number {
  let h = (x * 374761393 + y * 668265263 + seed * 2147483647) | 0;
  h = Math.imul(h ^ (h >>> 13), 1274126177);
  h ^= h >>> 16;
  return (h >>> 0) / 4294967296;
}

function fade(t: number): number {
  return t * t * t * (t * (t * 6 - 15) + 10);
}

function wrap(i: number, period: number): number {
  return ((i % period) + period) % period;
}

/** Value noise in [0, 1) at (x, y) in lattice units, periodic over `period` cells in x and y. */
export function valueNoise(x: number, y: number, period: number, seed: number): number {
  const x0 = Math.floor(x);
  const y0 = Math.floor(y);
  const fx = fade(x - x0);
  const fy = fade(y - y0);
  const xa = wrap(x0, period);
  const xb = wrap(x0 + 1, period);
  const ya = wrap(y0, period);
  const yb = wrap(y0 + 1, period);
  const a = hash3(xa, ya, seed);
  const b = hash3(xb, ya, seed);
  const c = hash3(xa, yb, seed);
  const d = hash3(xb, yb, seed);
  return a + (b - a) * fx + (c - a) * fy + (a - b - c + d) * fx * fy;
}

/**
 * Fractal sum of `octaves` value noises (each twice the frequency and half the weight),
 * normalised to [0, 1). (u, v) in [0, 1) covers one tile; `period` is the first octave's cells.
 */
export function fbm(u: number, v: number, period: number, octaves: number, seed: number): number {
  let sum = 0;
  let weight = 0.5;
  let total = 0;
  let p = period;
  for (let o = 0; o < octaves; o++) {
    sum += weight * valueNoise(u * p, v * p, p, seed + o * 101);
    total += weight;
    weight *= 0.5;
    p *= 2;
  }
  return sum / total;
}
