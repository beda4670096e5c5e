import './toneSetup';
import { Meter, getContext, getTransport, setContext, start } from 'tone';
import { Composer } from './composer';
import { MusicGraph } from './musicGraph';
import { moodFor } from './mood';
import { freshSeed } from './seed';

export interface AmbientMusicOptions {
  /** Default: a fresh seed, so every play is new music. */
  seed?: number;
  timeOfDay?: number;
  /** settings.musicVolume, 0..1 (default 0.5). */
  volume?: number;
  /** The page's AudioContext to play on (shared with the effects); default: Tone's own. */
  context?: AudioContext;
}

/**
 * The live soundtrack. Tone's Transport schedules one chord at a time: when a chord begins, the
 * composer writes the next one and its notes are queued on the audio clock, so the music is
 * composed as it plays and never loops. `start()` must run inside a user gesture (autoplay policy).
 */
export class AmbientMusic {
  private readonly composer: Composer;
  private graph: MusicGraph | undefined;
  private timeOfDay: number;
  private volume: number;
  private scheduled = -1;
  private meter: Meter | undefined;
  /** Chords composed and queued so far. */
  chords = 0;

  constructor(options: AmbientMusicOptions = {}) {
    this.timeOfDay = options.timeOfDay ?? 10;
    this.volume = options.volume ?? 0.5;
    this.composer = new Composer(options.seed ?? freshSeed(), this.timeOfDay);
    // Tone's index makes a default context on import: it is closed here, and the shared one used.
    if (options.context) setContext(options.context, true);
  }

  get started(): boolean {
    return this.graph !== undefined;
  }

  async start(): Promise<void> {
    if (this.graph) return;
    await start();
    this.graph = new MusicGraph(moodFor(this.timeOfDay), this.volume);
    this.meter = new Meter({ normalRange: true, smoothing: 0.9 });
    this.graph.volume.connect(this.meter);
    const transport = getTransport();
    transport.start();
    this.queueChord(transport.seconds + 0.1);
  }

  /** A chord's notes on the audio clock at `time`, and the call that writes the next one when it begins. */
  private queueChord(transportSeconds: number): void {
    const transport = getTransport();
    this.scheduled = transport.scheduleOnce((time) => {
      const graph = this.graph;
      if (!graph) return;
      const { chord, events } = this.composer.next();
      this.chords++;
      graph.beginChord(chord, this.composer.currentMood, time);
      for (const event of events) graph.play(event, time + (event.time - chord.time));
      this.queueChord(transportSeconds + chord.duration);
    }, transportSeconds);
  }

  setVolume(volume: number): void {
    this.volume = Math.min(1, Math.max(0, volume));
    this.graph?.setVolume(this.volume);
  }

  /** The mood of the level's hour: the next chords change, and the filter and reverb ease over 4 s. */
  setMood(timeOfDay: number): void {
    this.timeOfDay = timeOfDay;
    this.composer.setTimeOfDay(timeOfDay);
    this.graph?.setMood(moodFor(timeOfDay));
  }

  /** Audio clock time (tests). */
  get now(): number {
    return getContext().currentTime;
  }

  /** The output's smoothed level after the volume, 0..1 (tests, a debug meter). */
  level(): number {
    const value: number | number[] = this.meter?.getValue() ?? 0;
    return Array.isArray(value) ? Math.max(...value) : value;
  }

  dispose(): void {
    const transport = getTransport();
    if (this.scheduled >= 0) transport.clear(this.scheduled);
    transport.stop();
    this.meter?.dispose();
    this.graph?.dispose();
    this.graph = undefined;
  }
}
