import { AmbientMusic } from './ambientMusic';

export interface MusicDirectorOptions {
  /** settings.musicVolume, 0..1 (default 0.5). */
  volume?: number;
  /** The hour whose mood plays before a level sets one (default 8: the first level's morning). */
  timeOfDay?: number;
  /** False: never start (the `?test` page, unless `?music`, keeps the CPU for the tests). */
  enabled?: boolean;
  seed?: number;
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
 * suspended until then), starts the music inside that gesture, and keeps the volume and the mood
 * to apply whenever it is running.
 */
export class MusicDirector {
  private music: AmbientMusic | undefined;
  private volume: number;
  private timeOfDay: number;
  private readonly enabled: boolean;
  private readonly seed: number | undefined;
  private readonly unlock = () => this.start();

  constructor(options: MusicDirectorOptions = {}) {
    this.volume = options.volume ?? 0.5;
    this.timeOfDay = options.timeOfDay ?? 8;
    this.enabled = options.enabled ?? true;
    this.seed = options.seed;
    if (this.enabled && typeof window !== 'undefined') {
      window.addEventListener('keydown', this.unlock);
      window.addEventListener('pointerdown', this.unlock);
    }
  }

  /** Starts the music (call from a user gesture); later calls do nothing. */
  start(): void {
    if (!this.enabled || this.music) return;
    this.removeListeners();
    this.music = new AmbientMusic({ seed: this.seed, timeOfDay: this.timeOfDay, volume: this.volume });
    this.music.start().catch((error: unknown) => {
      console.warn(`The music could not start: ${(error as Error)?.message ?? String(error)}`);
    });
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
    this.removeListeners();
    this.music?.dispose();
    this.music = undefined;
  }
}
