import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type { Browser } from 'playwright-core';
import { collectErrors, launchChromium, saveScreenshot } from '../../testing/chromium';
import { openWebGl2Page, shippedLevelIds, waitFrames } from './gameHelpers';
import { decodePng, imageVariety } from './image';
import { readFileSync } from 'node:fs';
import { sunDirectionAt } from '../../src/render/sky/daylight';

/** Mean RGB (0..255) of the top `fraction` of the frame's rows: where the sky is. */
function meanTop(png: Buffer, fraction: number): [number, number, number] {
  const { width, height, channels, pixels } = decodePng(png);
  const rows = Math.max(1, Math.round(height * fraction));
  const sum = [0, 0, 0];
  for (let y = 0; y < rows; y++) {
    for (let x = 0; x < width; x++) {
      const i = (y * width + x) * channels;
      for (let c = 0; c < 3; c++) sum[c] += pixels[i + c];
    }
  }
  return sum.map((s) => s / (rows * width)) as [number, number, number];
}

/** Mean Rec. 709 luminance (0..255) of the whole frame. */
function meanLuma(png: Buffer): number {
  const { channels, pixels } = decodePng(png);
  let sum = 0;
  for (let i = 0; i < pixels.length; i += channels)
    sum += 0.2126 * pixels[i] + 0.7152 * pixels[i + 1] + 0.0722 * pixels[i + 2];
  return sum / (pixels.length / channels);
}

function distance(a: readonly number[], b: readonly number[]): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

/** Floors and margins (8-bit units). */
const MIN_LUMA_STDDEV = 12;
const MIN_SKY_DISTANCE = 20;
const MIN_LUMA_GAP_1_4 = 10;

