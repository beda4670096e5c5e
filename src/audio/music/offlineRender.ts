import './toneSetup';
import { Offline } from 'tone';
import { compose } from './composer';
import { MusicGraph } from './musicGraph';
import { moodFor } from './mood';

export interface MusicRenderOptions {
  seed: number;
  timeOfDay: number;
  seconds: number;
  /** Default 22 050 Hz: enough for the chroma up to 5 kHz, and quick. */
  sampleRate?: number;
  /** Default 1 (the left channel is returned either way). */
  channels?: number;
}

export interface MusicRender {
  sampleRate: number;
  /** The first channel. */
  samples: Float32Array;
  /** Wall time of the render, ms. */
  renderMs: number;
}

/**
 * Renders `seconds` of the soundtrack into an OfflineAudioContext (Tone.Offline): the same
 * score and the same instruments as in play, faster than real time and without a speaker.
 */
export async function renderMusic(options: MusicRenderOptions): Promise<MusicRender> {
  const sampleRate = options.sampleRate ?? 22050;
  const started = performance.now();
  const buffer = await Offline(
    () => {
      const mood = moodFor(options.timeOfDay);
      const graph = new MusicGraph(mood);
      const { chords, events } = compose(options.seed, options.timeOfDay, options.seconds);
      for (const chord of chords) graph.beginChord(chord, mood, chord.time);
      for (const event of events) graph.play(event, event.time);
    },
    options.seconds,
    options.channels ?? 1,
    sampleRate,
  );
  const samples = buffer.getChannelData(0).slice();
  return { sampleRate, samples, renderMs: performance.now() - started };
}

/** The same render with the samples as base64 of little-endian float32 (for the browser test's `evaluate`). */
export async function renderMusicBase64(
  options: MusicRenderOptions,
): Promise<{ sampleRate: number; base64: string; renderMs: number }> {
  const { sampleRate, samples, renderMs } = await renderMusic(options);
  const bytes = new Uint8Array(samples.buffer, samples.byteOffset, samples.byteLength);
  let binary = '';
  for (let i = 0; i < bytes.length; i += 0x8000)
    binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return { sampleRate, base64: btoa(binary), renderMs };
}
