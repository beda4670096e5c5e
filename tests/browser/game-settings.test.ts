import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type { Browser } from 'playwright-core';
import { collectErrors, launchChromium } from '../../testing/chromium';
import { gameState, openTestPage, stepWith } from './gameHelpers';
import type { Page } from 'playwright-core';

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
    // Bounded: level 1's first checkpoint is about 4 s of rolling ahead; 40 × 30 ticks is 10 s.
    for (let chunk = 0; s.activeCheckpoint !== 'cp-1'; chunk++) {
      if (chunk === 40)
        throw new Error(`no checkpoint after 10 s of rolling forward: ${JSON.stringify(s.ball)}`);
      s = await stepWith(page, 30, { moveY: 1 });
    }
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
    expect(saved).toMatchObject({ version: 2, data: { values: { restartFromCheckpoint: false } } });

    s = await stepWith(page, 120, { moveY: 1 });
    const before = s.ball!.position[2];
    expect(before).toBeGreaterThan(27);
    await page.keyboard.press('KeyR');
    s = await page.evaluate(() => window.eoe!.step(2, { keyboard: true }));
    expect(s.ball!.position[2]).toBeGreaterThan(before - 0.2);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('every setting is in the menu; several changed there survive a reload and apply to play', async () => {
    const { page, errors } = await openTestPage(browser);
    const label = (id: string) => page.locator(`[data-id="${id}"]`).textContent();
    const press = async (id: string, ...keys: string[]) => {
      await page.focus(`[data-id="${id}"]`);
      for (const key of keys) await page.keyboard.press(key);
    };
    await openSettingsFromTitle(page);
    // Every row: 15 values, 9 key bindings, reset keys, back.
    const ids = await page
      .locator('#settings [data-id]')
      .evaluateAll((els) => els.map((e) => (e as HTMLElement).dataset.id));
    for (const id of [
      'toggle-unlock-all',
      'cycle-preset',
      'cycle-water-quality',
      'cycle-water-render',
      'toggle-shadows',
      'cycle-trees',
      'toggle-post',
      'cycle-music-volume',
      'cycle-volume',
      'cycle-sensitivity',
      'toggle-invert-x',
      'toggle-invert-y',
      'toggle-reduced-motion',
      'bind-forward',
      'bind-pause',
    ])
      expect(ids).toContain(id);
    expect(ids).toHaveLength(26);

    await press('cycle-preset', 'Enter', 'Enter'); // medium → high → low
    expect(await label('cycle-preset')).toBe('Quality preset: low');
    // Low draws the cheaper surface; particles are a debug view.
    expect(await label('cycle-water-render')).toContain('surface');
    expect(await label('toggle-shadows')).toContain('off');
    await press('toggle-shadows', 'Enter'); // one field on its own: the preset reads "changed"
    expect(await label('cycle-preset')).toContain('changed');
    await press('cycle-music-volume', 'ArrowLeft'); // 70 % → 60 %
    await press('cycle-sensitivity', 'ArrowRight'); // 1× → 1.5×
    await press('toggle-invert-x', 'Enter');
    await press('toggle-reduced-motion', 'Enter');
    await press('bind-restart', 'Enter');
    expect(await label('bind-restart')).toContain('press a key');
    await page.keyboard.press('KeyT');
    await press('bind-forward', 'Enter');
    await page.keyboard.press('KeyS'); // "back" has S: the two swap
    expect(await page.locator('#settings-note').textContent()).toContain('Roll back takes W');
    await press('bind-turnLeft', 'Enter');
    await page.keyboard.press('Escape'); // cancels the capture, stays on the screen
    expect(await page.locator('#settings').count()).toBe(1);
    expect(await label('bind-turnLeft')).toBe('Turn the view left: Q');

    const expected = {
      graphicsQuality: 'low',
      waterQuality: 'low',
      waterRender: 'surface',
      shadows: true,
      trees: 'few',
      postProcess: false,
      musicVolume: 0.6,
      cameraSensitivity: 1.5,
      invertCameraX: true,
      reducedMotion: true,
      keyBindings: { restart: 'KeyT', forward: 'KeyS', back: 'KeyW', turnLeft: 'KeyQ' },
    };
    const saved = () => page.evaluate(() => JSON.parse(localStorage.getItem('eoe.settings') ?? 'null'));
    expect(await saved()).toMatchObject({ version: 2, data: { values: expected } });

    await page.reload();
    await page.waitForFunction(() => document.body.dataset.state === 'title');
    expect(await saved()).toMatchObject({ version: 2, data: { values: expected } });
    await openSettingsFromTitle(page);
    const after = {
      'cycle-preset': 'Quality preset: low (changed below)',
      'cycle-water-quality': 'Water particles: low',
      'cycle-water-render': 'Water drawn as: surface',
      'toggle-shadows': 'Shadows: on',
      'cycle-trees': 'Trees: few',
      'toggle-post': 'Post-processing (bloom, haze): off',
      'cycle-music-volume': 'Music volume: 60%',
      'cycle-volume': 'Effects volume: 80%',
      'cycle-sensitivity': 'Camera sensitivity: 1.5×',
      'toggle-invert-x': 'Invert camera turn (X): on',
      'toggle-reduced-motion': 'Reduced motion: on',
      'bind-restart': 'Back to the checkpoint: T',
      'bind-forward': 'Roll forward: S',
      'bind-back': 'Roll back: W',
    };
    for (const [id, text] of Object.entries(after)) expect(await label(id)).toContain(text);
    await page.keyboard.press('Escape');
    await page.waitForSelector('#title-screen');

    // Applied to play: S now rolls forward (+z), and E (inverted X) turns the view left.
    const start = await page.evaluate(() => window.eoe!.loadLevel('level-1'));
    await page.keyboard.down('KeyS');
    let s = await page.evaluate(() => window.eoe!.step(120, { keyboard: true }));
    await page.keyboard.up('KeyS');
    console.log(
      `S held 1 s: ball z ${start.ball!.position[2].toFixed(2)} → ${s.ball!.position[2].toFixed(2)}`,
    );
    expect(s.ball!.position[2]).toBeGreaterThan(start.ball!.position[2] + 0.5);
    await page.keyboard.press('KeyE');
    s = await page.evaluate(() => window.eoe!.step(2, { keyboard: true }));
    expect(s.viewHeading).toBe(3);
    expect((await gameState(page)).screen).toBe('playing');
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
    const errors = await collectErrors(page);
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
    expect(progress).toMatchObject({ version: 2, data: { unlocked: ['level-1'] } });
    // The reset is logged as a warning, not an error: nothing crashed.
    expect(errors).toEqual([]);
    await context.close();
  });
});

async function openSettingsFromTitle(page: Page): Promise<void> {
  await page.click('#title-screen [data-id="settings"]');
  await page.waitForSelector('#settings');
}
