import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type { Browser, BrowserContext, Page } from 'playwright-core';
import { collectErrors, launchChromium } from '../../testing/chromium';
import { LIGHT_LOOK, stepWith } from './gameHelpers';

/**
 * A small level. With the goal at z = 0 it ends by itself: the ball drops from `spawnY` into a
 * goal around its feet (from 0.8 m it starts inside it and is done in the first tick; from 6 m it
 * falls for about a second). With the goal ahead (`goalZ`), the ball must roll there.
 */
function dropLevel(id: string, spawnY: number, goalZ = 0): string {
  return JSON.stringify({
    schemaVersion: 1,
    id,
    name: `Drop ${id}`,
    timeOfDay: 10,
    spawn: { position: [0, spawnY, 0], material: 'rock', heading: 0 },
    goal: { position: [0, 0.5, goalZ], size: [2, 1, 2] },
    killHeight: -10,
    medals: { gold: 1, silver: 2, bronze: 3 },
    elements: [{ type: 'box', position: [0, -0.25, 0], size: [6, 0.5, 6], surface: 'stone' }],
  });
}

/** Plays a drop level to its goal on `page`; returns the time the game recorded. */
async function finish(page: Page, id: string, spawnY: number): Promise<number> {
  await page.evaluate(
    ([text, file]) => window.eoe!.loadLevelText(text, file),
    [dropLevel(id, spawnY), `levels/${id}.json`],
  );
  // The drop from 6 m takes 133 ticks; from 0.8 m the first tick ends it.
  const state = await stepWith(page, spawnY > 1 ? 160 : 5);
  expect(state.screen, `${id} reached its goal`).toBe('levelComplete');
  return state.elapsedSeconds;
}

const LIGHT_SETTINGS = { ...LIGHT_LOOK, graphicsQuality: 'low' };
let browser: Browser;

/** A context whose pages start with the cheapest look (no sky probe, trees, shadows or post-process). */
async function lightContext(): Promise<BrowserContext> {
  const context = await browser.newContext({ viewport: { width: 320, height: 200 } });
  await context.addInitScript((settings) => {
    if (localStorage.getItem('eoe.settings') === null)
      localStorage.setItem('eoe.settings', JSON.stringify({ version: 1, data: settings }));
  }, LIGHT_SETTINGS);
  return context;
}

async function openOn(
  context: BrowserContext,
  beforeLoad?: () => void,
): Promise<{ page: Page; errors: string[] }> {
  const page = await context.newPage();
  if (beforeLoad) await page.addInitScript(beforeLoad);
  const errors = await collectErrors(page);
  await page.goto(`${inject('baseUrl')}?test`);
  await page.waitForFunction(() => document.body.dataset.state === 'title', undefined, { timeout: 120_000 });
  return { page, errors };
}

const storedBestTimes = (page: Page) =>
  page.evaluate(
    () => JSON.parse(localStorage.getItem('eoe.bestTimes') ?? 'null')?.data as Record<string, number>,
  );

/**
 * Menu buttons are pressed with dispatched clicks (the buttons' own handlers): a real click waits
 * for the page's animation frames, which SwiftShader's drawing makes seconds long.
 */
