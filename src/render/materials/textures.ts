import { fbm, valueNoise } from './noise';
import { mulberry32 } from '../../core/random';

/**
 * Procedural surface textures, generated once on the CPU as RGBA bytes (no
 * Babylon, no GPU: unit-tested in Node). Each returns an albedo map that tiles
 * and a height map (0..1) that `normalMap` turns into a tangent-space normal map.
 */
export type Rgb = [number, number, number];

export interface TexturePixels {
  size: number;
  /** RGBA, 8 bits a channel; alpha 255 unless the texture says otherwise. */
  albedo: Uint8Array;
  /** Height per texel, 0..1 (bumps for the normal map). */
  height: Float32Array;
}

export type SurfaceKind = 'stone' | 'wood' | 'grass' | 'metal';
export type BallKind = 'wood' | 'rock' | 'paper' | 'rubber';

function byte(x: number): number {
  return Math.max(0, Math.min(255, Math.round(x * 255)));
}

/** A size × size texture from a function of (u, v) in [0, 1): colour, height and optional alpha. */
export function build(
  size: number,
  texel: (u: number, v: number) => { rgb: Rgb; h: number; a?: number },
): TexturePixels {
  const albedo = new Uint8Array(size * size * 4);
  const height = new Float32Array(size * size);
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const { rgb, h, a } = texel(x / size, y / size);
      const i = y * size + x;
      albedo[i * 4] = byte(rgb[0]);
      albedo[i * 4 + 1] = byte(rgb[1]);
      albedo[i * 4 + 2] = byte(rgb[2]);
      albedo[i * 4 + 3] = a === undefined ? 255 : byte(a);
      height[i] = h;
    }
  }
  return { size, albedo, height };
}

export function shade(base: Rgb, k: number): Rgb {
  return [base[0] * k, base[1] * k, base[2] * k];
}

export function frac(x: number): number {
  return x - Math.floor(x);
}

/** Flagstones: rows of irregular blocks with mortar joints, speckled and mottled. */
export function stoneTexture(size: number, base: Rgb, seed = 1): TexturePixels {
  const rows = 4;
  return build(size, (u, v) => {
    const row = Math.floor(v * rows);
    const offset = valueNoise(row * 3.1, 0.5, 64, seed) * 0.9;
    const cols = 3;
    const cu = u * cols + offset + (row % 2) * 0.5;
    const col = (((Math.floor(cu) % cols) + cols) % cols) + row * cols; // wraps: the tile repeats
    const du = Math.min(frac(cu), 1 - frac(cu)) / cols;
    const dv = Math.min(frac(v * rows), 1 - frac(v * rows)) / rows;
    const edge = Math.min(du, dv);
    const mortar = 1 - Math.min(1, Math.max(0, (edge - 0.004) / 0.01));
    const blockTone = 0.82 + 0.3 * valueNoise(col * 7.3, row * 5.1, 64, seed + 3);
    const mottle = fbm(u, v, 4, 4, seed + 9);
    const grain = valueNoise(u * 128, v * 128, 128, seed + 17);
    const k = (blockTone * (0.78 + 0.4 * mottle) + 0.12 * (grain - 0.5)) * (1 - 0.45 * mortar);
    return { rgb: shade(base, k), h: (1 - mortar) * (0.7 + 0.3 * mottle) };
  });
}

/** Planks running along v: a tone per plank, warped grain lines, dark joints and end seams. */
export function plankTexture(size: number, base: Rgb, seed = 2): TexturePixels {
  const planks = 4;
  const rand = mulberry32(seed);
  const tones = Array.from({ length: planks }, () => 0.8 + 0.35 * rand());
  const seams = Array.from({ length: planks }, () => rand());
  return build(size, (u, v) => {
    const p = Math.floor(u * planks);
    const across = frac(u * planks);
    const warp = fbm(u, v, 4, 3, seed + p) * 2.5;
    const grain = 0.5 + 0.5 * Math.sin((across * 9 + warp * 3) * Math.PI * 2);
    const fine = valueNoise(u * 256, v * 16, 256, seed + 5);
    const along = frac(v + seams[p]);
    const joint = across < 0.035 || across > 0.965 || along < 0.012 ? 1 : 0;
    const k = tones[p] * (0.8 + 0.18 * grain + 0.1 * (fine - 0.5)) * (1 - 0.55 * joint);
    return { rgb: shade(base, k), h: (1 - joint) * (0.85 + 0.15 * grain) };
  });
}

/** Short grass: mottled greens at three scales and bright blade speckles. */
export function grassTexture(size: number, base: Rgb, seed = 3): TexturePixels {
  return build(size, (u, v) => {
    const patches = fbm(u, v, 3, 3, seed);
    const tufts = fbm(u, v, 16, 2, seed + 7);
    const blades = valueNoise(u * 192, v * 192, 192, seed + 11);
    const k = 0.72 + 0.35 * patches + 0.2 * (tufts - 0.5) + (blades > 0.8 ? 0.25 : 0);
    const dry = Math.max(0, patches - 0.6) * 0.6; // a little yellow in the lightest patches
    const rgb: Rgb = [base[0] * k + dry * 0.25, base[1] * k + dry * 0.1, base[2] * k];
    return { rgb, h: 0.4 * tufts + 0.6 * blades };
  });
}

