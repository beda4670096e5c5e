import { readFileSync } from 'node:fs';
import { inject } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { collectErrors } from '../../testing/chromium';
import type { EoeState } from '../../src/app/testApi';

export { shippedLevelIds } from '../../testing/shippedLevels';

export function readReplay(levelId: string): unknown {
  return JSON.parse(readFileSync(`replays/${levelId}.json`, 'utf8'));
}

/**
 * The cheapest look, for tests whose subject is not the look (SwiftShader draws every frame on the
 * CPU beside the simulation): no trees, shadows or post-process, the water as particles.
 */
export const LIGHT_LOOK = {
  trees: 'off',
  shadows: false,
  postProcess: false,
  waterRender: 'particles',
} as const;

/**
 * Opens the game with `?test` (the wall clock does not advance the
 * simulation; `window.eoe.step` does) and waits for the title screen.
 * Each page gets a fresh localStorage (a new browser context).
 */
export async function openTestPage(
  browser: Browser,
  query = 'test',
  /** Saved settings the page starts with (the rest at their defaults), e.g. LIGHT_LOOK. */
  settings?: Record<string, unknown>,
  /** A script that runs in the page before its own (e.g. the soak's GPU tally). */
  initScript?: string,
): Promise<{ page: Page; errors: string[] }> {
  const context = await browser.newContext({ viewport: { width: 640, height: 400 } });
  if (settings)
    await context.addInitScript(
      (data) => localStorage.setItem('eoe.settings', JSON.stringify({ version: 1, data })),
      settings,
    );
  if (initScript) await context.addInitScript({ content: initScript });
  const page = await context.newPage();
  const errors = await collectErrors(page);
  await page.goto(`${inject('baseUrl')}?${query}`);
  await page.waitForFunction(
    () => document.body.dataset.state === 'title' && (window.eoeBoot?.framesRendered ?? 0) >= 1,
    undefined,
    {
      timeout: 120_000,
    },
  );
  return { page, errors };
}

/** Opens the game with `?test` in a page whose `navigator.gpu` is gone: Babylon falls back to WebGL2. */
export async function openWebGl2Page(browser: Browser): Promise<{ page: Page; errors: string[] }> {
  const context = await browser.newContext({ viewport: { width: 640, height: 400 } });
  await context.addInitScript(() => Object.defineProperty(navigator, 'gpu', { value: undefined }));
  const page = await context.newPage();
  const errors = await collectErrors(page);
  await page.goto(`${inject('baseUrl')}?test`);
  await page.waitForFunction(() => document.body.dataset.state === 'title', undefined, {
    timeout: 120_000,
  });
  return { page, errors };
}

export function gameState(page: Page): Promise<EoeState> {
  return page.evaluate(() => window.eoe!.state());
}

/** Steps `ticks` fixed steps with a held input, in chunks so one evaluate never runs for long. */
export async function stepWith(
  page: Page,
  ticks: number,
  input: Record<string, unknown> = {},
): Promise<EoeState> {
  return page.evaluate(
    ({ ticks, input }) => {
      window.eoe!.setInput({ moveX: 0, moveY: 0, raiseView: false, ...input });
      return window.eoe!.step(ticks);
    },
    { ticks, input },
  );
}

/**
 * Replaces navigator.getGamepads with one fake standard-mapping Xbox pad,
 * `window.fakePad`, whose buttons and axes a test sets (Babylon's
 * DeviceSourceManager polls it like a real one).
 */
export function fakeGamepadScript(): void {
  const buttons = Array.from({ length: 17 }, () => ({ pressed: false, touched: false, value: 0 }));
  const pad = {
    id: 'Xbox 360 Controller (XInput STANDARD GAMEPAD)',
    index: 0,
    connected: true,
    mapping: 'standard',
    timestamp: 0,
    axes: [0, 0, 0, 0],
    buttons,
    vibrationActuator: null,
  };
  (window as unknown as { fakePad: typeof pad }).fakePad = pad;
  Object.defineProperty(navigator, 'getGamepads', { value: () => [pad, null, null, null] });
}

/** Presses or releases a fake pad button, then waits for a few animation frames so the page polls it. */
export async function setPadButton(page: Page, index: number, down: boolean): Promise<void> {
  await page.evaluate(
    ({ index, down }) => {
      const pad = (window as unknown as { fakePad: { buttons: { pressed: boolean; value: number }[] } })
        .fakePad;
      pad.buttons[index].pressed = down;
      pad.buttons[index].value = down ? 1 : 0;
    },
    { index, down },
  );
  await waitFrames(page, 3);
}

export function waitFrames(page: Page, frames: number): Promise<void> {
  return page.evaluate(
    (n) =>
      new Promise<void>((resolve) => {
        let left = n;
        const next = () => (--left <= 0 ? resolve() : requestAnimationFrame(next));
        requestAnimationFrame(next);
      }),
    frames,
  );
}