describe('saves across tabs and a full storage (headless Chromium)', () => {
  beforeAll(async () => {
    browser = await launchChromium();
  });
  afterAll(async () => {
    await browser?.close();
  });

  it('two tabs of one origin: each keeps the other’s best times and settings, the faster time of a shared level', async () => {
    const context = await lightContext();
    // Tab A never hears the storage event: only its write's re-read and merge can keep B's saves.
    const a = await openOn(context, () =>
      window.addEventListener('storage', (event) => event.stopImmediatePropagation(), true),
    );
    const b = await openOn(context);

    // Settings: A turns the music up, then B (whose screen was opened before) inverts the camera turn.
    for (const { page } of [a, b]) {
      await page.locator('#title-screen [data-id="settings"]').dispatchEvent('click');
      await page.waitForSelector('#settings');
    }
    await a.page.locator('[data-id="cycle-music-volume"]').dispatchEvent('click'); // 70 % → 80 %
    await expect
      .poll(async () => (await b.page.evaluate(() => window.eoe!.progress())).settings.musicVolume)
      .toBe(0.8);
    await b.page.locator('[data-id="toggle-invert-x"]').dispatchEvent('click');
    // Read in A: another tab's write reaches this tab's copy of the storage a moment later.
    await expect
      .poll(() => a.page.evaluate(() => JSON.parse(localStorage.getItem('eoe.settings')!).data.values))
      .toMatchObject({ musicVolume: 0.8, invertCameraX: true });

    const slowA = await finish(a.page, 'tabs-a', 6);
    const fastB = await finish(b.page, 'tabs-b', 0.8);
    const fastShared = await finish(b.page, 'tabs-shared', 0.8);
    // A finishes the shared level slower, knowing nothing of B's time: B's faster one stays.
    const slowShared = await finish(a.page, 'tabs-shared', 6);
    console.log(
      `times: tabs-a ${slowA} s (A), tabs-b ${fastB} s (B), tabs-shared ${fastShared} s (B) / ${slowShared} s (A)`,
    );
    expect(slowShared).toBeGreaterThan(fastShared + 0.5);
    expect(await storedBestTimes(a.page)).toEqual({
      'tabs-a': slowA,
      'tabs-b': fastB,
      'tabs-shared': fastShared,
    });
    // A's result screen shows the best time it merged, and no "new best".
    expect(await a.page.locator('#result-best').textContent()).toBe(
      `0:${fastShared.toFixed(2).padStart(5, '0')}`,
    );
    expect((await a.page.evaluate(() => window.eoe!.progress())).bestTimes).toEqual({
      'tabs-a': slowA,
      'tabs-b': fastB,
      'tabs-shared': fastShared,
    });
    // B took in A's times through the storage event, without writing anything since.
    await expect
      .poll(async () => (await b.page.evaluate(() => window.eoe!.progress())).bestTimes)
      .toEqual({ 'tabs-a': slowA, 'tabs-b': fastB, 'tabs-shared': fastShared });
    expect(a.errors).toEqual([]);
    expect(b.errors).toEqual([]);
    await context.close();
  });

  it('with every write refused (QuotaExceededError) the game goes on and the player is told once; a hidden tab pauses', async () => {
    const context = await lightContext();
    const { page, errors } = await openOn(context, () => {
      Storage.prototype.setItem = () => {
        throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
      };
      // Counts every notice put on the page, however briefly it stays.
      const counted = window as unknown as { noticesShown: number };
      counted.noticesShown = 0;
      new MutationObserver((records) => {
        for (const record of records)
          for (const node of record.addedNodes)
            if (node instanceof HTMLElement && node.classList.contains('notice')) counted.noticesShown++;
      }).observe(document, { childList: true, subtree: true });
    });
    const noticesShown = () =>
      page.evaluate(() => (window as unknown as { noticesShown: number }).noticesShown);

    const time = await finish(page, 'full-a', 0.8);
    await page.waitForSelector('#save-notice');
    const text = (await page.locator('#save-notice').textContent()) ?? '';
    expect(text).toContain('Progress cannot be saved');
    expect(text).toContain('QuotaExceededError');
    // More refused writes: a setting, another level.
    await page.evaluate(
      (text) => window.eoe!.loadLevelText(text, 'levels/full-c.json'),
      dropLevel('full-c', 0.8, 2.5),
    );
    // The tab goes to the background: the level pauses, and stays paused when the tab is back.
    const setVisibility = (state: 'hidden' | 'visible') =>
      page.evaluate((s) => {
        Object.defineProperty(document, 'visibilityState', { configurable: true, get: () => s });
        document.dispatchEvent(new Event('visibilitychange'));
      }, state);
    expect((await page.evaluate(() => window.eoe!.state())).screen).toBe('playing');
    await setVisibility('hidden');
    expect((await page.evaluate(() => window.eoe!.state())).screen).toBe('paused');
    await setVisibility('visible');
    expect((await page.evaluate(() => window.eoe!.state())).screen).toBe('paused');
    await page.locator('#pause-menu [data-id="settings"]').dispatchEvent('click');
    await page.locator('[data-id="toggle-invert-x"]').dispatchEvent('click');
    await page.locator('#settings [data-id="back"]').dispatchEvent('click');
    await page.locator('#pause-menu [data-id="resume"]').dispatchEvent('click');
    await page.waitForFunction(() => window.eoe?.state().screen === 'playing');
    // The game goes on: the ball rolls to the goal 2.5 m ahead, and this tab remembers what it could not save.
    const rolled = await stepWith(page, 240, { moveY: 1 });
    expect(rolled.screen).toBe('levelComplete');
    const memory = await page.evaluate(() => window.eoe!.progress());
    expect(memory.bestTimes).toMatchObject({ 'full-a': time });
    expect(memory.settings.invertCameraX).toBe(true);
    expect(Object.keys(memory.bestTimes).sort()).toEqual(['full-a', 'full-c']);
    expect(await page.evaluate(() => localStorage.getItem('eoe.bestTimes'))).toBeNull();
    expect(await noticesShown()).toBe(1);
    expect(errors).toEqual([]);
    await context.close();
  });
});
