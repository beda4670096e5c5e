import './toneSetup';
import {
  Convolver,
  FeedbackDelay,
  Filter,
  Gain,
  Limiter,
  PolySynth,
  Synth,
  ToneAudioBuffer,
  getContext,
} from 'tone';
import { noteName, type ChordInfo, type MusicEvent } from './composer';
import type { Mood } from './mood';
import { SeededRandom } from '../../core/random';

/** Overall level before the volume setting: 30 s peak near −6 dBFS, RMS near −18 dBFS (see tests/browser/audio.test.ts). */
const MASTER_GAIN = 3;

/**
 * The instruments and effects the score plays on, built with Tone.js on its current context
 * (the page's, or an OfflineAudioContext inside `Tone.Offline`): soft triangle pads with a slow
 * attack through a low-pass filter, a sine bass, a bell-like sine melody through a feedback
 * delay; everything into a convolution reverb whose impulse is generated here (decaying noise:
 * no file, no worklet), then a limiter and the volume.
 */
export class MusicGraph {
  private readonly pad: PolySynth;
  private readonly bass: Synth;
  private readonly melody: PolySynth;
  private readonly padFilter: Filter;
  private readonly delay: FeedbackDelay;
  private readonly reverb: Convolver;
  private readonly dry: Gain;
  private readonly wet: Gain;
  private readonly limiter: Limiter;
  /** The volume setting (0..1, applied as its square: a perceptual fader). */
  readonly volume: Gain;

  constructor(mood: Mood, volume = 1) {
    this.volume = new Gain(volume * volume).toDestination();
    this.limiter = new Limiter(-3).connect(this.volume);
    const master = new Gain(MASTER_GAIN).connect(this.limiter);
    this.dry = new Gain(1 - mood.reverbWet).connect(master);
    this.wet = new Gain(mood.reverbWet * 1.6).connect(master);
    this.reverb = new Convolver(reverbImpulse(3.6, getContext().sampleRate)).connect(this.wet);
    const bus = new Gain(1).fan(this.dry, this.reverb);

    this.padFilter = new Filter({
      frequency: mood.padCutoffHz,
      type: 'lowpass',
      rolloff: -12,
      Q: 0.5,
    }).connect(bus);
    this.pad = new PolySynth({
      maxPolyphony: 24,
      voice: Synth,
      options: {
        oscillator: { type: 'fattriangle', count: 2, spread: 14 },
        envelope: { attack: 2.4, decay: 1.5, sustain: 0.75, release: 3.5, attackCurve: 'sine' },
        volume: -17,
      },
    }).connect(this.padFilter);
    this.bass = new Synth({
      oscillator: { type: 'sine' },
      envelope: { attack: 1.6, decay: 1, sustain: 0.8, release: 3 },
      volume: -17,
    }).connect(bus);
    this.delay = new FeedbackDelay({ delayTime: 0.45, feedback: 0.35, wet: 0.35 }).connect(bus);
    this.melody = new PolySynth({
      maxPolyphony: 8,
      voice: Synth,
      options: {
        oscillator: { type: 'sine' },
        envelope: { attack: 0.04, decay: 1.4, sustain: 0.15, release: 2.2 },
        volume: -15,
      },
    }).connect(this.delay);
  }

  /** Plays one event of the score at `time` (seconds on the graph's context clock). */
  play(event: MusicEvent, time: number): void {
    const note = noteName(event.midi);
    if (event.voice === 'pad') this.pad.triggerAttackRelease(note, event.duration, time, event.velocity);
    else if (event.voice === 'melody')
      this.melody.triggerAttackRelease(note, event.duration, time, event.velocity);
    else this.bass.triggerAttackRelease(note, event.duration, time, event.velocity);
  }

  /** A chord begins at `time`: the pad filter glides to its colour over the chord (the texture evolves). */
  beginChord(chord: ChordInfo, mood: Mood, time: number): void {
    this.padFilter.frequency.linearRampTo(mood.padCutoffHz * chord.colour, chord.duration, time);
  }

  /** Eases the filter and the reverb toward a new mood over `seconds`. */
  setMood(mood: Mood, seconds = 4): void {
    this.padFilter.frequency.rampTo(mood.padCutoffHz, seconds);
    this.dry.gain.rampTo(1 - mood.reverbWet, seconds);
    this.wet.gain.rampTo(mood.reverbWet * 1.6, seconds);
  }

  setVolume(volume: number, seconds = 0.2): void {
    const v = Math.min(1, Math.max(0, volume));
    this.volume.gain.rampTo(v * v, seconds);
  }

  dispose(): void {
    for (const node of [
      this.pad,
      this.bass,
      this.melody,
      this.padFilter,
      this.delay,
      this.reverb,
      this.dry,
      this.wet,
      this.limiter,
      this.volume,
    ])
      node.dispose();
  }
}

/** A stereo reverb impulse: noise under an exponential decay (−60 dB at `seconds`), darker as it fades (the same at any sample rate). */
function reverbImpulse(seconds: number, sampleRate: number): ToneAudioBuffer {
  const random = new SeededRandom(0x5eed);
  const n = Math.floor(seconds * sampleRate);
  const channels = [new Float32Array(n), new Float32Array(n)];
  const decay = Math.log(1000) / seconds;
  for (const data of channels) {
    let low = 0;
    for (let i = 0; i < n; i++) {
      const t = i / sampleRate;
      // A one-pole low-pass closing from 7 kHz to 1.2 kHz over the tail: high frequencies die first.
      const cutoff = 7000 * (1200 / 7000) ** (t / seconds);
      const smooth = Math.exp((-2 * Math.PI * cutoff) / sampleRate);
      low = smooth * low + (1 - smooth) * (random.next() * 2 - 1);
      data[i] = low * Math.exp(-decay * t) * (t < 0.01 ? t / 0.01 : 1);
    }
  }
  return ToneAudioBuffer.fromArray(channels);
}
