import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { launchChromium } from '../../testing/chromium';
import { LIGHT_LOOK, openTestPage, stepWith } from './gameHelpers';
import {
  activePitchClasses,
  chromaDistance,
  chromagram,
  decodeFloat32,
  lydian,
  lydianFits,
  peak,
  rms,
  type ChromaFrame,
} from './audioAnalysis';
import { compose } from '../../src/audio/music/composer';

const SECONDS = 30;
/** 16 kHz: the chroma needs up to 3 kHz, and the render's cost grows with the rate. */
const RATE = 16000;
/** A pitch class is "sounding" in a window when it has at least this fraction of the strongest one's power. */
const ACTIVE = 0.05; // −13 dB

interface Render {
  samples: Float32Array;
  frames: ChromaFrame[];
  renderMs: number;
}

async function render(page: Page, seed: number, timeOfDay: number, seconds = SECONDS): Promise<Render> {
  const out = await page.evaluate((o) => window.eoe!.renderMusic(o), {
    seed,
    timeOfDay,
    seconds,
    sampleRate: RATE,
  });
  const samples = decodeFloat32(out.base64);
  return { samples, frames: chromagram(samples, RATE), renderMs: out.renderMs };
}

// One page for the whole file (each boot costs seconds of SwiftShader): the offline renders run
// first, before any key press starts the live music.
let browser: Browser;
let page: Page;
let errors: string[];

beforeAll(async () => {
  browser = await launchChromium();
  ({ page, errors } = await openTestPage(browser, 'test&water=analytic&music', LIGHT_LOOK));
});
afterAll(async () => {
  await browser?.close();
});

describe('music: 30 s rendered in an OfflineAudioContext (headless Chromium)', () => {
  let a: Render;
  let b: Render;
  let dusk: Render;

  beforeAll(async () => {
    a = await render(page, 1, 8);
    b = await render(page, 2, 8);
    // The mood comparison needs no more than 15 s.
    dusk = await render(page, 1, 18.5, 15);
    const ms = [a, b, dusk].map((r) => r.renderMs.toFixed(0)).join(', ');
    console.log(`rendered 30 s, 30 s and 15 s at ${RATE} Hz in ${ms} ms`);
  });

  it('is not silent and does not clip', () => {
    for (const r of [a, b]) {
      expect(r.samples.length).toBe(SECONDS * RATE);
      const total = rms(r.samples);
      const loudest = peak(r.samples);
      // Quietest 5-s stretch (after the first pad's 2.4 s attack): the music never drops out.
      const blocks = Array.from({ length: SECONDS / 5 }, (_, k) =>
        rms(r.samples, k * 5 * RATE, (k + 1) * 5 * RATE),
      );
      console.log(
        `rms ${total.toFixed(4)}, peak ${loudest.toFixed(3)}, quietest 5 s block rms ${Math.min(...blocks).toFixed(4)}`,
      );
      expect(total).toBeGreaterThan(0.02); // −34 dBFS
      expect(Math.min(...blocks)).toBeGreaterThan(0.005); // −46 dBFS
      expect(loudest).toBeLessThan(0.9); // < 1.0 with a 1 dB margin
    }
  });

  it('its spectrum holds the pitch classes of at least two different lydian scales', () => {
    for (const r of [a, b]) {
      const sets = r.frames.filter((f) => f.power > 0).map((f) => activePitchClasses(f, ACTIVE));
      const rich = sets.filter((s) => s.length >= 4);
      const fitting = rich.filter((s) => lydianFits(s).length > 0);
      // Two windows that no single lydian scale covers together: the music is not in one key.
      let pair: [number[], number[]] | null = null;
      for (const s of fitting)
        for (const t of fitting)
          if (!pair && lydianFits([...new Set([...s, ...t])]).length === 0) pair = [s, t];
      // Windows whose pitch classes fit exactly one lydian scale name it (logged: 4–5 classes often fit two).
      const named = new Set(fitting.flatMap((s) => (lydianFits(s).length === 1 ? lydianFits(s) : [])));
      const union = [...new Set(sets.flat())].sort((x, y) => x - y);
      console.log(
        `${rich.length}/${sets.length} windows with ≥ 4 pitch classes, ${fitting.length} fit a lydian scale; ` +
          `lydian scales named by a window: ${[...named].join(',')}; ` +
          `pair ${JSON.stringify(pair)}; all pitch classes ${union.join(',')}`,
      );
      expect(rich.length).toBeGreaterThan(20);
      expect(fitting.length / rich.length).toBeGreaterThan(0.7);
      expect(pair).not.toBeNull();
    }
  });

  it('the audio follows the score: windows inside a chord sound only that chord’s lydian scale', () => {
    const { chords } = compose(1, 8, SECONDS);
    let inside = 0;
    let inScale = 0;
    for (const f of a.frames) {
      const chord = chords.find((c) => f.time - 0.19 >= c.time + 2 && f.time + 0.19 <= c.time + c.duration);
      if (!chord) continue;
      inside++;
      if (activePitchClasses(f, ACTIVE).every((pc) => lydian(chord.root).includes(pc))) inScale++;
    }
    console.log(`${inScale}/${inside} windows inside a chord sound only its lydian scale`);
    expect(inside).toBeGreaterThan(20);
    expect(inScale / inside).toBeGreaterThan(0.8);
  });

  it('dusk (18.5 h) sounds darker than morning (8 h): a lower spectral centroid', () => {
    // Above the bass (200 Hz – 5 kHz): the pads' and the melody's register and the filter.
    const centroid = (r: Render) => {
      let log = 0;
      let w = 0;
      for (const f of chromagram(r.samples, RATE, 8192, 200, 5000)) {
        log += f.power * Math.log2(Math.max(1, f.centroidHz));
        w += f.power;
      }
      return 2 ** (log / w);
    };
    const morning = centroid(a);
    const evening = centroid(dusk);
    console.log(`spectral centroid: morning ${morning.toFixed(0)} Hz, dusk ${evening.toFixed(0)} Hz`);
    expect(morning / evening).toBeGreaterThan(1.3);
  });

  it('two seeds give different music', () => {
    const n = Math.min(a.frames.length, b.frames.length);
    let sum = 0;
    for (let i = 0; i < n; i++) sum += chromaDistance(a.frames[i].chroma, b.frames[i].chroma);
    const mean = sum / n;
    let diff = 0;
    for (let i = 0; i < a.samples.length; i++) diff += (a.samples[i] - b.samples[i]) ** 2;
    const relative = Math.sqrt(diff / a.samples.length) / rms(a.samples);
    console.log(
      `mean chroma cosine distance ${mean.toFixed(3)}, rms of the difference / rms ${relative.toFixed(2)}`,
    );
    expect(mean).toBeGreaterThan(0.25);
    expect(relative).toBeGreaterThan(0.5);
    expect(errors).toEqual([]);
  });
});

