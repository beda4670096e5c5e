/**
 * Small synthesized sounds through Web Audio: no files, no network. The
 * AudioContext is created on first use and resumed on the first key or click,
 * since browsers keep audio suspended until the player interacts.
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
  checkpoint: [
    { at: 0, frequency: 523, duration: 0.15, type: 'triangle' },
    { at: 0.12, frequency: 784, duration: 0.25, type: 'triangle' },
  ],
  'life-lost': [{ at: 0, frequency: 440, duration: 0.5, type: 'sawtooth', gain: 0.1, slideTo: 110 }],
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
    { at: 0, frequency: 523, duration: 0.15, type: 'triangle' },
    { at: 0.15, frequency: 659, duration: 0.15, type: 'triangle' },
    { at: 0.3, frequency: 784, duration: 0.15, type: 'triangle' },
    { at: 0.45, frequency: 1047, duration: 0.4, type: 'triangle' },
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

export class SoundEffects {
  private context: AudioContext | undefined;
  /** Every sound asked for, newest last: lets tests check that a change was audible. */
  readonly played: SoundName[] = [];
  volume = 0.6;
  muted = false;
  private readonly unlock = () => void this.audio()?.resume();

  constructor() {
    window.addEventListener('keydown', this.unlock, { once: false });
    window.addEventListener('pointerdown', this.unlock, { once: false });
  }

  private audio(): AudioContext | undefined {
    if (!this.context && typeof AudioContext !== 'undefined') this.context = new AudioContext();
    return this.context;
  }

  play(name: SoundName): void {
    this.played.push(name);
    if (this.played.length > 64) this.played.shift();
    const ctx = this.audio();
    if (!ctx || this.muted || this.volume <= 0) return;
    const start = ctx.currentTime + 0.01;
    for (const note of SOUNDS[name]) {
      const osc = ctx.createOscillator();
      const gain = ctx.createGain();
      osc.type = note.type;
      osc.frequency.setValueAtTime(note.frequency, start + note.at);
      if (note.slideTo) osc.frequency.linearRampToValueAtTime(note.slideTo, start + note.at + note.duration);
      const peak = (note.gain ?? 0.15) * this.volume;
      gain.gain.setValueAtTime(0, start + note.at);
      gain.gain.linearRampToValueAtTime(peak, start + note.at + 0.01);
      gain.gain.exponentialRampToValueAtTime(0.0001, start + note.at + note.duration);
      osc.connect(gain).connect(ctx.destination);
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
