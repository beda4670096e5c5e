import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser } from 'playwright-core';
import { launchChromium } from '../../testing/chromium';
import { DAY_SCHEDULE } from '../../testing/daySchedule';
import { openTestPage } from './gameHelpers';

/** Two views of the sky alone: low over the west (where the sun sets) and up toward the east-south-east (the moon). */
const VIEWS = [
  { azimuth: 180, elevation: 12 },
  { azimuth: 45, elevation: 35 },
];
const WIDTH = 96;
const HEIGHT = 64;

interface Image {
  width: number;
  height: number;
  /** RGBA bytes. */
  pixels: Uint8Array;
}

const luma = (p: Uint8Array, i: number) => 0.2126 * p[i] + 0.7152 * p[i + 1] + 0.0722 * p[i + 2];

function meanLuma(images: Image[]): number {
  let sum = 0;
  let n = 0;
  for (const { pixels } of images)
    for (let i = 0; i < pixels.length; i += 4) {
      sum += luma(pixels, i);
      n++;
    }
  return sum / n;
}

/** Mean absolute difference per channel and pixel (8-bit units) between two sets of views. */
function difference(a: Image[], b: Image[]): number {
  let sum = 0;
  let n = 0;
  a.forEach((image, k) => {
    const other = b[k].pixels;
    for (let i = 0; i < image.pixels.length; i += 4)
      for (let c = 0; c < 3; c++) {
        sum += Math.abs(image.pixels[i + c] - other[i + c]);
        n++;
      }
  });
  return sum / n;
}

/** Star-like pixels: at least STAR_LUMA, the brightest of their 3 × 3, and STAR_CONTRAST above every pixel two away. */
const STAR_LUMA = 50;
const STAR_CONTRAST = 30;
function isolatedBright({ width, height, pixels }: Image): number {
  let count = 0;
  for (let y = 2; y < height - 2; y++)
    for (let x = 2; x < width - 2; x++) {
      const l = luma(pixels, (y * width + x) * 4);
      if (l < STAR_LUMA) continue;
      let ring = 0;
      let peak = true;
      for (let dy = -2; dy <= 2; dy++)
        for (let dx = -2; dx <= 2; dx++) {
          const m = luma(pixels, ((y + dy) * width + x + dx) * 4);
          if (Math.max(Math.abs(dx), Math.abs(dy)) === 2) ring = Math.max(ring, m);
          // A tie counts once: for the first pixel of it in reading order.
          else if ((dx || dy) && (m > l || (m === l && (dy < 0 || (dy === 0 && dx < 0))))) peak = false;
        }
      if (peak && l - ring >= STAR_CONTRAST) count++;
    }
  return count;
}

/**
 * Two hours' skies count as distinct when their views differ by at least this much on average
 * (8-bit units per channel): the same hour rendered twice differs by nothing (checked below), and 2
 * is more than the ±1 that the sky's dithering or a rounding in the tone mapping could give.
 */
const DISTINCT = 2;

describe('the sky from dawn to night (headless Chromium, WebGPU): the sky alone at each level’s hour', () => {
  let browser: Browser;
  beforeAll(async () => {
    browser = await launchChromium();
  });
  afterAll(async () => {
    await browser?.close();
  });

  it("twelve distinct skies; level 12's is dark, its sun down, its stars out; no star by day", async () => {
    const booted = performance.now();
    const { page, errors } = await openTestPage(browser);
    const started = performance.now();
    // The twelve hours and level 1's again (the same sky twice must not differ), in one call.
    const hours = [...DAY_SCHEDULE, DAY_SCHEDULE[0]];
    const raw = await page.evaluate(
      ({ hours, views, width, height }) => window.eoe!.skyShots(hours, views, width, height),
      { hours, views: VIEWS, width: WIDTH, height: HEIGHT },
    );
    const all = raw.map((shot) => {
      const images = shot.images.map((data) => ({
        width: WIDTH,
        height: HEIGHT,
        pixels: new Uint8Array(Buffer.from(data, 'base64')),
      }));
      return { ...shot, images, stars: images.map(isolatedBright), drawn: shot.stars };
    });
    const shots = all.slice(0, DAY_SCHEDULE.length);
    const again = all[DAY_SCHEDULE.length];
    console.log(
      `page ${((started - booted) / 1000).toFixed(1)} s, ${hours.length} skies × ${VIEWS.length} views ${((performance.now() - started) / 1000).toFixed(1)} s`,
    );
    console.log(
      shots
        .map(
          (s, i) =>
            `level ${i + 1} (${s.hour} h): sun ${s.sunElevation.toFixed(1)}°, luma ${meanLuma(s.images).toFixed(1)}, star pixels ${s.stars.join('/')} of ${s.drawn} drawn`,
        )
        .join('\n'),
    );
    const first = shots[0];
    const last = shots[shots.length - 1];
    expect(meanLuma(last.images)).toBeLessThan(0.3 * meanLuma(first.images));
    // Past civil dusk: no sunlight left in the sky.
    expect(last.sunElevation).toBeLessThan(-6);
    // Level 12 draws its stars (over 400 in the whole sky; these two views see a share of them).
    expect(last.stars[0] + last.stars[1]).toBeGreaterThanOrEqual(20);
    // By day (the sun up) the same test finds no star: clouds, the sun's glow and the dithering are not stars.
    for (const shot of shots.filter((s) => s.sunElevation > 0))
      expect(shot.stars, `${shot.hour} h`).toEqual([0, 0]);
    expect(difference(shots[0].images, again.images), 'the same hour twice').toBeLessThan(0.5);
    const pairs: { d: number; pair: string }[] = [];
    for (let i = 0; i < shots.length; i++)
      for (let j = i + 1; j < shots.length; j++)
        pairs.push({ d: difference(shots[i].images, shots[j].images), pair: `levels ${i + 1} and ${j + 1}` });
    const least = pairs.reduce((a, b) => (b.d < a.d ? b : a));
    console.log(`least difference: ${least.d.toFixed(2)} (${least.pair})`);
    for (const { d, pair } of pairs) expect(d, pair).toBeGreaterThan(DISTINCT);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
