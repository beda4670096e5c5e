import { describe, expect, it } from 'vitest';
import {
  BallSoundTracker,
  impactGain,
  rollingParams,
  splashGain,
  type BallCue,
  type BallObservation,
} from '../../../src/audio/ballSounds';
import { surfaceUnder } from '../../../src/audio/surfaces';
import { parseLevel } from '../../../src/game/levels';
import type { Vec3 } from '../../../src/core/vec';

/** A minimal valid level holding `elements`. */
function levelWith(elements: unknown[]) {
  return parseLevel(
    {
      schemaVersion: 2,
      id: 'sound-test',
      name: 'Sound test',
      timeOfDay: 12,
      spawn: { position: [0, 1, 0] },
      goal: { position: [50, 0, 50], size: [1, 1, 1] },
      killHeight: -10,
      medals: { gold: 1, silver: 2, bronze: 3 },
      elements,
    },
    'sound-test.json',
  );
}

const DT = 1 / 120;
const MATERIALS = ['wood', 'rock', 'paper', 'rubber'] as const;

describe('rolling, impact and splash mappings', () => {
  it('rolling is silent at rest and grows louder and higher with speed, for every material', () => {
    for (const m of MATERIALS) {
      expect(rollingParams(0, m, 'stone').gain).toBe(0);
      expect(rollingParams(0.1, m, 'stone').gain).toBe(0);
      let last = rollingParams(0.3, m, 'stone');
      for (const speed of [0.6, 1, 2, 4, 8]) {
        const p = rollingParams(speed, m, 'stone');
        expect(p.gain).toBeGreaterThan(last.gain);
        expect(p.frequency).toBeGreaterThan(last.frequency);
        expect(p.gain).toBeLessThanOrEqual(1);
        last = p;
      }
    }
  });

  it('materials sound apart: rock rolls lowest and loudest, paper highest and softest', () => {
    const at = (m: (typeof MATERIALS)[number]) => rollingParams(4, m, 'stone');
    for (const m of ['wood', 'rubber', 'paper'] as const) {
      expect(at('rock').frequency).toBeLessThan(at(m).frequency);
      expect(at('rock').gain).toBeGreaterThan(at(m).gain);
    }
    for (const m of ['wood', 'rubber', 'rock'] as const) {
      expect(at('paper').frequency).toBeGreaterThan(at(m).frequency * 2);
      expect(at('paper').gain).toBeLessThan(at(m).gain);
    }
  });

  it('surfaces colour the rolling: grass muffles, metal rings higher, wood rings hollow', () => {
    for (const m of MATERIALS) {
      const stone = rollingParams(4, m, 'stone');
      expect(rollingParams(4, m, 'grass').gain).toBeLessThan(stone.gain * 0.7);
      expect(rollingParams(4, m, 'metal').frequency).toBeGreaterThan(stone.frequency * 1.5);
      expect(rollingParams(4, m, 'metal').q).toBeGreaterThan(stone.q * 2);
      expect(rollingParams(4, m, 'wood').q).toBeGreaterThan(stone.q);
    }
  });

  it('finds the surface under the ball from the level: boxes (rotated too), ramps, bridges; null in the air', () => {
    const level = levelWith([
      { type: 'box', position: [0, -0.5, 0], size: [8, 1, 12], surface: 'grass' },
      // 4 m long along its own x, turned 30° about y: its x axis points along world (cos 30°, 0, −sin 30°).
      { type: 'box', position: [20, -0.5, 0], size: [4, 1, 1], rotationY: 30, surface: 'metal' },
      { type: 'ramp', from: [0, 0, 6], to: [0, -2, 14], width: 3, surface: 'stone' },
      { type: 'bridge', id: 'b', from: [10, 0, 0], to: [10, 0, 8], width: 2, planks: 8, maxLoad: 500 },
    ]);
    expect(surfaceUnder(level, [1, 0.5, 2], 0.5)).toBe('grass');
    expect(surfaceUnder(level, [1, 2.5, 2], 0.5)).toBeNull();
    const c = Math.cos(Math.PI / 6);
    const s = Math.sin(Math.PI / 6);
    expect(surfaceUnder(level, [20 + 1.5 * c, 0.5, -1.5 * s], 0.5)).toBe('metal');
    // Mirrored about x (the opposite turn) it is off the box.
    expect(surfaceUnder(level, [20 + 1.5 * c, 0.5, 1.5 * s], 0.5)).toBeNull();
    // Half-way down the ramp the surface is at y = −1; the centre sits r/cos θ above it.
    expect(surfaceUnder(level, [0, -1 + 0.5 / Math.cos(Math.atan(2 / 8)), 10], 0.5)).toBe('stone');
    expect(surfaceUnder(level, [10, 0.5, 4], 0.5)).toBe('wood');
  });

  it('a bounce pad and an upward fan sound as the metal they are set in', () => {
    const level = levelWith([
      { type: 'bouncePad', position: [0, -0.2, 0] },
      { type: 'fan', position: [5, 0, 0] },
    ]);
    expect(surfaceUnder(level, [0.5, 0.5, 0.5], 0.5)).toBe('metal');
    expect(surfaceUnder(level, [5, 0.5, 0.5], 0.5)).toBe('metal');
    expect(surfaceUnder(level, [2.5, 0.5, 0], 0.5)).toBeNull();
  });

  it('the water surface washes lower than the ground', () => {
    for (const m of MATERIALS)
      expect(rollingParams(3, m, 'water').frequency).toBeLessThan(rollingParams(3, m, 'stone').frequency);
  });

  it('impacts: silent below 20 N·s, logarithmic, full at 6000 N·s', () => {
    expect(impactGain(10)).toBe(0);
    expect(impactGain(6000)).toBeCloseTo(1, 6);
    expect(impactGain(1e5)).toBe(1);
    // Each doubling adds the same step (log scale): 200 → 400 → 800.
    const step1 = impactGain(400) - impactGain(200);
    const step2 = impactGain(800) - impactGain(400);
    expect(step1).toBeCloseTo(step2, 6);
    expect(step1).toBeGreaterThan(0.05);
  });

  it('a faster or heavier entry makes a louder splash', () => {
    expect(splashGain(4, 366)).toBeGreaterThan(splashGain(1, 366));
    expect(splashGain(3, 1361)).toBeGreaterThan(splashGain(3, 52));
    expect(splashGain(100, 2000)).toBe(1);
  });
});

