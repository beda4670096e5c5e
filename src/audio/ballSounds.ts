import { BALL_MATERIALS, ballMass } from '../game/rules/materials';
import { elementsOfType, type LevelData } from '../game/levels';
import { surfaceUnder, type GroundSurface } from './surfaces';
import { boxAround, sphereOverlapsBox, type Box } from '../core/box';
import { GRAVITY } from '../core/constants';
import type { Vec3 } from '../core/vec';
import type { BallMaterialName } from '../game/levels/ballMaterialNames';

/**
 * What the ball sounds like, as plain numbers (no Web Audio, tested in Node): the rolling noise's
 * level and pitch from its speed, material and surface; impacts from the change of velocity per
 * tick that gravity does not explain (the impulse the ground or a wall gave); a splash when it
 * enters the water. `SoundEffects` turns these cues into sound.
 */

export type Surface = GroundSurface | 'water';

/** How a surface colours the rolling: stone as the material says, wood hollow, grass muffled, metal ringing. */
export const SURFACE_TONES: Record<GroundSurface, { gain: number; pitch: number; q: number }> = {
  stone: { gain: 1, pitch: 1, q: 1 },
  wood: { gain: 1.1, pitch: 1.3, q: 1.6 },
  grass: { gain: 0.55, pitch: 0.6, q: 0.5 },
  metal: { gain: 0.9, pitch: 2.2, q: 3 },
};

interface MaterialVoice {
  /** Band-pass centre of the rolling noise at 1 m/s, Hz; it rises with speed. */
  rollHz: number;
  /** Level of the rolling noise at full speed, 0..1. */
  rollGain: number;
  /** Band-pass Q: wood and rock ring narrower, paper hisses broad. */
  rollQ: number;
  /** Pitch of an impact's body, Hz. */
  impactHz: number;
  /** How long an impact rings, s. */
  impactDecay: number;
}

export const MATERIAL_VOICES: Record<BallMaterialName, MaterialVoice> = {
  wood: { rollHz: 420, rollGain: 0.32, rollQ: 2.2, impactHz: 380, impactDecay: 0.18 },
  rock: { rollHz: 170, rollGain: 0.45, rollQ: 1.4, impactHz: 110, impactDecay: 0.32 },
  paper: { rollHz: 1900, rollGain: 0.16, rollQ: 0.7, impactHz: 1400, impactDecay: 0.06 },
  rubber: { rollHz: 260, rollGain: 0.22, rollQ: 1.0, impactHz: 200, impactDecay: 0.25 },
};

export interface RollingParams {
  /** 0..1 */
  gain: number;
  frequency: number;
  q: number;
}

const clamp01 = (x: number) => Math.min(1, Math.max(0, x));
const smoothstep = (a: number, b: number, x: number) => {
  const t = clamp01((x - a) / (b - a));
  return t * t * (3 - 2 * t);
};

/** Rolling noise for a ball moving at `speed` (m/s) on `surface`; silent below 0.15 m/s, saturating at 8 m/s. */
export function rollingParams(speed: number, material: BallMaterialName, surface: Surface): RollingParams {
  const voice = MATERIAL_VOICES[material];
  const s = Math.max(0, speed);
  const level = smoothstep(0.15, 1.2, s) * (0.3 + 0.7 * clamp01(s / 8));
  // Pitch climbs about an octave and a half from 1 to 8 m/s.
  const frequency = voice.rollHz * (0.7 + 0.3 * Math.min(s, 10)) ** 0.6;
  if (surface === 'water')
    // In the water: a lower, softer wash whatever the material.
    return { gain: 0.6 * level * Math.max(voice.rollGain, 0.25), frequency: 0.45 * frequency + 120, q: 0.8 };
  const tone = SURFACE_TONES[surface];
  return {
    gain: Math.min(1, voice.rollGain * level * tone.gain),
    frequency: frequency * tone.pitch,
    q: voice.rollQ * tone.q,
  };
}

/** Impulses (N·s) below this make no sound; at IMPACT_FULL an impact is at full level. */
export const IMPACT_FLOOR = 20;
export const IMPACT_FULL = 6000;

/** An impact's level from its impulse, 0..1: logarithmic, as loudness is. */
export function impactGain(impulse: number): number {
  if (impulse <= IMPACT_FLOOR) return 0;
  return clamp01(Math.log(impulse / IMPACT_FLOOR) / Math.log(IMPACT_FULL / IMPACT_FLOOR));
}

/** A splash's level from the speed the ball enters the water at (m/s) and its mass (kg). */
export function splashGain(speed: number, mass: number): number {
  return clamp01(0.15 + 0.12 * Math.max(0, speed) + 0.1 * Math.log10(Math.max(1, mass / 50)));
}

