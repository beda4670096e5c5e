import type { Vec3 } from '../../core/vec';
import { mulberry32 } from '../../core/random';
import { fbm } from '../materials/noise';
import { skyColor, smoothstep, type Rgb, type SkyParams } from './preetham';

/**
 * The sky after sunset, as plain numbers (no Babylon; unit-tested in Node): how far into the night
 * an hour is, the moon's path, the colour of the dusk and night sky in any direction, and the
 * stars. SkyMaterial's Preetham sky goes black once the sun is 2.3° down (its sun falls off a
 * cliff there), so the night layer (nightSky.ts) draws what follows: the dusk fading out, a
 * moonlit night blue, the moon and the stars. Nothing here changes while the sun is up, so the
 * daytime levels look as they always did.
 */

function normalize(v: Vec3): Vec3 {
  const l = Math.hypot(v[0], v[1], v[2]) || 1;
  return [v[0] / l, v[1] / l, v[2] / l];
}

function dot(a: Vec3, b: Vec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

const DEG = Math.PI / 180;

/**
 * How far into the night the sun's elevation (degrees) is: 0 while it is up or just set, 1 at
 * nautical dusk's end and after (14° down): the night sky's blue, the moonlight and the
 * night-time fog come in with it.
 */
export function nightAmount(sunElevation: number): number {
  return smoothstep(-3, -14, sunElevation);
}

/**
 * How much of the starlight shows (0..1): the first, brightest stars at civil dusk's end (6° down),
 * all of them once the sun is 15° down. Each star's own threshold is in starField.
 */
export function starVisibility(sunElevation: number): number {
  return smoothstep(-5, -15, sunElevation);
}

/**
 * How bright the sunset's afterglow still is, relative to the sky at sunset (0..1): it fades by
 * e every 3.5° the sun sinks, and takes over from SkyMaterial's own sky between 0° and 2.3°
 * below the horizon (where that one goes black).
 */
export function afterglow(sunElevation: number): number {
  if (sunElevation >= 0) return 0;
  return smoothstep(0, -2.3, sunElevation) * Math.exp(sunElevation / 3.5);
}

export const MOON_PEAK_ELEVATION = 50;
/** The night the moon crosses the sky: it rises in the east at SUNSET and sets in the west at SUNRISE. */
const NIGHT_START = 20;
const NIGHT_HOURS = 10;

/**
 * A full moon's path: opposite the sun, it rises in the east (+x) as the sun sets, is highest
 * (MOON_PEAK_ELEVATION) at 1 h over +z, and sets in the west at dawn. Below the horizon by day.
 */
export function moonDirectionAt(hour: number): { direction: Vec3; elevation: number } {
  const h = ((hour % 24) + 24) % 24;
  const phase = ((((h - NIGHT_START) % 24) + 24) % 24) / NIGHT_HOURS; // 0 at moonrise, 1 at moonset
  const up = phase <= 1;
  const elevation = up ? MOON_PEAK_ELEVATION * Math.sin(Math.PI * phase) : -10;
  const azimuth = Math.PI * Math.min(phase, 1);
  const el = elevation * DEG;
  const direction = normalize([
    Math.cos(el) * Math.cos(azimuth),
    Math.sin(el),
    Math.cos(el) * Math.sin(azimuth) * 0.8 + 0.2 * Math.cos(el),
  ]);
  return { direction, elevation };
}

/** The night sky's own colour (display values) at the horizon and at the zenith, before the moon brightens it. */
const NIGHT_HORIZON: Rgb = [0.03, 0.042, 0.085];
const NIGHT_ZENITH: Rgb = [0.006, 0.01, 0.03];
/** The moonlight scattered by the air: the halo around the moon and the sky it brightens. */
const MOON_GLOW: Rgb = [0.55, 0.65, 0.85];

export interface NightState {
  sunDirection: Vec3;
  sunElevation: number;
  moonDirection: Vec3;
  moonElevation: number;
  sky: SkyParams;
}

/**
 * The night layer's colour looking along `direction` (display values, added over SkyMaterial's
 * sky): the afterglow (the sky as it was at sunset, the sun just above the horizon where it set,
 * dimmed by afterglow()), and, as the night comes, a moonlit gradient from a pale horizon to a
 * deep zenith with a broad glow around the moon. Black while the sun is up.
 */
export function nightSkyColor(direction: Vec3, state: NightState): Rgb {
  const dir = normalize(direction);
  const out: Rgb = [0, 0, 0];
  const glow = afterglow(state.sunElevation);
  if (glow > 0.002) {
    // The sun where it set, 1° up: the sunset sky, as SkyMaterial drew it a moment before.
    const s = state.sunDirection;
    const flat = Math.hypot(s[0], s[2]) || 1;
    const sunset: Vec3 = [(s[0] / flat) * Math.cos(DEG), Math.sin(DEG), (s[2] / flat) * Math.cos(DEG)];
    const sky = skyColor(dir, sunset, state.sky, 0.15);
    for (let i = 0; i < 3; i++) out[i] += glow * sky[i];
  }
  const night = nightAmount(state.sunElevation);
  if (night > 0) {
    const up = Math.max(0, dir[1]);
    // Airglow and light pollution make the horizon the brightest part of a moonless night sky.
    const height = Math.pow(up, 0.45);
    const moonUp = smoothstep(-2, 12, state.moonElevation);
    const moonHeight = Math.sin(Math.max(0, state.moonElevation) * DEG);
    const angle = Math.acos(Math.max(-1, Math.min(1, dot(dir, state.moonDirection))));
    const halo = moonUp * (0.05 * Math.exp(-angle / (10 * DEG)) + 0.03 * Math.exp(-angle / (40 * DEG)));
    // A higher moon lights more of the sky (the scattered moonlight grows with its elevation).
    const lit = 1 + 0.8 * moonUp * moonHeight;
    for (let i = 0; i < 3; i++) {
      const base = NIGHT_HORIZON[i] + (NIGHT_ZENITH[i] - NIGHT_HORIZON[i]) * height;
      out[i] += night * (base * lit + halo * MOON_GLOW[i]);
    }
  }
  return [Math.min(1, out[0]), Math.min(1, out[1]), Math.min(1, out[2])];
}

/** The night layer's mean colour all around at one elevation (degrees): the fog and ambient light read it. */
export function nightRing(elevation: number, state: NightState, samples = 16): Rgb {
  const sum: Rgb = [0, 0, 0];
  const c = Math.cos(elevation * DEG);
  const s = Math.sin(elevation * DEG);
  for (let k = 0; k < samples; k++) {
    const a = (2 * Math.PI * k) / samples;
    const color = nightSkyColor([c * Math.cos(a), s, c * Math.sin(a)], state);
    for (let i = 0; i < 3; i++) sum[i] += color[i] / samples;
  }
  return sum;
}

/** The celestial pole the stars turn about: 40° up in the north (−z; the sun culminates toward +z). */
export const CELESTIAL_POLE: Vec3 = [0, Math.sin(40 * DEG), -Math.cos(40 * DEG)];
export const STAR_COUNT = 900;

export interface StarField {
  /** Unit directions, three per star, turned about the pole for the hour (15° an hour). */
  directions: Float32Array;
  /** Display colour per star, three per star, its brightness for the hour included (0: not shown). */
  colors: Float32Array;
  /** Stars shown at all (colour above 0). */
  shown: number;
}

/** Rotates `v` about the unit axis `k` by `angle` (Rodrigues). */
function rotateAbout(v: Vec3, k: Vec3, angle: number): Vec3 {
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  const kv = dot(k, v);
  const cross: Vec3 = [k[1] * v[2] - k[2] * v[1], k[2] * v[0] - k[0] * v[2], k[0] * v[1] - k[1] * v[0]];
  return [0, 1, 2].map((i) => v[i] * c + cross[i] * s + k[i] * kv * (1 - c)) as Vec3;
}

/**
 * The same seeded stars every night, spread evenly over the sphere, most of them faint (brightness
 * b = 0.25 + 0.75·x³). At `hour` they have turned about the pole by 15° an hour. A star shows once
 * the starlight's visibility passes 0.6·(1 − b): the bright ones first. Near the horizon the air
 * dims them (gone below 2°).
 */
export function starField(hour: number, sunElevation: number, seed = 11, count = STAR_COUNT): StarField {
  const random = mulberry32(seed);
  const directions = new Float32Array(count * 3);
  const colors = new Float32Array(count * 3);
  const visibility = starVisibility(sunElevation);
  const turn = (hour / 24) * 2 * Math.PI;
  let shown = 0;
  for (let i = 0; i < count; i++) {
    const y = 2 * random() - 1;
    const a = 2 * Math.PI * random();
    const r = Math.sqrt(1 - y * y);
    const d = rotateAbout([r * Math.cos(a), y, r * Math.sin(a)], CELESTIAL_POLE, turn);
    const b = 0.25 + 0.75 * random() ** 3;
    const warmth = random();
    const threshold = 0.6 * (1 - b);
    const appear = visibility <= threshold ? 0 : Math.min(1, (visibility - threshold) / 0.25);
    const air = smoothstep(2, 20, Math.asin(Math.max(-1, Math.min(1, d[1]))) / DEG);
    const k = b * appear * air;
    // Hot stars bluish, cool ones orange, most of them white.
    const tint: Rgb = warmth < 0.15 ? [1, 0.82, 0.65] : warmth > 0.85 ? [0.78, 0.86, 1] : [1, 1, 1];
    directions.set(d, i * 3);
    colors.set([tint[0] * k, tint[1] * k, tint[2] * k], i * 3);
    if (k > 0) shown++;
  }
  return { directions, colors, shown };
}

/**
 * The moon's disc as RGBA bytes (size × size): grey maria from fractal noise on a pale disc,
 * darkened toward the limb, its edge antialiased into the alpha.
 */
export function moonPixels(size: number, seed = 31): Uint8Array {
  const data = new Uint8Array(size * size * 4);
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const u = (x + 0.5) / size;
      const v = (y + 0.5) / size;
      const r = Math.hypot(u - 0.5, v - 0.5) * 2;
      const i = (y * size + x) * 4;
      const maria = fbm(u, v, 4, 4, seed);
      const limb = Math.sqrt(Math.max(0, 1 - r * r));
      const k = (0.75 + 0.25 * limb) * (maria > 0.55 ? 0.72 : 0.98 - 0.2 * maria);
      data[i] = Math.round(255 * k);
      data[i + 1] = Math.round(250 * k);
      data[i + 2] = Math.round(238 * k);
      data[i + 3] = Math.round(255 * Math.min(1, Math.max(0, (1 - r) * size * 0.5)));
    }
  }
  return data;
}

/** A soft round glow (white, alpha falling off as exp(−3r)), for the moon's halo. */
export function haloPixels(size: number): Uint8Array {
  const data = new Uint8Array(size * size * 4);
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const r = Math.hypot((x + 0.5) / size - 0.5, (y + 0.5) / size - 0.5) * 2;
      const i = (y * size + x) * 4;
      const a = r >= 1 ? 0 : Math.exp(-3 * r) * (1 - r);
      data[i] = data[i + 1] = data[i + 2] = Math.round(255 * a);
      data[i + 3] = Math.round(255 * a);
    }
  }
  return data;
}