describe('light and sky: one day across the levels (headless Chromium, WebGPU)', () => {
  let browser: Browser;
  beforeAll(async () => {
    browser = await launchChromium();
  });
  afterAll(async () => {
    await browser?.close();
  });

  it('each level at its time of day: a lit, varied frame, a sky of its own, no request off the origin', async () => {
    const baseUrl = inject('baseUrl');
    const context = await browser.newContext({ viewport: { width: 400, height: 250 } });
    // The sky is measured in the frame's top band: the trees (their own test) would cover it.
    await context.addInitScript(() =>
      localStorage.setItem('eoe.settings', JSON.stringify({ version: 1, data: { trees: 'off' } })),
    );
    const page = await context.newPage();
    const errors = await collectErrors(page);
    const offOrigin: string[] = [];
    page.on('request', (r) => {
      const url = r.url();
      if (!url.startsWith(baseUrl) && !url.startsWith('data:') && !url.startsWith('blob:'))
        offOrigin.push(url);
    });
    await page.goto(`${baseUrl}?test&water=analytic`);
    await page.waitForFunction(() => document.body.dataset.state === 'title', undefined, {
      timeout: 120_000,
    });
    expect(await page.evaluate(() => window.eoeBoot?.engine)).toBe('webgpu');

    const ids = shippedLevelIds();
    const shots: {
      id: string;
      sky: [number, number, number];
      luma: number;
      stdDev: number;
      environment: Awaited<ReturnType<NonNullable<typeof window.eoe>['environment']>>;
    }[] = [];
    for (const id of ids) {
      await page.evaluate((id) => window.eoe!.loadLevel(id), id);
      await page.evaluate(() => window.eoe!.step(1));
      await page.evaluate(() => window.eoe!.render());
      const png = await saveScreenshot(page, `test-results/screenshots/look-${id}.png`);
      const environment = await page.evaluate(() => window.eoe!.environment());
      shots.push({
        id,
        sky: meanTop(png, 0.15),
        luma: meanLuma(png),
        stdDev: imageVariety(png).lumaStdDev,
        environment,
      });
    }
    console.log(
      shots
        .map(
          (s) =>
            `${s.id}: sky RGB ${s.sky.map((c) => c.toFixed(0)).join(',')}, luma ${s.luma.toFixed(1)}, σ ${s.stdDev.toFixed(1)}`,
        )
        .join('\n'),
    );
    const gaps: string[] = [];
    for (let i = 0; i < shots.length; i++)
      for (let j = i + 1; j < shots.length; j++)
        gaps.push(`${shots[i].id}–${shots[j].id} ${distance(shots[i].sky, shots[j].sky).toFixed(1)}`);
    console.log(`sky distances: ${gaps.join(', ')}`);
    console.log(
      shots
        .map(
          (s) =>
            `${s.id} environment ${s.environment?.size ?? 0}² (${s.environment?.reflecting ?? 0} materials reflect it): ${s.environment?.faces.map((f) => f.map((c) => c.toFixed(0)).join(',')).join(' | ')}`,
        )
        .join('\n'),
    );

    expect(shots.length).toBeGreaterThanOrEqual(4);
    for (const shot of shots) expect(shot.stdDev, `${shot.id} luminance σ`).toBeGreaterThan(MIN_LUMA_STDDEV);
    // The frame's sky by day: after sunset every level's top rows are near black in 8 bits (levels
    // 6–12: RGB 13–19), so the night skies' distinctness is night-sky.test.ts's (the sky alone, two
    // views each, all twelve hours of the schedule).
    const sunElevation = (id: string): number =>
      sunDirectionAt(
        (JSON.parse(readFileSync(`levels/${id}.json`, 'utf8')) as { timeOfDay: number }).timeOfDay,
      ).elevation;
    const sunUp = (id: string): boolean => sunElevation(id) >= 0;
    const daytime = shots.filter((s) => sunUp(s.id));
    expect(daytime.length).toBeGreaterThanOrEqual(4);
    for (let i = 0; i < daytime.length; i++)
      for (let j = i + 1; j < daytime.length; j++)
        expect(
          distance(daytime[i].sky, daytime[j].sky),
          `${daytime[i].id} vs ${daytime[j].id}`,
        ).toBeGreaterThan(MIN_SKY_DISTANCE);
    const first = shots.find((s) => s.id === 'level-1')!;
    const fourth = shots.find((s) => s.id === 'level-4')!;
    expect(Math.abs(first.luma - fourth.luma)).toBeGreaterThan(MIN_LUMA_GAP_1_4);
    // The environment light is the sky's own image: a cube map of it on every level, reflected by
    // the course, lit (no face black), and as different between morning and dusk as the skies.
    // From sunset (level 5 on) the sky's image is dark, its zenith face black (RGB 0–1 in headless
    // Chromium): there it must only be darker than the morning's.
    const brightest = (s: (typeof shots)[number]) => Math.max(...s.environment!.faces.flat());
    for (const shot of shots) {
      const env = shot.environment;
      expect(env, `${shot.id} environment`).not.toBeNull();
      expect(env!.reflecting, `${shot.id} materials reflecting the sky`).toBeGreaterThanOrEqual(2);
      if (sunElevation(shot.id) >= 1)
        for (const face of env!.faces) expect(Math.max(...face), `${shot.id} cube face`).toBeGreaterThan(10);
      else expect(brightest(shot), `${shot.id} brightest face`).toBeLessThan(brightest(first));
    }
    const up = (s: (typeof shots)[number]) => s.environment!.faces[2];
    expect(distance(up(first), up(fourth)), 'zenith, level 1 vs level 4').toBeGreaterThan(MIN_SKY_DISTANCE);
    expect(offOrigin).toEqual([]);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('the same look under the WebGL2 fallback: level 4 draws a lit frame with no error', async () => {
    const { page, errors } = await openWebGl2Page(browser);
    const offOrigin: string[] = [];
    const baseUrl = inject('baseUrl');
    page.on('request', (r) => {
      if (!r.url().startsWith(baseUrl) && !r.url().startsWith('data:') && !r.url().startsWith('blob:'))
        offOrigin.push(r.url());
    });
    expect(await page.evaluate(() => window.eoeBoot?.engine)).toBe('webgl2');
    const loaded = await page.evaluate(() => window.eoe!.loadLevel('level-4'));
    expect(loaded.screen).toBe('playing');
    await page.evaluate(() => window.eoe!.step(1));
    // Two frames: the first after a level load can still be on its way to the canvas.
    await page.evaluate(() => window.eoe!.render());
    await waitFrames(page, 2);
    await page.evaluate(() => window.eoe!.render());
    const png = await saveScreenshot(page, 'test-results/screenshots/look-level-4-webgl2.png');
    const stdDev = imageVariety(png).lumaStdDev;
    console.log(`WebGL2 level-4: luma ${meanLuma(png).toFixed(1)}, σ ${stdDev.toFixed(1)}`);
    expect(stdDev).toBeGreaterThan(MIN_LUMA_STDDEV);
    expect(offOrigin).toEqual([]);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
