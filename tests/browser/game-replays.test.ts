import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { launchChromium, saveScreenshot } from '../../testing/chromium';
import { imageVariety } from './image';
import { openTestPage, readReplay, shippedLevelIds, LIGHT_LOOK } from './gameHelpers';

/**
 * Every shipped level is completed by its shipped input replay, stepped
 * through `window.eoe` (faster than real time under SwiftShader), and a
 * screenshot of each level is saved and checked not blank.
 */
describe('shipped replays reach the goal in the browser', () => {
  let browser: Browser;
  let page: Page;
  let errors: string[];
  beforeAll(async () => {
    browser = await launchChromium();
    // The shipped input replays were recorded on the labelled analytic water: input playback is
    // exact only on the solver that recorded it. The pools' SPH water (the default under WebGPU) is
    // tested in game-water.test.ts; the routes recorded on SPH (replays/sph) by replays:check.
    ({ page, errors } = await openTestPage(browser, 'test&water=analytic', LIGHT_LOOK));
  });
  afterAll(async () => {
    await browser?.close();
  });

  for (const levelId of shippedLevelIds()) {
    it(`${levelId}: screenshot, then the replay completes it`, async () => {
      const loaded = await page.evaluate((id) => window.eoe!.loadLevel(id), levelId);
      expect(loaded.screen).toBe('playing');
      expect(loaded.status).toBe('playing');
      // A few ticks so the ball settles, then one frame with the camera on the ball.
      await page.evaluate(() => window.eoe!.step(30));
      await page.evaluate(() => window.eoe!.render());
      const png = await saveScreenshot(page, `test-results/screenshots/${levelId}.png`);
      const variety = imageVariety(png);
      expect(variety.distinctColours).toBeGreaterThan(20);
      expect(variety.lumaStdDev).toBeGreaterThan(8);

      const replay = readReplay(levelId);
      // Frames drawn during playback (every 2nd chunk of 240 ticks) must not change the outcome:
      // drawing shows the ball between ticks and has to leave the simulation's state untouched.
      const result = await page.evaluate(
        (data) => window.eoe!.playReplay(data, { renderEvery: 2, driftTolerance: 1e-3 }),
        replay,
      );
      expect(result.status, JSON.stringify(result)).toBe('complete');
      // Chromium's Havok is the same wasm as Node's: the ball follows the recorded states to their
      // rounding (0.5 mm per axis, 0.87 mm at most).
      console.log(
        `${levelId}: playback drifted at most ${(result.drift.maxError * 1000).toFixed(2)} mm from the recorded states`,
      );
      expect(result.drift.firstTickOver).toBeNull();
      expect(result.level).toBe(levelId);
      expect(result.screen).toBe('levelComplete');
      // Every shipped replay records its result: the playback must finish in the recorded time.
      const recorded = (replay as { result?: { elapsedSeconds: number } }).result;
      expect(recorded, `${levelId}'s replay records no result`).toBeDefined();
      expect(result.elapsedSeconds).toBeCloseTo(recorded!.elapsedSeconds, 1);
      expect(errors).toEqual([]);
    });
  }
});
