import { Interval, Note, Scale } from 'tonal';
import { moodFor, type Mood } from './mood';
import { SeededRandom } from '../../core/random';

/**
 * The soundtrack's composition, no Web Audio: a seeded random walk of lydian chords whose roots
 * move by whole tones, thirds and tritones, so consecutive chords come from different lydian
 * scales (the seed paper's "lydian chords that are not within one single key"). Each chord is a
 * slow pad voicing (voice-led from the last), a bass root and a few melody notes drawn from the
 * chord's own lydian scale. The walk is not periodic: the same seed gives the same music, and
 * a fresh seed per play gives new music; there is no loop to repeat.
 */

export type Voice = 'pad' | 'bass' | 'melody';

export interface MusicEvent {
  /** Start, s from the beginning of the music. */
  time: number;
  duration: number;
  midi: number;
  /** 0..1 */
  velocity: number;
  voice: Voice;
  /** Index of the chord it belongs to. */
  chord: number;
}

export interface ChordInfo {
  index: number;
  time: number;
  duration: number;
  /** Pitch class of the root, 0 = C. */
  root: number;
  /** The chord's name, e.g. "Gbmaj7#11". */
  name: string;
  /** The root's lydian scale as pitch classes, ascending from the root. */
  scale: number[];
  /** The pitch classes of the pad voicing and the bass. */
  pitchClasses: number[];
  /** The pad filter's opening for this chord, as a factor on the mood's cutoff (0.7..1.4): the colour drifts. */
  colour: number;
}

export interface Segment {
  chord: ChordInfo;
  events: MusicEvent[];
}

/** The lydian scale's intervals in semitones (1 2 3 #4 5 6 7), from tonal. */
export const LYDIAN_STEPS: readonly number[] = Scale.get('C lydian').intervals.map(
  (i) => Interval.semitones(i) ?? 0,
);

/** The pitch classes of the lydian scale on `root`. */
export function lydianScale(root: number): number[] {
  return LYDIAN_STEPS.map((s) => (root + s) % 12);
}

/**
 * Root motions (semitones): whole tones, major and minor thirds, the tritone. Each one changes
 * the lydian scale (a fourth or fifth would share six of its seven notes).
 */
const ROOT_MOTIONS = [2, -2, 4, -4, 3, -3, 6] as const;

/** Pad voicings above the root, in semitones: 3 7 9 #11 and its relatives (lydian colours). */
const PAD_SHAPES: readonly (readonly number[])[] = [
  [4, 11, 14, 18],
  [7, 11, 14, 18],
  [4, 7, 11, 14],
  [2, 7, 11, 18],
  [4, 9, 14, 18],
  [7, 14, 16, 23],
];

const NAMES = ['C', 'Db', 'D', 'Eb', 'E', 'F', 'F#', 'G', 'Ab', 'A', 'Bb', 'B'];

export class Composer {
  private readonly random: SeededRandom;
  private mood: Mood;
  private root: number;
  private previousRoot = -1;
  private padMean: number;
  private melodyNote: number;
  private index = 0;
  private colour = 1;
  /** Where the next chord starts, s. */
  time = 0;

  constructor(seed: number, timeOfDay: number) {
    this.random = new SeededRandom(seed);
    this.mood = moodFor(timeOfDay);
    this.root = this.random.int(0, 12);
    this.padMean = this.mood.padCentre;
    this.melodyNote = this.mood.melodyCentre;
  }

  /** The mood for the chords not yet composed. */
  setTimeOfDay(timeOfDay: number): void {
    this.mood = moodFor(timeOfDay);
  }

  get currentMood(): Mood {
    return this.mood;
  }

