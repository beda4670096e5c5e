import type { Vec3 } from '../../core/vec';
import { extinction, skyRing, smoothstep, type Rgb, type SkyParams } from './preetham';
import { moonDirectionAt, nightAmount, nightRing, starVisibility, type NightState } from './night';

/**
 * One day, as the levels see it: a pure function from the hour (0..24) to the
 * sun's place, colour and strength, the sky's shape (SkyMaterial's uniforms)
 * and the colours the rest of the scene takes from that sky (fog at the
 * horizon, the hemispheric ambient light, the clouds' tint). No Babylon here.
 */
export interface Daylight {
  hour: number;
  /** Unit vector from the scene toward the sun (y up). */
  sunDirection: Vec3;
  /** Degrees above the horizon (negative at night). */
  sunElevation: number;
  /** The direct sunlight's colour (max channel 1) and its strength for a DirectionalLight. */
  sunColor: Rgb;
  sunIntensity: number;
  sky: SkyParams;
  /** The sky's mean colour just above the horizon, all around. */
  horizon: Rgb;
  /**
   * The haze that hides the horizon and the void below the course: the sky's horizon colour
   * blended with the hour's tint (pink morning mist, golden afternoon, orange dusk). The fog colour.
   */
  haze: Rgb;
  /** The sky's mean colour high up: the ambient light from above. */
  zenith: Rgb;
  ambientSky: Rgb;
  ambientGround: Rgb;
  ambientIntensity: number;
  /** Colour of the lit side of the clouds. */
  cloudColor: Rgb;
  /** The full moon (night.ts): below the horizon by day. */
  moonDirection: Vec3;
  moonElevation: number;
  /** 0 by day and at sunset, 1 once the sun is 14° down (nightAmount). */
  night: number;
  /** Share of the starlight shown, 0..1 (starVisibility). */
  stars: number;
  /**
   * The scene's one directional light: the sun (sunDirection, sunColor, sunIntensity exactly) while
   * it outshines the moon, else the moonlight.
   */
  light: { direction: Vec3; color: Rgb; intensity: number };
}

/** Moonlight's colour: pale blue (the eye's night vision, not the moon's own spectrum). */
const MOONLIGHT: Rgb = [0.62, 0.72, 1];
const MOONLIGHT_INTENSITY = 0.5;
/** What the ground gives back at night: a little of the sky's blue. */
const NIGHT_GROUND: Rgb = [0.12, 0.13, 0.2];
const NIGHT_CLOUDS: Rgb = [0.09, 0.1, 0.15];

export const SUNRISE = 6;
export const SUNSET = 20;
const NOON_ELEVATION = 62;
/** SkyMaterial's cameraOffset over its distance: lifts the gradient so the band seen above the horizon has colour. */
export const HORIZON_LIFT = 0.15;

/** The dream-like haze's tint through the day (blended in between). */
const HAZE_KEYS: { hour: number; tint: Rgb; weight: number }[] = [
  { hour: 0, tint: [0.1, 0.12, 0.25], weight: 0.6 },
  { hour: 6, tint: [1, 0.66, 0.55], weight: 0.75 },
  { hour: 8, tint: [1, 0.82, 0.62], weight: 0.72 },
  { hour: 11, tint: [0.78, 0.88, 1], weight: 0.35 },
  { hour: 14, tint: [0.9, 0.92, 0.95], weight: 0.3 },
  { hour: 16.5, tint: [1, 0.86, 0.6], weight: 0.5 },
  { hour: 19.5, tint: [1, 0.55, 0.45], weight: 0.7 },
  { hour: 21, tint: [0.35, 0.22, 0.4], weight: 0.6 },
  { hour: 24, tint: [0.1, 0.12, 0.25], weight: 0.6 },
];

