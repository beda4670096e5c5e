import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type { Browser } from 'playwright-core';
import { collectErrors, launchChromium } from '../../testing/chromium';
import {
  fakeGamepadScript,
  gameState,
  openTestPage,
  openWebGl2Page,
  readReplay,
  setPadButton,
  stepWith,
  waitFrames,
} from './gameHelpers';
import { parseReplay, recordedState, type Replay } from '../../src/game/replay/replayFormat';

describe('menus and play through the UI (headless Chromium)', () => {
  let browser: Browser;
  beforeAll(async () => {
    browser = await launchChromium();
  });
  afterAll(async () => {
    await browser?.close();
  });

  it('title → level 1 with the keyboard; W rolls forward, E turns the view, Esc pauses', async () => {
    const { page, errors } = await openTestPage(browser);
    await page.keyboard.press('Enter'); // "Play" has the focus
    await page.waitForFunction(() => window.eoe?.state().screen === 'playing', undefined, {
      timeout: 60_000,
    });
    const start = await gameState(page);
    expect(start.level).toBe('level-1');
    expect(await page.locator('#hud-lives').textContent()).toContain('3');
    expect(await page.locator('#hud-material').textContent()).toBe('wood');

    await page.keyboard.down('KeyW');
    const rolled = await page.evaluate(() => window.eoe!.step(120, { keyboard: true }));
    await page.keyboard.up('KeyW');
    // Heading 0 looks along +z: "forward" is +z.
    expect(rolled.ball!.position[2] - start.ball!.position[2]).toBeGreaterThan(1);
    expect(Math.abs(rolled.ball!.position[0] - start.ball!.position[0])).toBeLessThan(0.2);

    await page.keyboard.press('KeyE');
    const turned = await page.evaluate(() => window.eoe!.step(1, { keyboard: true }));
    expect(turned.viewHeading).toBe((start.viewHeading + 1) % 4);
    // After a right turn the view looks along +x: W now rolls the ball that way.
    await page.keyboard.down('KeyW');
    const after = await page.evaluate(() => window.eoe!.step(120, { keyboard: true }));
    await page.keyboard.up('KeyW');
    expect(after.ball!.velocity[0]).toBeGreaterThan(1);

    await page.keyboard.press('Escape');
    await page.waitForFunction(() => window.eoe?.state().screen === 'paused');
    await expect.poll(() => page.locator('#pause-menu').isVisible()).toBe(true);
    await page.keyboard.press('Enter'); // "Resume"
    await page.waitForFunction(() => window.eoe?.state().screen === 'playing');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('level select: only level 1 is open at first; finishing it unlocks level 2, and that is saved', async () => {
    const { page, errors } = await openTestPage(browser);
    await page.keyboard.press('ArrowDown');
    await page.keyboard.press('Enter'); // "Level select"
    await page.waitForSelector('#level-select');
    expect(await page.locator('[data-id="level-level-1"]').isDisabled()).toBe(false);
    expect(await page.locator('[data-id="level-level-2"]').isDisabled()).toBe(true);

    const result = await page.evaluate((data) => window.eoe!.playReplay(data), readReplay('level-1'));
    expect(result.screen).toBe('levelComplete');
    await page.waitForSelector('#level-complete');
    expect(await page.locator('#result-time').textContent()).toMatch(/^0:\d\d\.\d\d$/);
    expect(await page.locator('#result-best').textContent()).toContain('(new!)');
    expect(['gold', 'silver', 'bronze', 'none']).toContain(await page.locator('#result-medal').textContent());

    await page.reload();
    await page.waitForFunction(() => document.body.dataset.state === 'title');
    await page.keyboard.press('ArrowDown');
    await page.keyboard.press('Enter');
    await page.waitForSelector('#level-select');
    expect(await page.locator('[data-id="level-level-2"]').isDisabled()).toBe(false);
    expect(await page.locator('[data-id="level-level-1"]').textContent()).toContain('best');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('level select: "unlock all levels" opens every level; each shows its sky at its hour, its best time and medal', async () => {
    // A save with the setting on and level 1 finished in 1 s, but no level unlocked beyond it.
    const context = await browser.newContext({ viewport: { width: 640, height: 400 } });
    await context.addInitScript(() => {
      localStorage.setItem('eoe.settings', JSON.stringify({ version: 1, data: { unlockAllLevels: true } }));
      localStorage.setItem('eoe.bestTimes', JSON.stringify({ version: 1, data: { 'level-1': 1 } }));
    });
    const page = await context.newPage();
    const errors = await collectErrors(page);
    await page.goto(`${inject('baseUrl')}?test`);
    await page.waitForFunction(() => document.body.dataset.state === 'title', undefined, {
      timeout: 120_000,
    });
    await page.click('#title-screen [data-id="levels"]');
    await page.waitForSelector('#level-select');
    const rows = await page.locator('#level-select [data-id^="level-"]').evaluateAll((buttons) =>
      buttons.map((b) => ({
        disabled: (b as HTMLButtonElement).disabled,
        text: b.textContent ?? '',
        sky: (b.querySelector('.sky-card') as HTMLElement | null)?.style.background ?? '',
        medal: b.querySelector('.medal-badge')?.className ?? '',
        body: b.querySelector('.sky-card-sun, .sky-card-moon')?.className ?? '',
      })),
    );
    console.log(rows.map((r) => `${r.text} | ${r.sky} | ${r.body}`).join('\n'));
    expect(rows.length).toBeGreaterThanOrEqual(4);
    // Open though only level 1 is finished (no progress was saved).
    for (const row of rows) expect(row.disabled, row.text).toBe(false);
    // Level 1's best (1 s) is under every level's gold time.
    expect(rows[0].text).toContain('best 0:01.00 · gold');
    expect(rows[0].medal).toContain('medal-gold');
    expect(rows[1].text).toMatch(/not finished yet · gold \d+:\d\d\.\d\d/);
    expect(rows[1].medal).toContain('medal-none');
    // Each card is its level's sky, drawn from the sky model: no two alike, the sun up by day.
    expect(new Set(rows.map((r) => r.sky)).size).toBe(rows.length);
    for (const row of rows) expect(row.sky).toMatch(/linear-gradient/);
    expect(rows[0].body).toBe('sky-card-sun');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('the best run is kept as a ghost: the next attempt shows it where the run was at the same level time', async () => {
    const { page, errors } = await openTestPage(browser);
    const replay = readReplay('level-1') as Replay;
    const done = await page.evaluate((data) => window.eoe!.playReplay(data), replay);
    expect(done.screen).toBe('levelComplete');
    const saved = await page.evaluate(() => JSON.parse(localStorage.getItem('eoe.ghosts') ?? 'null'));
    expect(saved.data['level-1'].seconds).toBeCloseTo(done.elapsedSeconds, 6);
    const fresh = await page.evaluate(() => window.eoe!.loadLevel('level-1'));
    expect(fresh.ghost).toBeNull(); // nothing drawn yet
    // Two seconds in, standing still: the ghost is where the recorded run was after 240 ticks.
    await stepWith(page, 240);
    await page.evaluate(() => window.eoe!.render());
    const state = await gameState(page);
    const recorded = recordedState(parseReplay(replay), 239)!.position;
    console.log(
      `ghost at ${state.ghost!.map((v) => v.toFixed(3))}, the recorded run at ${recorded.map((v) => v.toFixed(3))}, the ball at ${state.ball!.position.map((v) => v.toFixed(3))}`,
    );
    expect(Math.hypot(...state.ghost!.map((v, a) => v - recorded[a]))).toBeLessThan(0.005);
    expect(Math.hypot(...state.ghost!.map((v, a) => v - state.ball!.position[a]))).toBeGreaterThan(1);
    // Hidden by the setting (from the next level start).
    // (Set in storage: nothing wrote the settings part yet, as no setting was changed.)
    await page.evaluate(() =>
      localStorage.setItem(
        'eoe.settings',
        JSON.stringify({ version: 2, data: { values: { showGhost: false }, changedAt: {} } }),
      ),
    );
    await page.reload();
    await page.waitForFunction(() => document.body.dataset.state === 'title');
    await page.evaluate(() => window.eoe!.loadLevel('level-1'));
    await stepWith(page, 240);
    await page.evaluate(() => window.eoe!.render());
    expect((await gameState(page)).ghost).toBeNull();
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('a broken level shows an error screen naming the file, the JSON path and the reason', async () => {
    const { page } = await openTestPage(browser);
    const broken = JSON.stringify({ schemaVersion: 1, id: 'broken', name: 'Broken', timeOfDay: 12 });
    const state = await page.evaluate(
      (text) => window.eoe!.loadLevelText(text, 'levels/broken.json'),
      broken,
    );
    expect(state.screen).toBe('error');
    await page.waitForSelector('#error-screen');
    const detail = (await page.locator('#error-detail').textContent()) ?? '';
    expect(detail).toContain('levels/broken.json');
    expect(detail).toMatch(/path: spawn/);
    expect(detail).toMatch(/reason: .+/);
    await page.context().close();
  });

  it('a gamepad (through DeviceSourceManager) drives the menus, rolls with the left stick, turns with RB', async () => {
    const context = await browser.newContext({ viewport: { width: 640, height: 400 } });
    await context.addInitScript(fakeGamepadScript);
    const page = await context.newPage();
    const errors = await collectErrors(page);
    await page.goto(`${inject('baseUrl')}?test`);
    await page.waitForFunction(() => document.body.dataset.state === 'title', undefined, {
      timeout: 120_000,
    });
    // D-pad down to "Level select", A to open it, A again on level 1.
    await setPadButton(page, 13, true);
    await setPadButton(page, 13, false);
    await setPadButton(page, 0, true);
    await setPadButton(page, 0, false);
    await page.waitForSelector('#level-select');
    await setPadButton(page, 0, true);
    await setPadButton(page, 0, false);
    await page.waitForFunction(() => window.eoe?.state().screen === 'playing', undefined, {
      timeout: 60_000,
    });
    const start = await gameState(page);

    await page.evaluate(() => ((window as unknown as { fakePad: { axes: number[] } }).fakePad.axes[1] = -1));
    await waitFrames(page, 3);
    const rolled = await page.evaluate(() => window.eoe!.step(120, { keyboard: true }));
    expect(rolled.ball!.position[2] - start.ball!.position[2]).toBeGreaterThan(1);
    await page.evaluate(() => ((window as unknown as { fakePad: { axes: number[] } }).fakePad.axes[1] = 0));

    await setPadButton(page, 5, true);
    const turned = await page.evaluate(() => window.eoe!.step(1, { keyboard: true }));
    await setPadButton(page, 5, false);
    expect(turned.viewHeading).toBe((start.viewHeading + 1) % 4);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('falls back to WebGL2 without WebGPU, and a replay still completes level 1', async () => {
    const { page, errors } = await openWebGl2Page(browser);
    const context = page.context();
    const boot = await page.evaluate(() => window.eoeBoot!);
    expect(boot.engine).toBe('webgl2');
    expect(boot.fallbackReason).toBeTruthy();
    expect(await page.locator('#engine-label').textContent()).toContain('WebGL2');
    const result = await page.evaluate((data) => window.eoe!.playReplay(data), readReplay('level-1'));
    expect(result.status).toBe('complete');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('without ?test the wall clock runs the game (the HUD timer advances)', async () => {
    const context = await browser.newContext({ viewport: { width: 640, height: 400 } });
    const page = await context.newPage();
    const errors = await collectErrors(page);
    await page.goto(inject('baseUrl'));
    await page.waitForFunction(() => document.body.dataset.state === 'title', undefined, {
      timeout: 120_000,
    });
    expect(await page.evaluate(() => 'eoe' in window)).toBe(false);
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => document.body.dataset.state === 'playing', undefined, {
      timeout: 60_000,
    });
    await page.waitForFunction(
      () => document.getElementById('hud-timer')?.textContent !== '0:00.00',
      undefined,
      {
        timeout: 60_000,
      },
    );
    expect(errors).toEqual([]);
    await context.close();
  });
});