/** Runs the tracker over a trajectory given as velocity per tick (positions integrated). */
function run(
  tracker: BallSoundTracker,
  velocities: Vec3[],
  extra: Partial<BallObservation> = {},
  start: Vec3 = [0, 1, 0],
) {
  const cues: BallCue[] = [];
  const gains: number[] = [];
  const p: Vec3 = [...start];
  for (const v of velocities) {
    for (let i = 0; i < 3; i++) p[i] += v[i] * DT;
    tracker.observe({ position: [...p], velocity: v, material: 'wood', inWater: false, ...extra });
    cues.push(...tracker.drain());
    gains.push(tracker.rolling.gain);
  }
  return { cues, gains };
}

describe('BallSoundTracker', () => {
  it('rolling on flat ground at 4 m/s: a steady rolling sound and no impact', () => {
    const { cues, gains } = run(
      new BallSoundTracker(DT),
      Array.from({ length: 240 }, () => [4, 0, 0] as Vec3),
    );
    expect(cues).toEqual([]);
    expect(Math.min(...gains.slice(1))).toBeGreaterThan(0.1);
  });

  it('rolling down a 30° ramp is not flight; free fall silences the rolling within 3 ticks', () => {
    // On a 30° ramp the ball accelerates at 5/7·g·sin θ along it: 0.18 g downward.
    const a = (5 / 7) * 9.81 * 0.5;
    const ramp = Array.from({ length: 120 }, (_, i) => {
      const s = 1 + a * i * DT;
      return [s * Math.cos(Math.PI / 6), -s * 0.5, 0] as Vec3;
    });
    const onRamp = run(new BallSoundTracker(DT), ramp);
    expect(Math.min(...onRamp.gains.slice(1))).toBeGreaterThan(0.05);
    const fall = Array.from({ length: 60 }, (_, i) => [3, -9.81 * i * DT, 0] as Vec3);
    const flying = run(new BallSoundTracker(DT), fall);
    expect(flying.gains.slice(3).every((g) => g === 0)).toBe(true);
    expect(flying.cues).toEqual([]);
  });

  it('landing from a 2 m fall is one impact, louder than landing from 0.3 m', () => {
    const landing = (height: number) => {
      const vImpact = Math.sqrt(2 * 9.81 * height);
      const n = Math.ceil(vImpact / (9.81 * DT));
      const fall = Array.from({ length: n }, (_, i) => [0, -9.81 * i * DT, 0] as Vec3);
      const after = Array.from({ length: 30 }, () => [0, 0, 0] as Vec3);
      return run(new BallSoundTracker(DT), [...fall, ...after], {}, [0, 3, 0]).cues;
    };
    const high = landing(2);
    const low = landing(0.3);
    expect(high).toHaveLength(1);
    expect(low).toHaveLength(1);
    const g = (c: BallCue[]) => (c[0].kind === 'impact' ? c[0].gain : 0);
    expect(g(high)).toBeGreaterThan(g(low) + 0.1);
  });

  it('entering the water splashes once; a respawn (teleport) makes no impact', () => {
    const tracker = new BallSoundTracker(DT);
    const velocities = Array.from({ length: 40 }, (_, i) => [0, -3 + (i > 20 ? 2.5 : 0), 0] as Vec3);
    const cues: BallCue[] = [];
    velocities.forEach((v, i) => {
      tracker.observe({ position: [0, 2 - i * 0.025, 0], velocity: v, material: 'rock', inWater: i > 20 });
      cues.push(...tracker.drain());
    });
    expect(cues.map((c) => c.kind)).toEqual(['splash']);
    // A respawn: the ball stops dead 10 m away.
    tracker.observe({ position: [10, 5, 0], velocity: [0, 0, 0], material: 'rock', inWater: false });
    expect(tracker.drain()).toEqual([]);
  });

  it('rolls with the surface it is on: on the level’s grass softer than on its metal', () => {
    const level = levelWith([
      { type: 'box', position: [0, -0.5, 0], size: [20, 1, 4], surface: 'grass' },
      { type: 'box', position: [0, -0.5, 10], size: [20, 1, 4], surface: 'metal' },
    ]);
    const roll = (z: number) => {
      const t = new BallSoundTracker(DT, level);
      return run(
        t,
        Array.from({ length: 30 }, () => [4, 0, 0] as Vec3),
        {},
        [-5, 0.5, z],
      );
    };
    const grass = roll(0).gains.at(-1)!;
    const metal = roll(10).gains.at(-1)!;
    expect(grass).toBeGreaterThan(0);
    expect(metal).toBeGreaterThan(grass * 1.4);
  });

  it('knows the analytic water boxes', () => {
    const t = new BallSoundTracker(DT, levelWith([{ type: 'water', position: [0, 0, 0], size: [2, 2, 2] }]));
    expect(t.overlapsWater([0, 1.4, 0], 0.5)).toBe(true);
    expect(t.overlapsWater([0, 1.6, 0], 0.5)).toBe(false);
  });
});
