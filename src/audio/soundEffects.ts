import type { BallCue, RollingParams } from './ballSounds';
import { BallVoice } from './ballVoice';

/**
 * Small synthesized sounds through Web Audio: no files, no network. The
 * AudioContext is created on first use and resumed on the first key or click,
 * since browsers keep audio suspended until the player interacts. Event sounds
 * get a short echo; the ball's rolling, impacts and splashes come from
 * `BallVoice`. Everything passes one gain: the effects volume, applied live.
 */
export type SoundName =
  | 'material-wood'
  | 'material-rock'
  | 'material-paper'
  | 'material-rubber'
  | 'checkpoint'
  | 'life-lost'
  | 'extra-life'
  | 'game-over'
  | 'level-complete'
  | 'gate'
  | 'bridge'
  | 'dissolve'
  | 'menu';

interface Note {
  /** Start, seconds after the call. */
  at: number;
  frequency: number;
  duration: number;
  type: OscillatorType;
  gain?: number;
  /** Frequency at the end of the note, for slides. */
  slideTo?: number;
}

const SOUNDS: Record<SoundName, Note[]> = {
  // Each material has its own timbre so a switch is heard as well as seen.
  'material-wood': [
    { at: 0, frequency: 330, duration: 0.12, type: 'triangle' },
    { at: 0.08, frequency: 440, duration: 0.16, type: 'triangle' },
  ],
  'material-rock': [
    { at: 0, frequency: 110, duration: 0.25, type: 'square', gain: 0.12, slideTo: 70 },
    { at: 0.05, frequency: 82, duration: 0.3, type: 'sawtooth', gain: 0.08 },
  ],
  'material-paper': [
    { at: 0, frequency: 880, duration: 0.08, type: 'sine', slideTo: 1320 },
    { at: 0.07, frequency: 1320, duration: 0.12, type: 'sine', slideTo: 1760 },
  ],
  'material-rubber': [{ at: 0, frequency: 220, duration: 0.3, type: 'sine', slideTo: 660 }],
  // Checkpoint and goal rise through the lydian scale (its raised fourth is the soundtrack's colour).
  checkpoint: [
    { at: 0, frequency: 659, duration: 0.2, type: 'triangle' },
    { at: 0.09, frequency: 740, duration: 0.22, type: 'triangle' },
    { at: 0.18, frequency: 988, duration: 0.45, type: 'sine', gain: 0.18 },
  ],
  'life-lost': [
    { at: 0, frequency: 440, duration: 0.5, type: 'sawtooth', gain: 0.08, slideTo: 110 },
    { at: 0.05, frequency: 311, duration: 0.7, type: 'sine', gain: 0.12, slideTo: 78 },
  ],
  'extra-life': [
    { at: 0, frequency: 660, duration: 0.1, type: 'square', gain: 0.08 },
    { at: 0.1, frequency: 880, duration: 0.1, type: 'square', gain: 0.08 },
    { at: 0.2, frequency: 1100, duration: 0.2, type: 'square', gain: 0.08 },
  ],
  'game-over': [
    { at: 0, frequency: 392, duration: 0.3, type: 'triangle' },
    { at: 0.3, frequency: 330, duration: 0.3, type: 'triangle' },
    { at: 0.6, frequency: 262, duration: 0.6, type: 'triangle' },
  ],
  'level-complete': [
    { at: 0, frequency: 523, duration: 0.2, type: 'triangle' },
    { at: 0.12, frequency: 659, duration: 0.2, type: 'triangle' },
    { at: 0.24, frequency: 740, duration: 0.2, type: 'triangle' },
    { at: 0.36, frequency: 784, duration: 0.2, type: 'triangle' },
    { at: 0.48, frequency: 988, duration: 0.25, type: 'triangle' },
    { at: 0.6, frequency: 1175, duration: 1.2, type: 'sine', gain: 0.12 },
    { at: 0.6, frequency: 262, duration: 1.4, type: 'sine', gain: 0.12 },
    { at: 0.6, frequency: 392, duration: 1.4, type: 'sine', gain: 0.08 },
  ],
  gate: [
    { at: 0, frequency: 196, duration: 0.4, type: 'square', gain: 0.08, slideTo: 98 },
    { at: 0.1, frequency: 294, duration: 0.3, type: 'triangle' },
  ],
  bridge: [
    { at: 0, frequency: 90, duration: 0.5, type: 'sawtooth', gain: 0.12, slideTo: 40 },
    { at: 0.15, frequency: 70, duration: 0.4, type: 'square', gain: 0.08, slideTo: 35 },
  ],
  dissolve: [{ at: 0, frequency: 1200, duration: 0.9, type: 'sine', gain: 0.06, slideTo: 300 }],
  menu: [{ at: 0, frequency: 600, duration: 0.05, type: 'sine', gain: 0.05 }],
};

