import { describe, expect, it } from 'vitest';
import { compose, Composer, lydianScale } from '../../../src/audio/music/composer';
import { daylight, moodFor } from '../../../src/audio/music/mood';

const SEEDS = [1, 2, 3, 42, 1234, 99991, 0xdeadbeef];
const mean = (xs: number[]) => xs.reduce((s, x) => s + x, 0) / xs.length;
const sameSet = (a: number[], b: number[]) => a.length === b.length && a.every((x) => b.includes(x));

describe('composer: lydian chords across keys', () => {
  it('the lydian scale comes from tonal: C lydian is C D E F# G A B', () => {
    expect(lydianScale(0)).toEqual([0, 2, 4, 6, 7, 9, 11]);
    expect(lydianScale(6)).toEqual([6, 8, 10, 0, 1, 3, 5]);
  });

  it('every pad, bass and melody note belongs to its chord’s lydian scale', () => {
    for (const seed of SEEDS)
      for (const hour of [6, 8, 11, 14, 18.5, 23]) {
        const { chords, events } = compose(seed, hour, 60);
        for (const e of events) expect(chords[e.chord].scale).toContain(e.midi % 12);
        for (const c of chords) for (const pc of c.pitchClasses) expect(lydianScale(c.root)).toContain(pc);
      }
  });

  it('consecutive chords come from different lydian scales; 30 s spans at least three', () => {
    for (const seed of SEEDS)
      for (const hour of [8, 18.5]) {
        const { chords } = compose(seed, hour, 30);
        for (let i = 1; i < chords.length; i++)
          expect(sameSet(chords[i].scale, chords[i - 1].scale)).toBe(false);
        const scales = new Set(chords.map((c) => c.root));
        expect(scales.size).toBeGreaterThanOrEqual(3);
        // Not one key: the chords' pitch classes together do not fit any single lydian scale.
        const all = new Set(chords.flatMap((c) => c.pitchClasses));
        const fits = [...Array(12).keys()].filter((r) => [...all].every((pc) => lydianScale(r).includes(pc)));
        expect(fits).toEqual([]);
      }
  });

  it('is deterministic per seed and differs between seeds', () => {
    const a = compose(7, 8, 30).events;
    expect(compose(7, 8, 30).events).toEqual(a);
    const key = (seed: number) =>
      compose(seed, 8, 30)
        .events.map((e) => `${e.midi}@${e.time.toFixed(2)}`)
        .join(' ');
    const keys = new Set(SEEDS.map(key));
    expect(keys.size).toBe(SEEDS.length);
  });

  it('never loops exactly: 300 chords’ roots have no period below 150', () => {
    for (const seed of SEEDS) {
      const c = new Composer(seed, 11);
      const roots = Array.from({ length: 300 }, () => c.next().chord.root);
      for (let p = 1; p < 150; p++)
        expect(roots.every((r, i) => i + p >= roots.length || roots[i + p] === r)).toBe(false);
    }
  });

  it('the mood follows the time of day: dusk is slower, lower and sparser than morning', () => {
    expect(daylight(8)).toBeGreaterThan(0.9);
    expect(daylight(18.5)).toBeLessThan(0.3);
    // The four levels' hours give four distinct moods.
    const d = [8, 11, 14, 18.5].map(daylight);
    expect(new Set(d.map((x) => x.toFixed(2))).size).toBe(4);
    expect(moodFor(18.5).chordSeconds).toBeGreaterThan(moodFor(8).chordSeconds);
    for (const seed of SEEDS) {
      const morning = compose(seed, 8, 120);
      const dusk = compose(seed, 18.5, 120);
      const pitch = (s: typeof morning, voice: string) =>
        mean(s.events.filter((e) => e.voice === voice).map((e) => e.midi));
      // Margins: the mood shifts the pad centre by 10 and the melody by 9 semitones.
      expect(pitch(morning, 'pad') - pitch(dusk, 'pad')).toBeGreaterThan(5);
      expect(pitch(morning, 'melody') - pitch(dusk, 'melody')).toBeGreaterThan(5);
      expect(morning.chords.length).toBeGreaterThan(dusk.chords.length);
      const melodyCount = (s: typeof morning) => s.events.filter((e) => e.voice === 'melody').length;
      expect(melodyCount(morning)).toBeGreaterThan(melodyCount(dusk));
    }
  });

  it('the pads’ colour drifts within 0.7..1.4 and is not constant', () => {
    const { chords } = compose(3, 11, 120);
    for (const c of chords) {
      expect(c.colour).toBeGreaterThanOrEqual(0.7);
      expect(c.colour).toBeLessThanOrEqual(1.4);
    }
    expect(new Set(chords.map((c) => c.colour.toFixed(3))).size).toBeGreaterThan(chords.length / 2);
  });

  it('setTimeOfDay changes the chords still to come', () => {
    const c = new Composer(5, 8);
    const first = c.next().chord.duration;
    c.setTimeOfDay(18.5);
    const later = Array.from({ length: 6 }, () => c.next().chord.duration);
    // At 8 h a chord lasts 5.2 s × (0.9..1.12) ≤ 5.8 s; at 18.5 h 8.1 s × (0.9..1.12) ≥ 7.3 s.
    expect(first).toBeLessThan(6);
    for (const d of later) expect(d).toBeGreaterThan(7);
  });
});
