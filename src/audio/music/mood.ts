/**
 * The music's mood from the level's time of day (0–24 h). One number, the daylight, drives
 * everything: morning and noon are bright (higher register, quicker chords, more melody, an
 * open filter), dusk and night are dark (lower, slower, sparser, more reverb).
 */
export interface Mood {
  /** 0 (night) … 1 (late morning). */
  daylight: number;
  /** How long each chord lasts, s. */
  chordSeconds: number;
  /** The MIDI note the pad voicings centre on. */
  padCentre: number;
  /** Lowest MIDI note of the bass's root octave. */
  bassLow: number;
  /** The MIDI note the melody centres on, and its half-range. */
  melodyCentre: number;
  melodySpan: number;
  /** Mean number of melody notes per chord. */
  melodyNotesPerChord: number;
  /** Low-pass cutoff of the pads, Hz. */
  padCutoffHz: number;
  /** Reverb send, 0..1. */
  reverbWet: number;
  /** Weight of upward root motion (bright) against downward (dark), 0..1. */
  upward: number;
}

const lerp = (a: number, b: number, t: number) => a + (b - a) * t;

/** Daylight: 1 at 10 h, falling to 0 ten hours either side (8 h → 0.95, 14 h → 0.81, 18.5 h → 0.23). */
export function daylight(timeOfDay: number): number {
  const h = ((timeOfDay % 24) + 24) % 24;
  const fromPeak = Math.abs(h - 10);
  return fromPeak >= 10 ? 0 : Math.cos((fromPeak / 10) * (Math.PI / 2));
}

export function moodFor(timeOfDay: number): Mood {
  const d = daylight(timeOfDay);
  return {
    daylight: d,
    chordSeconds: lerp(9, 5, d),
    padCentre: Math.round(lerp(50, 65, d)),
    bassLow: Math.round(lerp(33, 40, d)),
    melodyCentre: Math.round(lerp(65, 81, d)),
    melodySpan: 5,
    melodyNotesPerChord: lerp(1.2, 3.5, d),
    padCutoffHz: lerp(900, 3200, d),
    reverbWet: lerp(0.55, 0.35, d),
    upward: lerp(0.3, 0.7, d),
  };
}
