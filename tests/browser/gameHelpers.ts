import { readdirSync, readFileSync } from 'node:fs';
import { inject } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { collectErrors } from './chromium';
import type { EoeState } from '../../src/app/testApi';

/** Level ids shipped in levels/, in unlock order (file-name order, as the game sorts them). */
export function shippedLevelIds(): string[] {
  return readdirSync('levels')
    .filter((f) => f.endsWith('.json'))
    .sort((a, b) => a.localeCompare(b, 'en', { numeric: true }))
    .map((f) => (JSON.parse(readFileSync(`levels/${f}`, 'utf8')) as { id: string }).id);
}

export function readReplay(levelId: string): unknown {
  return JSON.parse(readFileSync(`replays/${levelId}.json`, 'utf8'));
}

/**
 * Opens the game with `?test` (the wall clock does not advance the
 * simulation; `window.eoe.step` does) and waits for the title screen.
 * Each page gets a fresh localStorage (a new browser context).
 */
export async function openTestPage(
  browser: Browser,
  query = 'test',
): Promise<{ page: Page; errors: string[] }> {
  const context = await browser.newContext({ viewport: { width: 640, height: 400 } });
  const page = await context.newPage();
  const errors = collectErrors(page);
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