/** Sky uniforms at a few hours (blended in between): clear mornings, hazy afternoons, a dusty dusk. */
const SKY_KEYS: { hour: number; sky: SkyParams }[] = [
  { hour: 0, sky: { luminance: 1, turbidity: 3, rayleigh: 1, mieCoefficient: 0.005, mieDirectionalG: 0.8 } },
  {
    hour: 6,
    sky: { luminance: 0.85, turbidity: 4, rayleigh: 2.5, mieCoefficient: 0.006, mieDirectionalG: 0.8 },
  },
  {
    hour: 9,
    sky: { luminance: 1, turbidity: 2.2, rayleigh: 1.6, mieCoefficient: 0.004, mieDirectionalG: 0.8 },
  },
  { hour: 13, sky: { luminance: 1, turbidity: 3, rayleigh: 2, mieCoefficient: 0.005, mieDirectionalG: 0.8 } },
  {
    hour: 16,
    sky: { luminance: 0.95, turbidity: 7, rayleigh: 2.4, mieCoefficient: 0.006, mieDirectionalG: 0.82 },
  },
  {
    hour: 19.5,
    sky: { luminance: 0.8, turbidity: 10, rayleigh: 3.2, mieCoefficient: 0.008, mieDirectionalG: 0.86 },
  },
  { hour: 24, sky: { luminance: 1, turbidity: 3, rayleigh: 1, mieCoefficient: 0.005, mieDirectionalG: 0.8 } },
];

function lerp(a: number, b: number, t: number): number {
  return a + (b - a) * t;
}

function mix(a: Rgb, b: Rgb, t: number): Rgb {
  return [lerp(a[0], b[0], t), lerp(a[1], b[1], t), lerp(a[2], b[2], t)];
}

function wrapHour(hour: number): number {
  return ((hour % 24) + 24) % 24;
}

function hazeAt(hour: number): { tint: Rgb; weight: number } {
  const h = wrapHour(hour);
  let i = 0;
  while (i < HAZE_KEYS.length - 2 && HAZE_KEYS[i + 1].hour <= h) i++;
  const a = HAZE_KEYS[i];
  const b = HAZE_KEYS[i + 1];
  const t = (h - a.hour) / (b.hour - a.hour);
  return { tint: mix(a.tint, b.tint, t), weight: lerp(a.weight, b.weight, t) };
}

export function skyParamsAt(hour: number): SkyParams {
  const h = wrapHour(hour);
  let i = 0;
  while (i < SKY_KEYS.length - 2 && SKY_KEYS[i + 1].hour <= h) i++;
  const a = SKY_KEYS[i];
  const b = SKY_KEYS[i + 1];
  const t = (h - a.hour) / (b.hour - a.hour);
  return {
    luminance: lerp(a.sky.luminance, b.sky.luminance, t),
    turbidity: lerp(a.sky.turbidity, b.sky.turbidity, t),
    rayleigh: lerp(a.sky.rayleigh, b.sky.rayleigh, t),
    mieCoefficient: lerp(a.sky.mieCoefficient, b.sky.mieCoefficient, t),
    mieDirectionalG: lerp(a.sky.mieDirectionalG, b.sky.mieDirectionalG, t),
  };
}

/**
 * The sun's direction: it rises in the east (+x) at SUNRISE, passes +z at its highest and
 * sets in the west (−x) at SUNSET, leaning toward +z (the way a level's start looks); at night it is below the horizon by the same arc.
 */
export function sunDirectionAt(hour: number): { direction: Vec3; elevation: number } {
  const h = wrapHour(hour);
  const dayLength = SUNSET - SUNRISE;
  const phase = (h - SUNRISE) / dayLength; // 0 at sunrise, 1 at sunset; outside [0, 1] at night
  const elevation = NOON_ELEVATION * Math.sin(Math.PI * phase) * (phase >= 0 && phase <= 1 ? 1 : 0.5);
  const azimuth = Math.PI * phase; // 0 east, π/2 south, π west
  const el = (elevation * Math.PI) / 180;
  const direction: Vec3 = [
    Math.cos(el) * Math.cos(azimuth),
    Math.sin(el),
    Math.cos(el) * Math.sin(azimuth) * 0.8 + 0.2 * Math.cos(el),
  ];
  const l = Math.hypot(...direction);
  return { direction: [direction[0] / l, direction[1] / l, direction[2] / l], elevation };
}

