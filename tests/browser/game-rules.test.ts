import { afterAll, afterEach, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { readFileSync } from 'node:fs';
import { launchChromium } from '../../testing/chromium';
import { decodePng } from './image';
import { gameState, openTestPage, stepWith, LIGHT_LOOK } from './gameHelpers';
import type { EoeState } from '../../src/app/testApi';

/** Steps in chunks with a held input until `done` holds, or fails after `maxTicks`. */
async function stepUntil(
  page: Page,
  input: Record<string, unknown>,
  done: (s: EoeState) => boolean,
  maxTicks: number,
): Promise<EoeState> {
  let state = await stepWith(page, 0, input);
  for (let ticks = 0; ticks < maxTicks && !done(state); ticks += 30) state = await stepWith(page, 30, input);
  if (!done(state)) throw new Error(`condition not met after ${maxTicks} ticks: ${JSON.stringify(state)}`);
  return state;
}

/** Mean colour of a small patch where the follow camera keeps the ball (just below the centre). */
function ballColour(png: Buffer): { r: number; g: number; b: number } {
  const { width, height, channels, pixels } = decodePng(png);
  const cx = Math.round(width / 2);
  const cy = Math.round(height * 0.54);
  const sum = { r: 0, g: 0, b: 0 };
  let n = 0;
  for (let y = cy - 4; y <= cy + 4; y++)
    for (let x = cx - 4; x <= cx + 4; x++) {
      const i = (y * width + x) * channels;
      sum.r += pixels[i];
      sum.g += pixels[i + 1];
      sum.b += pixels[i + 2];
      n++;
    }
  return { r: sum.r / n, g: sum.g / n, b: sum.b / n };
}

describe('rules seen from the page', () => {
  let browser: Browser;
  let page: Page;
  let errors: string[];
  // Every test: the page logged no error, failed no request, threw nothing.
  afterEach(() => expect(errors).toEqual([]));
  beforeAll(async () => {
    browser = await launchChromium();
    // The paper-water fixture's 72 m³ pool is 30k particles: too slow for SPH on SwiftShader in CI.
    // Paper meeting SPH water is tested in Node (tests/unit/water/ballInPool.test.ts).
    ({ page, errors } = await openTestPage(browser, 'test&water=analytic', LIGHT_LOOK));
  });
  afterAll(async () => {
    await browser?.close();
  });

  it('level 1: a deliberate fall costs a life and respawns at the checkpoint', async () => {
    const loaded = await page.evaluate(() => window.eoe!.loadLevel('level-1'));
    expect(loaded.lives).toBe(3);
    // Roll straight ahead along the path to the checkpoint at z = 26.
    const atCheckpoint = await stepUntil(page, { moveY: 1 }, (s) => s.activeCheckpoint === 'cp-1', 1800);
    expect(atCheckpoint.lives).toBe(3);
    // Brake and steer off the right edge of the path.
    const fell = await stepUntil(page, { moveX: 1, moveY: -1 }, (s) => s.lives < 3, 1800);
    expect(fell.lives).toBe(2);
    const respawned = await stepUntil(page, {}, (s) => s.status === 'playing', 600);
    await page.evaluate(() => window.eoe!.step(5));
    const after = await stepWith(page, 1, {});
    expect(after.activeCheckpoint).toBe('cp-1');
    expect(after.lives).toBe(2);
    expect(Math.abs(after.ball!.position[0] - 0)).toBeLessThan(0.3);
    expect(Math.abs(after.ball!.position[2] - 26)).toBeLessThan(0.3);
    expect(respawned.material).toBe('wood');
    const sounds = await page.evaluate(() => window.eoe!.sounds());
    expect(sounds).toContain('checkpoint');
    expect(sounds).toContain('life-lost');
    expect(await page.locator('#hud-lives').textContent()).toContain('2');
  });

  it('game over after the last life; the level then restarts from the spawn with checkpoints reset', async () => {
    const loaded = await page.evaluate(() => window.eoe!.loadLevel('level-1'));
    await stepUntil(page, { moveY: 1 }, (s) => s.activeCheckpoint === 'cp-1', 1800);
    for (const livesLeft of [2, 1]) {
      await stepUntil(page, { moveX: 1, moveY: -1 }, (s) => s.lives === livesLeft, 1800);
      await stepUntil(page, {}, (s) => s.status === 'playing', 600);
    }
    const over = await stepUntil(page, { moveX: 1, moveY: -1 }, (s) => s.status === 'gameOver', 1800);
    expect(over.screen).toBe('gameOver');
    await page.waitForSelector('#game-over');
    // "Try again" (focused) restarts at once instead of after the few seconds' wait.
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => window.eoe?.state().screen === 'playing');
    const restarted = await gameState(page);
    expect(restarted.lives).toBe(3);
    expect(restarted.activeCheckpoint).toBeNull();
    expect(restarted.ball!.position[2]).toBeCloseTo(loaded.ball!.position[2], 0);
  });

  it('a switcher changes the material, with a sound and the HUD showing it', async () => {
    const text = readFileSync('tests/browser/fixtures/mini-level.json', 'utf8');
    await page.evaluate((t) => window.eoe!.loadLevelText(t, 'levels/mini.json'), text);
    const switched = await stepUntil(page, { moveY: 1 }, (s) => s.material === 'rubber', 1200);
    expect(switched.material).toBe('rubber');
    expect(await page.evaluate(() => window.eoe!.sounds())).toContain('material-rubber');
    expect(await page.locator('#hud-material').textContent()).toBe('rubber');
  });

  it('the switch is visible: the ball on screen turns from wood brown to rubber red', async () => {
    const text = readFileSync('tests/browser/fixtures/mini-level.json', 'utf8');
    await page.evaluate((t) => window.eoe!.loadLevelText(t, 'levels/mini.json'), text);
    await stepWith(page, 10, {});
    await page.evaluate(() => window.eoe!.render());
    const before = ballColour(await page.screenshot());
    await stepUntil(page, { moveY: 1 }, (s) => s.material === 'rubber', 1200);
    await stepWith(page, 60, {}); // roll on a little, away from the switcher's glass
    await page.waitForTimeout(700); // the burst around the ball fades in 0.6 s of wall time
    await page.evaluate(() => window.eoe!.render());
    const after = ballColour(await page.screenshot());
    // Wood is brown (green about 2/3 of red), rubber is red (green well under half of red).
    expect(before.g / before.r).toBeGreaterThan(0.5);
    expect(after.g / after.r).toBeLessThan(0.4);
  });

  it('paper in water fades out, then a life is lost and the ball respawns as the spawn material', async () => {
    const text = readFileSync('tests/browser/fixtures/paper-water.json', 'utf8');
    await page.evaluate((t) => window.eoe!.loadLevelText(t, 'levels/paper-water.json'), text);
    await stepUntil(page, { moveY: 1 }, (s) => s.material === 'paper', 600);
    const fading = await stepUntil(page, { moveY: 1 }, (s) => s.status === 'dying', 1200);
    const faded = await stepWith(page, 60, {});
    expect(faded.ball!.opacity).toBeLessThan(fading.ball!.opacity);
    const lost = await stepUntil(page, {}, (s) => s.lives === 2 && s.status === 'playing', 600);
    expect(lost.material).toBe('wood');
    expect(lost.ball!.opacity).toBe(1);
    expect(lost.ball!.position[2]).toBeCloseTo(0, 0);
    const sounds = await page.evaluate(() => window.eoe!.sounds());
    expect(sounds).toEqual(expect.arrayContaining(['material-paper', 'dissolve', 'life-lost']));
  });
});
