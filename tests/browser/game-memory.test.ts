import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { launchChromium } from '../../testing/chromium';
import { gpuTallyScript } from '../../tools/soak/gpuTally';
import { LIGHT_LOOK, openTestPage } from './gameHelpers';

/**
 * Levels played one after another leave nothing behind on the GPU side: Babylon's WebGPU bind-group
 * cache kept every level's groups (+146 a lap of levels 1 and 2, never freed) until the session
 * emptied it with its scene (src/render/gpuCaches.ts). Analytic water: the game's scenes, not the pools.
 */
let browser: Browser;
let page: Page;
let errors: string[];

beforeAll(async () => {
  browser = await launchChromium();
  ({ page, errors } = await openTestPage(browser, 'test&water=analytic', LIGHT_LOOK, gpuTallyScript()));
});

afterAll(async () => {
  await browser?.close();
});

/** Plays `ticks` of each level (a frame every 4 ticks), then collects garbage and reads the live bind groups. */
async function lap(levels: string[], ticks: number): Promise<number> {
  await page.evaluate(
    async ({ levels, ticks }) => {
      for (const id of levels) {
        await window.eoe!.loadLevel(id);
        for (let i = 0; i < ticks; i++) {
          await window.eoe!.step(1);
          if (i % 4 === 3) await window.eoe!.render();
        }
      }
    },
    { levels, ticks },
  );
  const cdp = await page.context().newCDPSession(page);
  for (let i = 0; i < 3; i++) {
    await cdp.send('HeapProfiler.collectGarbage');
    // Finalisers run after the collection, in a task of their own.
    await page.evaluate(() => new Promise((resolve) => setTimeout(resolve, 50)));
  }
  await cdp.detach();
  return page.evaluate(() => window.eoeGpuTally!().bindGroups);
}

describe('memory across levels', () => {
  it('playing levels 1 and 2 again and again does not pile up GPU bind groups', async () => {
    const laps: number[] = [];
    for (let i = 0; i < 4; i++) laps.push(await lap(['level-1', 'level-2'], 24));
    console.log(`live bind groups after each lap of levels 1 and 2: ${laps.join(', ')}`);
    expect(laps[1]).toBeGreaterThan(0);
    // After the first lap (caches warm), a lap may add a handful (a frame's transient groups), not a level's worth.
    expect(laps[3] - laps[1]).toBeLessThan(40);
    expect(errors).toEqual([]);
  });
});
