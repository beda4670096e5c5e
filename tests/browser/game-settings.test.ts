import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type { Browser } from 'playwright-core';
import { collectErrors, launchChromium } from './chromium';
import { openTestPage, stepWith } from './gameHelpers';

describe('settings and saved data', () => {
  let browser: Browser;
  beforeAll(async () => {
    browser = await launchChromium();
  });
  afterAll(async () => {
    await browser?.close();
  });

  it('R returns to the last checkpoint; switched off in Settings it does nothing', async () => {
    const { page, errors } = await openTestPage(browser);
    await page.evaluate(() => window.eoe!.loadLevel('level-1'));
    let s = await stepWith(page, 0, { moveY: 1 });
    while (s.activeCheckpoint !== 'cp-1') s = await stepWith(page, 30, { moveY: 1 });
    s = await stepWith(page, 40, { moveY: 1 });
    expect(s.ball!.position[2]).toBeGreaterThan(27);

    await page.keyboard.press('KeyR');
    s = await page.evaluate(() => window.eoe!.step(2, { keyboard: true }));
    expect(s.ball!.position[2]).toBeCloseTo(26, 0);

    // Pause → Settings → switch "R restarts from the last checkpoint" off → back → resume.
    await page.keyboard.press('Escape');
    await page.waitForSelector('#pause-menu');
    await page.click('[data-id="settings"]');
    await page.waitForSelector('#settings');
    expect(await page.locator('[data-id="toggle-restart"]').textContent()).toContain('on');
    await page.keyboard.press('Enter'); // the first item has the focus
    expect(await page.locator('[data-id="toggle-restart"]').textContent()).toContain('off');
    await page.keyboard.press('Escape');
    await page.waitForSelector('#pause-menu');
    await page.keyboard.press('Escape');
    await page.waitForFunction(() => window.eoe?.state().screen === 'playing');
    const saved = await page.evaluate(() => JSON.parse(localStorage.getItem('eoe.settings') ?? 'null'));
    expect(saved).toMatchObject({ version: 1, data: { restartFromCheckpoint: false } });

    s = await stepWith(page, 120, { moveY: 1 });
    const before = s.ball!.position[2];
    expect(before).toBeGreaterThan(27);
    await page.keyboard.press('KeyR');
    s = await page.evaluate(() => window.eoe!.step(2, { keyboard: true }));
    expect(s.ball!.position[2]).toBeGreaterThan(before - 0.2);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('a corrupt saved part is reported on the title screen and reset; the other parts survive', async () => {
    const context = await browser.newContext({ viewport: { width: 640, height: 400 } });
    await context.addInitScript(() => {
      if (sessionStorage.getItem('seeded')) return;
      sessionStorage.setItem('seeded', '1');
      localStorage.setItem('eoe.progress', '{not json');
      localStorage.setItem('eoe.bestTimes', JSON.stringify({ version: 1, data: { 'level-1': 12.5 } }));
    });
    const page = await context.newPage();
    const errors = collectErrors(page);
    await page.goto(`${inject('baseUrl')}?test`);
    await page.waitForFunction(() => document.body.dataset.state === 'title', undefined, {
      timeout: 120_000,
    });
    const warning = (await page.locator('#save-warning').textContent()) ?? '';
    expect(warning).toContain('eoe.progress');
    expect(warning).toContain('invalid JSON');
    await page.keyboard.press('ArrowDown');
    await page.keyboard.press('Enter');
    await page.waitForSelector('#level-select');
    expect(await page.locator('[data-id="level-level-1"]').textContent()).toContain('0:12.50');
    const progress = await page.evaluate(() => JSON.parse(localStorage.getItem('eoe.progress') ?? 'null'));
    expect(progress).toMatchObject({ version: 1, data: { unlocked: ['level-1'] } });
    // The reset is logged as a warning, not an error: nothing crashed.
    expect(errors).toEqual([]);
    await context.close();
  });
});