export function daylightAt(hour: number): Daylight {
  const { direction, elevation } = sunDirectionAt(hour);
  const sky = skyParamsAt(hour);
  // Direct light: the sky's own extinction along the sun's path (reddens as the sun sinks).
  const fex = extinction(Math.max(0.02, direction[1]), sky);
  const peak = Math.max(...fex) || 1;
  const sunColor = fex.map((c) => Math.pow(c / peak, 0.55)) as Rgb;
  const up = smoothstep(-3, 15, elevation);
  const sunIntensity = 0.05 + 1.1 * up;
  // A starless night still leaves a little blue in the sky; after sunset the night layer's own
  // colours (the afterglow, the moonlit blue: night.ts) take over from SkyMaterial's.
  const floor: Rgb = [0.03, 0.04, 0.08];
  const moon = moonDirectionAt(hour);
  const nightState: NightState = {
    sunDirection: direction,
    sunElevation: elevation,
    moonDirection: moon.direction,
    moonElevation: moon.elevation,
    sky,
  };
  const ring = (deg: number) => {
    const day = skyRing((deg * Math.PI) / 180, direction, sky, HORIZON_LIFT);
    if (elevation >= 0) return day.map((c, i) => Math.max(c, floor[i])) as Rgb;
    const dark = nightRing(deg, nightState);
    return day.map((c, i) => Math.max(c + dark[i], floor[i] * (1 - night))) as Rgb;
  };
  const night = nightAmount(elevation);
  const horizon = ring(3);
  const zenith = ring(60);
  const tint = hazeAt(hour);
  // The haze glows: never darker than half white by day (it hides the void below the course).
  const glow = Math.max(...horizon, 0.08 + 0.52 * smoothstep(-4, 4, elevation));
  const haze = mix(horizon, [tint.tint[0] * glow, tint.tint[1] * glow, tint.tint[2] * glow], tint.weight);
  // Ambient light keeps the sky's hue (normalised) at a strength that keeps the course readable
  // at dusk; the ground bounces the sunlight back, tinted by grass and stone.
  const hue = (c: Rgb): Rgb => {
    const m = Math.max(...c, 1e-3);
    return [c[0] / m, c[1] / m, c[2] / m];
  };
  const ambientSky = mix(hue(mix(zenith, haze, 0.4)), [1, 1, 1], 0.25);
  const ambientGround = mix(
    mix([0.35, 0.3, 0.3], NIGHT_GROUND, night),
    mix(sunColor, [0.55, 0.5, 0.42], 0.5),
    up,
  );
  const cloudColor = mix(
    mix([0.35, 0.38, 0.5], NIGHT_CLOUDS, night),
    mix(sunColor, [1, 1, 1], smoothstep(5, 35, elevation)),
    up,
  );
  const moonIntensity = MOONLIGHT_INTENSITY * night * smoothstep(-2, 10, moon.elevation);
  const light =
    moonIntensity > sunIntensity
      ? { direction: moon.direction, color: MOONLIGHT, intensity: moonIntensity }
      : { direction, color: sunColor, intensity: sunIntensity };
  return {
    hour: wrapHour(hour),
    sunDirection: direction,
    sunElevation: elevation,
    sunColor,
    sunIntensity,
    sky,
    horizon,
    haze,
    zenith,
    ambientSky,
    ambientGround,
    // Dimmer at night, but never so dark that the course is hard to read.
    ambientIntensity: (0.5 + 0.25 * smoothstep(0, 40, elevation)) * (1 - 0.2 * night),
    cloudColor,
    moonDirection: moon.direction,
    moonElevation: moon.elevation,
    night,
    stars: starVisibility(elevation),
    light,
  };
}