export interface BallObservation {
  position: Vec3;
  velocity: Vec3;
  material: BallMaterialName;
  /** Fluid particles touch it (GPU/CPU pools); when left out, whether it overlaps one of the level's water boxes. */
  inWater?: boolean;
  /** Default 0.5 m. */
  radius?: number;
}

export type BallCue =
  { kind: 'impact'; gain: number; material: BallMaterialName } | { kind: 'splash'; gain: number };

/** A velocity change per tick beyond gravity above this (m/s) is an impact, not rolling over seams. */
const IMPACT_DV = 0.7;
/** A downward acceleration beyond this fraction of g means nothing holds the ball up: it flies. */
const AIRBORNE_FRACTION = 0.6;
/** A jump farther than this in one tick is a respawn, not motion. */
const TELEPORT_M = 1.5;

/**
 * Follows the ball tick by tick and turns its motion into sound cues. There is no contact signal
 * from Havok, so the ball is taken to be in the air while it accelerates downward at nearly g
 * (rolling down even a steep ramp gives at most 5/7 g·sin²θ), and an impact is a change of
 * velocity that gravity does not explain, heard in proportion to the impulse m·Δv.
 */
export class BallSoundTracker {
  private previous: (BallObservation & { inWater: boolean }) | undefined;
  private airborneTicks = 0;
  private wasInWater = false;
  private splashCooldown = 0;
  private impactCooldown = 0;
  private readonly cues: BallCue[] = [];
  rolling: RollingParams = { gain: 0, frequency: 200, q: 1 };

  private readonly waterBoxes: Box[];

  /** `level`: its water boxes and the surfaces of its geometry (without one: no water, all stone). */
  constructor(
    private readonly dt: number,
    private readonly level?: LevelData,
  ) {
    this.waterBoxes = level ? elementsOfType(level, 'water').map((w) => boxAround(w.position, w.size)) : [];
  }

  /** True when the ball overlaps one of the level's water boxes (for the analytic water, which has no particles). */
  overlapsWater(position: Vec3, radius: number): boolean {
    return this.waterBoxes.some((box) => sphereOverlapsBox(position, radius, box));
  }

  observe(observation: BallObservation): void {
    const radius = observation.radius ?? 0.5;
    const ball = {
      ...observation,
      inWater: observation.inWater ?? this.overlapsWater(observation.position, radius),
    };
    const prev = this.previous;
    this.previous = ball;
    this.splashCooldown = Math.max(0, this.splashCooldown - this.dt);
    this.impactCooldown = Math.max(0, this.impactCooldown - this.dt);
    const [vx, vy, vz] = ball.velocity;
    if (!prev || distance(prev.position, ball.position) > TELEPORT_M) {
      this.wasInWater = ball.inWater;
      this.airborneTicks = 0;
      this.rolling = { ...this.rolling, gain: 0 };
      return;
    }
    const dv: Vec3 = [
      vx - prev.velocity[0],
      vy - prev.velocity[1] + GRAVITY * this.dt,
      vz - prev.velocity[2],
    ];
    const ay = (vy - prev.velocity[1]) / this.dt;
    this.airborneTicks = ay < -AIRBORNE_FRACTION * GRAVITY && !ball.inWater ? this.airborneTicks + 1 : 0;

    const mass = ballMass(BALL_MATERIALS[ball.material]);
    if (ball.inWater && !this.wasInWater && this.splashCooldown === 0) {
      this.cues.push({
        kind: 'splash',
        gain: splashGain(Math.abs(prev.velocity[1]) + 0.3 * hSpeed(prev.velocity), mass),
      });
      this.splashCooldown = 0.4;
    } else if (!ball.inWater) {
      const dvLength = Math.hypot(...dv);
      const gain = impactGain(mass * dvLength);
      if (dvLength > IMPACT_DV && gain > 0 && this.impactCooldown === 0) {
        this.cues.push({ kind: 'impact', gain, material: ball.material });
        this.impactCooldown = 0.06;
      }
    }
    this.wasInWater = ball.inWater;

    const speed = Math.hypot(vx, vy, vz);
    // Two ticks of free fall before the rolling stops: a bump is not a flight.
    this.rolling =
      this.airborneTicks >= 2
        ? { ...this.rolling, gain: 0 }
        : rollingParams(speed, ball.material, ball.inWater ? 'water' : this.surface(ball.position, radius));
  }

  /** The surface under the ball; stone where the level has none (moving platforms) or none is known. */
  private surface(position: Vec3, radius: number): GroundSurface {
    return (this.level && surfaceUnder(this.level, position, radius)) ?? 'stone';
  }

  /** The one-shot cues since the last call, oldest first. */
  drain(): BallCue[] {
    return this.cues.splice(0, this.cues.length);
  }
}

function distance(a: Vec3, b: Vec3): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

function hSpeed(v: Vec3): number {
  return Math.hypot(v[0], v[2]);
}
