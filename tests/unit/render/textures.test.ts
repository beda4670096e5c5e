import { describe, expect, it } from 'vitest';
import { fbm, valueNoise } from '../../../src/render/materials/noise';
import {
  ballTexture,
  equalizeAlpha,
  normalMap,
  surfaceTexture,
} from '../../../src/render/materials/textures';
import { cloudPixels, hazeAlpha } from '../../../src/render/sky/skyDome';
import { worldUvs } from '../../../src/render/materials/courseMaterials';

describe('procedural textures', () => {
  it('value noise is periodic over its period, in [0, 1), and depends on the seed', () => {
    let differs = 0;
    for (let i = 0; i < 50; i++) {
      const x = i * 0.37;
      const y = i * 0.71;
      const n = valueNoise(x, y, 8, 3);
      expect(n).toBeGreaterThanOrEqual(0);
      expect(n).toBeLessThan(1);
      expect(valueNoise(x + 8, y - 16, 8, 3)).toBeCloseTo(n, 12);
      if (Math.abs(valueNoise(x, y, 8, 4) - n) > 1e-3) differs++;
    }
    expect(differs).toBeGreaterThan(40);
    // fbm tiles over the unit square.
    expect(fbm(0.999999, 0.3, 4, 4, 1)).toBeCloseTo(fbm(0, 0.3, 4, 4, 1), 4);
  });

  it('each surface texture tiles: its right and left edges differ no more than the widest step inside it', () => {
    const size = 64;
    for (const kind of ['stone', 'wood', 'grass', 'metal'] as const) {
      const { albedo } = surfaceTexture(kind, size, [0.5, 0.5, 0.5]);
      const column = (x: number) => Array.from({ length: size }, (_, y) => albedo[(y * size + x) * 4]);
      const gap = (a: number[], b: number[]) => a.reduce((s, v, i) => s + Math.abs(v - b[i]), 0) / size;
      const seam = gap(column(size - 1), column(0));
      let widest = 0; // the largest step between neighbouring columns inside the tile (mortar, joints)
      for (let x = 0; x + 1 < size; x++) widest = Math.max(widest, gap(column(x), column(x + 1)));
      expect(seam, kind).toBeLessThanOrEqual(widest);
      // Not flat: a texture, not a colour.
      const values = column(20);
      expect(Math.max(...values) - Math.min(...values), kind).toBeGreaterThan(10);
    }
  });

  it('is deterministic: the same call gives the same bytes', () => {
    const a = ballTexture('rock', 32, [0.45, 0.46, 0.48]).albedo;
    const b = ballTexture('rock', 32, [0.45, 0.46, 0.48]).albedo;
    expect(Buffer.from(a).equals(Buffer.from(b))).toBe(true);
  });

  it("paper's dissolve alpha is spread evenly: each tenth of the cut-off range holds ~10% of the texels", () => {
    const { albedo } = ballTexture('paper', 64, [0.93, 0.92, 0.86]);
    const bins = new Array(10).fill(0);
    for (let i = 3; i < albedo.length; i += 4) bins[Math.min(9, Math.floor((albedo[i] / 255) * 10))]++;
    const n = albedo.length / 4;
    for (const b of bins) expect(Math.abs(b / n - 0.1)).toBeLessThan(0.02);
    const rgba = new Uint8Array([0, 0, 0, 7, 0, 0, 0, 7, 0, 0, 0, 200, 0, 0, 0, 3]);
    equalizeAlpha(rgba);
    expect([rgba[3], rgba[7], rgba[11], rgba[15]].every((a) => a >= 1 && a <= 254)).toBe(true);
    expect(rgba[15]).toBeLessThan(rgba[3]);
    expect(rgba[11]).toBeGreaterThan(rgba[7]);
  });

  it('a flat height map gives a flat normal map (0.5, 0.5, 1); a slope tilts it against the rise', () => {
    const flat = normalMap(new Float32Array(16).fill(0.5), 4, 5);
    for (let i = 0; i < 16; i++)
      expect([flat[i * 4], flat[i * 4 + 1], flat[i * 4 + 2]]).toEqual([128, 128, 255]);
    const ramp = new Float32Array(64).map((_, i) => (i % 8) / 8);
    const tilted = normalMap(ramp, 8, 5);
    expect(tilted[(3 * 8 + 3) * 4]).toBeLessThan(100); // x rises → normal leans −x
  });

  it('clouds fade to nothing at the rim; the haze is opaque below the horizon and clear at its top', () => {
    const size = 32;
    const clouds = cloudPixels(size, 7);
    for (const [x, y] of [
      [0, 0],
      [size - 1, 0],
      [0, size / 2],
    ])
      expect(clouds[(y * size + x) * 4 + 3]).toBe(0);
    expect(clouds[((size - 1) * size + size / 2) * 4 + 3]).toBeLessThan(60);
    let covered = 0;
    for (let i = 3; i < clouds.length; i += 4) if (clouds[i] > 64) covered++;
    expect(covered / (size * size)).toBeGreaterThan(0.05);
    expect(hazeAlpha(0)).toBe(1);
    expect(hazeAlpha(0.6)).toBe(1);
    expect(hazeAlpha(1)).toBe(0);
    expect(hazeAlpha(0.85)).toBeLessThan(hazeAlpha(0.75));
  });

  it('box-projected UVs keep tiles square: a 4 × 8 m top face spans 2 × 4 tiles of 2 m', () => {
    // Four corners of a top face (normal +y) of a box 4 m wide (x) and 8 m deep (z).
    const positions = [-2, 0.5, -4, 2, 0.5, -4, 2, 0.5, 4, -2, 0.5, 4];
    const normals = [0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0];
    const uv = worldUvs(positions, normals, 2, false);
    expect(uv[2] - uv[0]).toBeCloseTo(2); // u across x
    expect(uv[5] - uv[3]).toBeCloseTo(4); // v along z
    // A side face (normal +x) takes z and y.
    const side = worldUvs([2, -0.5, -4, 2, 0.5, 4], [1, 0, 0, 1, 0, 0], 2, false);
    expect(side[2] - side[0]).toBeCloseTo(4);
    expect(side[3] - side[1]).toBeCloseTo(0.5);
  });
});
