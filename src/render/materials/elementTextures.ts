import { fbm, valueNoise } from './noise';
import { build, frac, shade, type Rgb, type TexturePixels } from './textures';

/**
 * The looks of the level's working parts, beside textures.ts's course surfaces: crates, gates,
 * trigger plates, fan grilles and bounce pads. Each is one face of its element (u, v in [0, 1)
 * across it; CourseMaterials fits the UVs to each face) except the grille, which tiles. Pure
 * bytes, as textures.ts.
 */
export type ElementKind = 'crate' | 'gate' | 'plate' | 'grille' | 'pad';

/** Distance from (u, v) to the face's nearest edge, 0 on the edge, 0.5 at the centre. */
function edge(u: number, v: number): number {
  return Math.min(u, 1 - u, v, 1 - v);
}

/** A crate face: a frame of boards round the edge, boards across the middle, a diagonal brace, nails. */
export function crateTexture(size: number, base: Rgb, seed = 21): TexturePixels {
  const frame = 0.12;
  return build(size, (u, v) => {
    const e = edge(u, v);
    const brace = Math.abs(u - v) < frame * 0.6 && e > frame;
    const inFrame = e < frame;
    const board = Math.floor(v * 4);
    const along = inFrame ? (Math.min(u, 1 - u) < frame ? v : u) : u;
    const grain = 0.5 + 0.5 * Math.sin((along * 6 + fbm(u, v, 4, 3, seed + board) * 2) * Math.PI * 2);
    const seam = !inFrame && !brace && frac(v * 4) < 0.04 ? 1 : 0;
    const nail =
      inFrame && Math.hypot(Math.min(u, 1 - u) - frame / 2, Math.min(v, 1 - v) - frame / 2) < 0.015;
    const tone = inFrame || brace ? 0.82 : 1;
    const k = tone * (0.82 + 0.16 * grain) * (1 - 0.5 * seam) * (nail ? 0.45 : 1);
    const h = (inFrame || brace ? 0.9 : 0.6) * (1 - seam) + 0.05 * grain + (nail ? 0.1 : 0);
    return { rgb: shade(base, k), h };
  });
}

const HAZARD_YELLOW: Rgb = [0.95, 0.72, 0.08];
const HAZARD_DARK: Rgb = [0.08, 0.08, 0.09];

/** A gate face: a steel door with raised vertical ribs, rivets, and a hazard-striped band at its foot (v near 0). */
export function gateTexture(size: number, base: Rgb, seed = 22): TexturePixels {
  const ribs = 6;
  return build(size, (u, v) => {
    if (v < 0.14) {
      const stripe = frac((u * 4 + v * 4) * 1.5) < 0.5;
      const wear = valueNoise(u * 64, v * 64, 64, seed) * 0.15;
      return { rgb: shade(stripe ? HAZARD_YELLOW : HAZARD_DARK, 0.92 - wear), h: 0.4 };
    }
    const r = frac(u * ribs);
    const rib = Math.abs(r - 0.5) < 0.09 ? 1 : 0;
    const rivet =
      (Math.abs(v - 0.2) < 0.02 || Math.abs(v - 0.94) < 0.02) && Math.abs(frac(u * ribs * 2) - 0.5) < 0.12;
    const streak = valueNoise(u * 6, v * 180, 180, seed + 1);
    const rust = Math.max(0, fbm(u, v, 3, 3, seed + 2) - 0.62) * 1.5;
    const k = (0.8 + 0.15 * streak + 0.15 * rib) * (1 - 0.4 * rust) + (rivet ? 0.18 : 0);
    const rgb = shade(base, k);
    rgb[0] += rust * 0.12;
    return { rgb, h: 0.45 + 0.35 * rib + (rivet ? 0.3 : 0) + 0.04 * streak };
  });
}

const PLATE_STEEL: Rgb = [0.55, 0.56, 0.58];

/** A trigger plate's top: raised diamond tread plate inside a border painted in the plate's colour, a ring in the middle. */
export function plateTexture(size: number, base: Rgb, seed = 23): TexturePixels {
  const cells = 8;
  return build(size, (u, v) => {
    const e = edge(u, v);
    const ring = Math.abs(Math.hypot(u - 0.5, v - 0.5) - 0.22) < 0.035;
    if (e < 0.1 || ring) {
      const chips = valueNoise(u * 48, v * 48, 48, seed) > 0.86 ? 0.75 : 1;
      return { rgb: shade(base, 0.95 * chips), h: 0.7 };
    }
    // Diamonds alternate in direction cell by cell, as on real tread plate.
    const cu = frac(u * cells) - 0.5;
    const cv = frac(v * cells) - 0.5;
    const flip = (Math.floor(u * cells) + Math.floor(v * cells)) % 2 === 0;
    const [a, b] = flip ? [cu + cv, cu - cv] : [cu - cv, cu + cv];
    const diamond = Math.abs(a) < 0.32 && Math.abs(b) < 0.08 ? 1 : 0;
    const grime = fbm(u, v, 4, 3, seed + 1);
    const k = (0.78 + 0.2 * diamond) * (0.9 + 0.2 * (grime - 0.5));
    return { rgb: shade(PLATE_STEEL, k), h: 0.3 + 0.5 * diamond };
  });
}

/** A fan grille (tiles): dark slots between bright slats, with a darker hub ring every tile. */
export function grilleTexture(size: number, base: Rgb, seed = 24): TexturePixels {
  const slats = 8;
  return build(size, (u, v) => {
    const slot = Math.abs(frac(v * slats) - 0.5) < 0.22;
    const streak = valueNoise(u * 96, v * 8, 96, seed);
    const k = slot ? 0.12 : 0.85 + 0.15 * streak;
    return { rgb: shade(base, k), h: slot ? 0 : 0.8 };
  });
}

/** A bounce pad's top: matte rubber with raised concentric rings (a target) and a pale rim. */
export function padTexture(size: number, base: Rgb, seed = 25): TexturePixels {
  return build(size, (u, v) => {
    const e = edge(u, v);
    const r = Math.hypot(u - 0.5, v - 0.5);
    const ringed = Math.abs(frac(r * 6) - 0.5) < 0.12 && r < 0.42;
    const matte = valueNoise(u * 128, v * 128, 128, seed);
    if (e < 0.05) return { rgb: [0.9, 0.88, 0.82], h: 0.8 };
    const k = (ringed ? 1.12 : 0.9) + 0.1 * (matte - 0.5);
    return { rgb: shade(base, k), h: (ringed ? 0.7 : 0.4) + 0.05 * matte };
  });
}

export function elementTexture(kind: ElementKind, size: number, base: Rgb): TexturePixels {
  switch (kind) {
    case 'crate':
      return crateTexture(size, base);
    case 'gate':
      return gateTexture(size, base);
    case 'plate':
      return plateTexture(size, base);
    case 'grille':
      return grilleTexture(size, base);
    case 'pad':
      return padTexture(size, base);
  }
}