/** Brushed metal plates: streaks along u, plate seams, a few rivets. */
export function metalTexture(size: number, base: Rgb, seed = 4): TexturePixels {
  const plates = 2;
  return build(size, (u, v) => {
    const streak =
      valueNoise(u * 4, v * 220, 220, seed) * 0.6 + valueNoise(u * 8, v * 90, 90, seed + 1) * 0.4;
    const blotch = fbm(u, v, 3, 3, seed + 4);
    const pu = frac(u * plates);
    const pv = frac(v * plates);
    const seam = Math.min(pu, 1 - pu, pv, 1 - pv) < 0.008 ? 1 : 0;
    const ru = Math.min(pu, 1 - pu) - 0.05;
    const rv = Math.min(pv, 1 - pv) - 0.05;
    const rivet = Math.hypot(ru, rv) < 0.014 ? 1 : 0;
    const k = (0.82 + 0.18 * streak + 0.12 * (blotch - 0.5)) * (1 - 0.5 * seam) + 0.15 * rivet;
    return { rgb: shade(base, k), h: 0.5 + 0.08 * streak - 0.5 * seam + 0.4 * rivet };
  });
}

export function surfaceTexture(kind: SurfaceKind, size: number, base: Rgb): TexturePixels {
  switch (kind) {
    case 'stone':
      return stoneTexture(size, base);
    case 'wood':
      return plankTexture(size, base);
    case 'grass':
      return grassTexture(size, base);
    case 'metal':
      return metalTexture(size, base);
  }
}

/**
 * The ball's looks (a sphere's u runs around it, v pole to pole): wood grain rings, speckled rock,
 * fibrous paper and rubber with a pale band (so its spin shows). Paper's alpha is a noise whose
 * values are spread evenly over 0..1: an alpha cut-off rising from 0 to 1 dissolves it at an
 * even pace, the holes growing from scattered seeds.
 */
export function ballTexture(kind: BallKind, size: number, base: Rgb, seed = 5): TexturePixels {
  switch (kind) {
    case 'wood':
      return build(size, (u, v) => {
        const warp = fbm(u, v, 4, 3, seed) * 1.6;
        const rings = 0.5 + 0.5 * Math.sin((v * 14 + warp) * Math.PI * 2);
        const fine = valueNoise(u * 128, v * 24, 128, seed + 2);
        return { rgb: shade(base, 0.78 + 0.28 * rings + 0.08 * (fine - 0.5)), h: rings };
      });
    case 'rock':
      return build(size, (u, v) => {
        const lumps = fbm(u, v, 6, 4, seed + 3);
        const speck = valueNoise(u * 160, v * 80, 160, seed + 4);
        const crevice = lumps < 0.38 ? 0.7 : 1;
        const k = (0.7 + 0.55 * lumps) * crevice + (speck > 0.85 ? 0.2 : speck < 0.1 ? -0.15 : 0);
        return { rgb: shade(base, k), h: lumps };
      });
    case 'paper': {
      const pixels = build(size, (u, v) => {
        const fibre =
          valueNoise(u * 200, v * 60, 200, seed + 5) * 0.5 + valueNoise(u * 60, v * 200, 200, seed + 6) * 0.5;
        const blot = fbm(u, v, 4, 3, seed + 7);
        return { rgb: shade(base, 0.92 + 0.1 * fibre - 0.06 * blot), h: fibre, a: fbm(u, v, 5, 4, seed + 8) };
      });
      equalizeAlpha(pixels.albedo);
      return pixels;
    }
    case 'rubber':
      return build(size, (u, v) => {
        const band = Math.abs(v - 0.5) < 0.06 ? 1 : 0;
        const matte = valueNoise(u * 96, v * 48, 96, seed + 9);
        const rgb: Rgb = band ? [0.95, 0.9, 0.82] : shade(base, 0.92 + 0.12 * (matte - 0.5));
        return { rgb, h: band ? 0.9 : 0.5 + 0.1 * matte };
      });
  }
}

/** Replaces each alpha by its rank (0..255, evenly spread): a histogram equalisation. */
export function equalizeAlpha(rgba: Uint8Array): void {
  const n = rgba.length / 4;
  const order = Array.from({ length: n }, (_, i) => i).sort((a, b) => rgba[a * 4 + 3] - rgba[b * 4 + 3]);
  // Keep 1..254 so a cut-off of 0 shows everything and 1 hides everything.
  order.forEach((texel, rank) => (rgba[texel * 4 + 3] = 1 + Math.floor((rank / n) * 254)));
}

/** A tangent-space normal map (RGBA bytes) from a height map that tiles; `strength` scales the slopes. */
export function normalMap(height: Float32Array, size: number, strength: number): Uint8Array {
  const out = new Uint8Array(size * size * 4);
  const at = (x: number, y: number) => height[((y + size) % size) * size + ((x + size) % size)];
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const dx = (at(x + 1, y) - at(x - 1, y)) * strength;
      const dy = (at(x, y + 1) - at(x, y - 1)) * strength;
      const l = Math.hypot(dx, dy, 1);
      const i = (y * size + x) * 4;
      out[i] = byte((-dx / l) * 0.5 + 0.5);
      out[i + 1] = byte((-dy / l) * 0.5 + 0.5);
      out[i + 2] = byte((1 / l) * 0.5 + 0.5);
      out[i + 3] = 255;
    }
  }
  return out;
}
