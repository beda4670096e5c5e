import type { AmbientMusic } from './ambientMusic';

export interface MusicDirectorOptions {
  /** settings.musicVolume, 0..1 (default 0.5). */
  volume?: number;
  /** The hour whose mood plays before a level sets one (default 8: the first level's morning). */
  timeOfDay?: number;
  /** False: never start (the `?test` page, unless `?music`, keeps the CPU for the tests). */
  enabled?: boolean;
  seed?: number;
  /**
   * Gives the page's AudioContext, created and resumed inside the gesture (SoundEffects owns it),
   * so the music shares it; without one, Tone makes its own.
   */
  audioContext?: () => AudioContext | undefined;
}

export interface MusicState {
  enabled: boolean;
  started: boolean;
  volume: number;
  timeOfDay: number;
  /** Chords composed and queued since the start. */
  chords: number;
  /** The output level after the volume (a smoothed meter), 0..1. */
  level: number;
}

/**
 * Owns the soundtrack for the app: waits for the first key or pointer press (browsers keep audio
 * suspended until then), resumes the audio context inside that gesture, then loads Tone.js and
 * the composer (a separate chunk, so the first page load does not carry them) and starts the
 * music. It keeps the volume and the mood to apply whenever the music is running.
 */
export class MusicDirector {
  private music: AmbientMusic | undefined;
  private loading: Promise<void> | undefined;
  private volume: number;
  private timeOfDay: number;
  private readonly enabled: boolean;
  private readonly seed: number | undefined;
  private readonly audioContext: (() => AudioContext | undefined) | undefined;
  private disposed = false;
  private readonly unlock = () => void this.start();

  constructor(options: MusicDirectorOptions = {}) {
    this.volume = options.volume ?? 0.5;
    this.timeOfDay = options.timeOfDay ?? 8;
    this.enabled = options.enabled ?? true;
    this.seed = options.seed;
    this.audioContext = options.audioContext;
    if (this.enabled && typeof window !== 'undefined') {
      window.addEventListener('keydown', this.unlock);
      window.addEventListener('pointerdown', this.unlock);
    }
  }

  /** Starts the music (call from a user gesture); later calls return the same promise. */
  start(): Promise<void> {
    if (!this.enabled) return Promise.resolve();
    if (this.loading) return this.loading;
    this.removeListeners();
    // Inside the gesture: the context is resumed before anything asynchronous happens.
    const context = this.audioContext?.();
    this.loading = import('./ambientMusic')
      .then(async ({ AmbientMusic }) => {
        if (this.disposed) return;
        const music = new AmbientMusic({
          seed: this.seed,
          timeOfDay: this.timeOfDay,
          volume: this.volume,
          context,
        });
        this.music = music;
        await music.start();
      })
      .catch((error: unknown) => {
        console.warn(`The music could not start: ${(error as Error)?.message ?? String(error)}`);
      });
    return this.loading;
  }

  /** settings.musicVolume, applied at once (a 0.2 s ramp). */
  setVolume(volume: number): void {
    this.volume = Math.min(1, Math.max(0, volume));
    this.music?.setVolume(this.volume);
  }

  /** The level's time of day (0–24 h): morning bright and high, dusk dark, slow and low. */
  setMood(timeOfDay: number): void {
    this.timeOfDay = timeOfDay;
    this.music?.setMood(timeOfDay);
  }

  state(): MusicState {
    return {
      enabled: this.enabled,
      started: this.music?.started ?? false,
      volume: this.volume,
      timeOfDay: this.timeOfDay,
      chords: this.music?.chords ?? 0,
      level: this.music?.level() ?? 0,
    };
  }

  private removeListeners(): void {
    if (typeof window === 'undefined') return;
    window.removeEventListener('keydown', this.unlock);
    window.removeEventListener('pointerdown', this.unlock);
  }

  dispose(): void {
    this.disposed = true;
    this.removeListeners();
    this.music?.dispose();
    this.music = undefined;
  }
}