/** What reached the ball's sounds (tests): counts of one-shots and the loudest rolling asked for. */
export interface BallSoundStats {
  impacts: number;
  splashes: number;
  maxRollingGain: number;
  /** The loudest impact's level, 0..1. */
  maxImpactGain: number;
}

export class SoundEffects {
  private context: AudioContext | undefined;
  private master: GainNode | undefined;
  private echoIn: AudioNode | undefined;
  private ball: BallVoice | undefined;
  /** Every sound asked for, newest last: lets tests check that a change was audible. */
  readonly played: SoundName[] = [];
  readonly ballStats: BallSoundStats = { impacts: 0, splashes: 0, maxRollingGain: 0, maxImpactGain: 0 };
  private level = 0.6;
  muted = false;
  private readonly unlock = () => void this.audio()?.resume();

  /**
   * The page's one AudioContext, created and resumed now (call it inside a key or pointer
   * handler: the autoplay policy lets audio start only there). The music plays on it too.
   */
  unlockedContext(): AudioContext | undefined {
    const ctx = this.audio();
    void ctx?.resume();
    return ctx;
  }

  /** settings.sfxVolume, 0..1; applied at once to every sound, the rolling one included. */
  get volume(): number {
    return this.level;
  }

  set volume(volume: number) {
    this.level = Math.min(1, Math.max(0, volume));
    const ctx = this.context;
    if (ctx && this.master)
      this.master.gain.setTargetAtTime(this.muted ? 0 : this.level, ctx.currentTime, 0.02);
  }

  constructor() {
    window.addEventListener('keydown', this.unlock, { once: false });
    window.addEventListener('pointerdown', this.unlock, { once: false });
  }

  private audio(): AudioContext | undefined {
    if (!this.context && typeof AudioContext !== 'undefined') {
      const ctx = new AudioContext();
      this.context = ctx;
      this.master = ctx.createGain();
      this.master.gain.value = this.muted ? 0 : this.level;
      this.master.connect(ctx.destination);
      // A short, quiet echo gives the event sounds a little space (the soundtrack's reverb is bigger).
      const dry = ctx.createGain();
      const delay = ctx.createDelay(1);
      const feedback = ctx.createGain();
      const wet = ctx.createGain();
      delay.delayTime.value = 0.23;
      feedback.gain.value = 0.3;
      wet.gain.value = 0.25;
      dry.connect(this.master);
      dry.connect(delay).connect(feedback).connect(delay);
      delay.connect(wet).connect(this.master);
      this.echoIn = dry;
    }
    return this.context;
  }

  /** The ball's sounds for the ticks just run: the rolling level (held 0.25 s) and the impacts and splashes. */
  ballCues(rolling: RollingParams, cues: readonly BallCue[]): void {
    const stats = this.ballStats;
    stats.maxRollingGain = Math.max(stats.maxRollingGain, rolling.gain);
    for (const cue of cues) {
      if (cue.kind === 'impact') {
        stats.impacts++;
        stats.maxImpactGain = Math.max(stats.maxImpactGain, cue.gain);
      } else stats.splashes++;
    }
    // Not created here: the first key or click creates and resumes the context (autoplay policy).
    const ctx = this.context;
    if (!ctx || ctx.state !== 'running' || !this.master || this.muted || this.level <= 0) return;
    this.ball ??= new BallVoice(ctx, this.master);
    this.ball.roll(rolling);
    for (const cue of cues) this.ball.play(cue);
  }

  play(name: SoundName): void {
    this.played.push(name);
    if (this.played.length > 64) this.played.shift();
    const ctx = this.audio();
    const out = this.echoIn;
    if (!ctx || !out || this.muted || this.level <= 0) return;
    const start = ctx.currentTime + 0.01;
    for (const note of SOUNDS[name]) {
      const osc = ctx.createOscillator();
      const gain = ctx.createGain();
      osc.type = note.type;
      osc.frequency.setValueAtTime(note.frequency, start + note.at);
      if (note.slideTo) osc.frequency.linearRampToValueAtTime(note.slideTo, start + note.at + note.duration);
      const peak = note.gain ?? 0.15;
      gain.gain.setValueAtTime(0, start + note.at);
      gain.gain.linearRampToValueAtTime(peak, start + note.at + 0.01);
      gain.gain.exponentialRampToValueAtTime(0.0001, start + note.at + note.duration);
      osc.connect(gain).connect(out);
      osc.start(start + note.at);
      osc.stop(start + note.at + note.duration + 0.02);
    }
  }

  dispose(): void {
    window.removeEventListener('keydown', this.unlock);
    window.removeEventListener('pointerdown', this.unlock);
    void this.context?.close();
  }
}