  /** Composes the next chord and its notes. */
  next(): Segment {
    const mood = this.mood;
    const r = this.random;
    if (this.index > 0) this.moveRoot();
    const start = this.time;
    // A little rubato: no two chords last exactly as long.
    const duration = mood.chordSeconds * r.range(0.9, 1.12);
    const scale = lydianScale(this.root);
    const events: MusicEvent[] = [];

    const pad = this.voicePad();
    pad.forEach((midi, k) =>
      events.push({
        time: start + k * r.range(0.05, 0.35),
        duration: duration + 0.3,
        midi,
        velocity: r.range(0.45, 0.6),
        voice: 'pad',
        chord: this.index,
      }),
    );
    const bass = mood.bassLow + ((this.root - (mood.bassLow % 12) + 12) % 12);
    events.push({ time: start, duration, midi: bass, velocity: 0.55, voice: 'bass', chord: this.index });

    const count = Math.round(mood.melodyNotesPerChord * r.range(0.5, 1.5));
    const times = Array.from({ length: count }, () => start + r.range(0.6, Math.max(0.8, duration - 0.6)));
    for (const time of times.sort((a, b) => a - b)) {
      this.melodyNote = this.stepMelody(scale);
      events.push({
        time,
        duration: r.range(0.8, 2.4),
        midi: this.melodyNote,
        velocity: r.range(0.3, 0.55),
        voice: 'melody',
        chord: this.index,
      });
    }

    const pitchClasses = [...new Set([bass, ...pad].map((m) => m % 12))].sort((a, b) => a - b);
    const chord: ChordInfo = {
      index: this.index,
      time: start,
      duration,
      root: this.root,
      name: `${NAMES[this.root]}maj7#11`,
      scale,
      pitchClasses,
      colour: this.driftColour(),
    };
    this.index++;
    this.time = start + duration;
    return { chord, events };
  }

  /** A slow random walk of the pads' brightness, within 0.7..1.4. */
  private driftColour(): number {
    this.colour = Math.min(1.4, Math.max(0.7, this.colour * this.random.range(0.85, 1.18)));
    return this.colour;
  }

  /** A new root, never the last one nor the one before (so the walk keeps travelling). */
  private moveRoot(): void {
    const up = this.mood.upward;
    const motion = this.random.weighted(
      ROOT_MOTIONS.filter((m) => (this.root + m + 12) % 12 !== this.previousRoot),
      (m) => (m === 6 ? 0.6 : m > 0 ? up : 1 - up) * (Math.abs(m) === 2 ? 1.3 : 1),
    );
    this.previousRoot = this.root;
    this.root = (this.root + motion + 12) % 12;
  }

  /** The pad shape on the new root, shifted by octaves to lie nearest the last voicing and the mood's centre. */
  private voicePad(): number[] {
    const target = 0.5 * this.padMean + 0.5 * this.mood.padCentre;
    const options = PAD_SHAPES.map((shape) => {
      const base = this.mood.padCentre - 12 + this.root - ((this.mood.padCentre - 12) % 12);
      const mean = (notes: number[]) => notes.reduce((s, n) => s + n, 0) / notes.length;
      let notes = shape.map((s) => base + s);
      while (mean(notes) < target - 6) notes = notes.map((n) => n + 12);
      while (mean(notes) > target + 6) notes = notes.map((n) => n - 12);
      return { notes, distance: Math.abs(mean(notes) - target) };
    }).sort((a, b) => a.distance - b.distance);
    const chosen = this.random.pick(options.slice(0, 3)).notes;
    this.padMean = chosen.reduce((s, n) => s + n, 0) / chosen.length;
    return chosen;
  }

  /** A step of 0–2 scale degrees from the last melody note, kept within the mood's range. */
  private stepMelody(scale: number[]): number {
    const { melodyCentre, melodySpan } = this.mood;
    const inScale = (m: number) => scale.includes(m % 12);
    let note = this.melodyNote;
    while (!inScale(note)) note++;
    // Outside the range it steps back in; inside, it leans gently toward the centre.
    const pull = note > melodyCentre + melodySpan ? -1 : note < melodyCentre - melodySpan ? 1 : 0;
    const lean = note > melodyCentre ? [-2, -1, -1, 0, 1, 2] : [-2, -1, 0, 1, 1, 2];
    const steps = pull !== 0 ? pull * this.random.int(1, 3) : this.random.pick(lean);
    const dir = Math.sign(steps);
    for (let k = 0; k < Math.abs(steps); k++) {
      note += dir;
      while (!inScale(note)) note += dir;
    }
    return note;
  }
}

/** The whole score for `seconds`: every chord and event from a seed and a time of day. */
export function compose(
  seed: number,
  timeOfDay: number,
  seconds: number,
): { chords: ChordInfo[]; events: MusicEvent[] } {
  const composer = new Composer(seed, timeOfDay);
  const chords: ChordInfo[] = [];
  const events: MusicEvent[] = [];
  while (composer.time < seconds) {
    const segment = composer.next();
    chords.push(segment.chord);
    events.push(...segment.events.filter((e) => e.time < seconds));
  }
  return { chords, events };
}

/** A MIDI note's name for Tone ("F#4"), from tonal. */
export function noteName(midi: number): string {
  return Note.fromMidiSharps(midi);
}