/** A flat stone floor with the ball 2.5 m above it and an (analytic) water box across the way, at dusk. */
const SOUND_LEVEL = {
  schemaVersion: 2,
  id: 'sound-check',
  name: 'Sound check',
  timeOfDay: 18.5,
  spawn: { position: [0, 3, 0], material: 'wood' },
  goal: { position: [0, 1, 40], size: [2, 2, 2] },
  killHeight: -10,
  medals: { gold: 10, silver: 20, bronze: 30 },
  elements: [
    { type: 'box', position: [0, -0.5, 8], size: [10, 1, 30], surface: 'stone' },
    { type: 'water', position: [0, 0.4, 12], size: [10, 0.8, 4] },
  ],
};

describe('sound effects and the music in play (headless Chromium, analytic water)', () => {
  it('the music starts on the first key press and takes the level’s hour as its mood', async () => {
    expect(await page.evaluate(() => window.eoe!.music())).toMatchObject({ enabled: true, started: false });
    await page.keyboard.press('ArrowDown');
    await page.waitForFunction(() => window.eoe!.music().started, undefined, { timeout: 10_000 });
    await page.evaluate(
      (text) => window.eoe!.loadLevelText(text, 'sound-check.json'),
      JSON.stringify(SOUND_LEVEL),
    );
    expect(await page.evaluate(() => window.eoe!.music())).toMatchObject({ started: true, timeOfDay: 18.5 });
  });

  it('a 2.5 m drop is an impact; rolling is heard; rolling into the water splashes', async () => {
    const before = await page.evaluate(() => window.eoe!.ballSounds());
    const landed = await stepWith(page, 150, {});
    const afterDrop = await page.evaluate(() => window.eoe!.ballSounds());
    console.log(
      `after the drop: ${JSON.stringify(afterDrop)}, ball y ${landed.ball!.position[1].toFixed(2)}`,
    );
    // A wood ball (366 kg) landing at 7 m/s: m·Δv ≈ 2.6 kN·s, a gain of 0.85 on the log scale.
    expect(afterDrop.impacts - before.impacts).toBeGreaterThanOrEqual(1);
    expect(afterDrop.maxImpactGain).toBeGreaterThan(0.6);
    expect(afterDrop.splashes).toBe(0);
    let state = landed;
    for (let i = 0; i < 20 && state.ball!.position[2] < 12; i++)
      state = await stepWith(page, 30, { moveY: 1 });
    const end = await page.evaluate(() => window.eoe!.ballSounds());
    console.log(`after rolling to z = ${state.ball!.position[2].toFixed(1)}: ${JSON.stringify(end)}`);
    expect(state.ball!.position[2]).toBeGreaterThan(10);
    expect(end.maxRollingGain).toBeGreaterThan(0.05);
    expect(end.splashes).toBeGreaterThanOrEqual(1);
  });

  it('the live music keeps composing (a second chord is queued) and is heard; volume 0 silences it', async () => {
    await page.waitForFunction(() => window.eoe!.music().chords >= 2, undefined, { timeout: 20_000 });
    const playing = await page.evaluate(() => window.eoe!.music());
    console.log(`live music: ${JSON.stringify(playing)}`);
    expect(playing.level).toBeGreaterThan(0.005);
    await page.evaluate(() => window.eoe!.setMusicVolume(0));
    await page.waitForTimeout(1500);
    const muted = await page.evaluate(() => window.eoe!.music());
    console.log(`after volume 0: level ${muted.level}`);
    expect(muted.level).toBeLessThan(playing.level / 10);
    expect(errors).toEqual([]);
  });
});
