/**
 * The Preetham daylight model exactly as Babylon's SkyMaterial evaluates it
 * (@babylonjs/materials sky.fragment, WGSL and GLSL alike), ported to plain
 * numbers: the game asks it for the colour of the sky in a direction, so fog,
 * ambient light and the sun's colour come from the same sky the player sees.
 * No Babylon here (unit-tested in Node).
 */
import type { Vec3 } from '../../core/vec';

export type Rgb = [number, number, number];

/** The SkyMaterial uniforms that shape the sky. */
export interface SkyParams {
  luminance: number;
  turbidity: number;
  rayleigh: number;
  mieCoefficient: number;
  mieDirectionalG: number;
}

const LAMBDA: Vec3 = [680e-9, 550e-9, 450e-9];
const K: Vec3 = [0.686, 0.678, 0.666];
const V = 4;
const RAYLEIGH_ZENITH_LENGTH = 8.4e3;
const MIE_ZENITH_LENGTH = 1.25e3;
const EE = 1000;
const SUN_ANGULAR_DIAMETER_COS = 0.999956676946448;
const CUTOFF_ANGLE = Math.PI / 1.95;
const STEEPNESS = 1.5;
const W = 1000;

function normalize(v: Vec3): Vec3 {
  const l = Math.hypot(v[0], v[1], v[2]) || 1;
  return [v[0] / l, v[1] / l, v[2] / l];
}

function dot(a: Vec3, b: Vec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

function clamp01(x: number): number {
  return Math.min(1, Math.max(0, x));
}

/** Hermite step from 0 at e0 to 1 at e1 (either order), as GLSL's and WGSL's. */
export function smoothstep(e0: number, e1: number, x: number): number {
  const t = clamp01((x - e0) / (e1 - e0));
  return t * t * (3 - 2 * t);
}

function sunIntensity(zenithAngleCos: number): number {
  return EE * Math.max(0, 1 - Math.exp(-(CUTOFF_ANGLE - Math.acos(zenithAngleCos)) / STEEPNESS));
}

function betaRayleigh(rayleigh: number): Vec3 {
  const base = [94, 40, 18];
  return [0, 1, 2].map((i) => (0.0005 / base[i]) * rayleigh) as Vec3;
}

function betaMie(turbidity: number, mieCoefficient: number): Vec3 {
  const c = 0.2 * turbidity * 10e-18;
  return [0, 1, 2].map(
    (i) => 0.434 * c * Math.PI * Math.pow((2 * Math.PI) / LAMBDA[i], V - 2) * K[i] * mieCoefficient,
  ) as Vec3;
}

function opticalLength(zenithAngle: number, zenithLength: number): number {
  const deg = (zenithAngle * 180) / Math.PI;
  return zenithLength / (Math.cos(zenithAngle) + 0.15 * Math.pow(93.885 - deg, -1.253));
}

/** Light left of a ray crossing the atmosphere at this zenith angle (per channel, 0..1). */
export function extinction(zenithCos: number, params: SkyParams): Rgb {
  const zenithAngle = Math.acos(Math.max(0, Math.min(1, zenithCos)));
  const sR = opticalLength(zenithAngle, RAYLEIGH_ZENITH_LENGTH);
  const sM = opticalLength(zenithAngle, MIE_ZENITH_LENGTH);
  const bR = betaRayleigh(params.rayleigh);
  const bM = betaMie(params.turbidity, params.mieCoefficient);
  return [0, 1, 2].map((i) => Math.exp(-(bR[i] * sR + bM[i] * sM))) as Rgb;
}

function uncharted2(x: number): number {
  const A = 0.15;
  const B = 0.5;
  const C = 0.1;
  const D = 0.2;
  const E = 0.02;
  const F = 0.3;
  return (x * (A * x + C * B) + D * E) / (x * (A * x + B) + D * F) - E / F;
}

/**
 * The SkyMaterial's displayed colour (0..1, before image processing) looking along
 * `direction` with the sun along `sunDirection` (both world space, y up).
 */
export function skyColor(direction: Vec3, sunDirection: Vec3, params: SkyParams, horizonLift = 0): Rgb {
  const up: Vec3 = [0, 1, 0];
  const sun = normalize(sunDirection);
  const dir = normalize(direction);
  // SkyMaterial's cameraOffset: the gradient is read from a point `horizonLift` (fraction of the
  // sky's distance) above the camera, so the band seen just above the horizon shows more sky.
  const lifted = normalize([dir[0], dir[1] + horizonLift, dir[2]]);
  // The shader's sunPosition is the direction times the sky's distance (500).
  const sunfade = 1 - clamp01(1 - Math.exp((sun[1] * 500) / 450000));
  const rayleighCoefficient = params.rayleigh - (1 - sunfade);
  const sunE = sunIntensity(dot(sun, up));
  const betaR = betaRayleigh(rayleighCoefficient);
  const betaM = betaMie(params.turbidity, params.mieCoefficient);
  const zenithAngle = Math.acos(Math.max(0, dot(up, lifted)));
  const sR = opticalLength(zenithAngle, RAYLEIGH_ZENITH_LENGTH);
  const sM = opticalLength(zenithAngle, MIE_ZENITH_LENGTH);
  const cosTheta = dot(dir, sun);
  const rPhase = (3 / (16 * Math.PI)) * (1 + Math.pow(cosTheta * 0.5 + 0.5, 2));
  const g = params.mieDirectionalG;
  const mPhase = (1 / (4 * Math.PI)) * ((1 - g * g) / Math.pow(1 - 2 * g * cosTheta + g * g, 1.5));
  const horizonMix = clamp01(Math.pow(1 - dot(up, sun), 5));
  const sunDisk = smoothstep(SUN_ANGULAR_DIAMETER_COS, SUN_ANGULAR_DIAMETER_COS + 0.00002, cosTheta);
  const whiteScale = 1 / uncharted2(W);
  const exposure = Math.log2(2 / Math.pow(params.luminance, 4));
  const out: Rgb = [0, 0, 0];
  for (let i = 0; i < 3; i++) {
    const fex = Math.exp(-(betaR[i] * sR + betaM[i] * sM));
    const ratio = (betaR[i] * rPhase + betaM[i] * mPhase) / (betaR[i] + betaM[i]);
    let lin = Math.pow(sunE * ratio * (1 - fex), 1.5);
    lin *= 1 + (Math.pow(sunE * ratio * fex, 0.5) - 1) * horizonMix;
    const l0 = 0.1 * fex + sunE * 19000 * fex * sunDisk;
    const tex = (lin + l0) * 0.04 + [0, 0.001, 0.0025][i] * 0.3;
    out[i] = clamp01(uncharted2(exposure * tex) * whiteScale);
  }
  return out;
}

/** Mean sky colour over a ring of directions at one elevation (radians), all around. */
export function skyRing(
  elevation: number,
  sunDirection: Vec3,
  params: SkyParams,
  horizonLift = 0,
  samples = 16,
): Rgb {
  const sum: Rgb = [0, 0, 0];
  const c = Math.cos(elevation);
  const s = Math.sin(elevation);
  for (let k = 0; k < samples; k++) {
    const a = (2 * Math.PI * k) / samples;
    const color = skyColor([c * Math.cos(a), s, c * Math.sin(a)], sunDirection, params, horizonLift);
    for (let i = 0; i < 3; i++) sum[i] += color[i] / samples;
  }
  return sum;
}
