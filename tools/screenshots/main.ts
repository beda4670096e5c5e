import { mkdirSync, readFileSync, statSync } from 'node:fs';
import type { Browser, Page } from 'playwright-core';
import { launchChromium } from '../../testing/chromium';
import { shippedLevelIds } from '../../testing/shippedLevels';
import type { EoeState } from '../../src/app/testApi';
import { parseCli } from '../cli';
import { serveBuild } from '../servedBuild';
import { encodeShareFragment } from '../../src/editor/model/shareLink';

/**
 * `npm run screenshots`: the README's pictures, made from the game itself. Builds the game,
 * serves the build on a free loopback port, opens headless Chromium (WebGPU on SwiftShader, the
 * browser tests' flags) and, through the `?test` API, loads each level, lets it run a moment and
 * saves docs/screenshots/level-N.jpg; then a pool with a wooden ball in it, water.jpg; and the
 * title screen as a player first sees it (no `?test`: its own quality and the camera circling),
 * title.jpg; and the level editor holding level 2, opened from a shared link, editor.jpg. JPEG at quality 85: a PNG of these frames was 430–680 KB, too heavy for a README.
 */
const OUT = 'docs/screenshots';
const VIEWPORT = { width: 960, height: 540 };
/**
 * Ticks run before each picture (120 per second): the ball settles. A level with pools gets only
 * a couple (its water starts at rest anyway): SwiftShader runs their tens of thousands of
 * particles at seconds per tick.
 */
const SETTLE_TICKS = 90;
const SETTLE_TICKS_WITH_WATER = 2;
/** The pool picture: the ball has dropped in and the water has moved for about a second. */
const POOL_TICKS = 120;
const SIZE_WARNING_BYTES = 200 * 1024;
const JPEG_QUALITY = 85;

/** A 4 × 0.75 × 4 m pool (6,144 particles) in late-morning light; the wooden ball drops in and floats. */
const POOL_LEVEL = JSON.stringify({
  schemaVersion: 2,
  id: 'screenshot-pool',
  name: 'Pool',
  timeOfDay: 10,
  spawn: { position: [0.3, 1.2, 0.6], material: 'wood' },
  goal: { position: [0, 1, 60], size: [2, 2, 2] },
  killHeight: -10,
  medals: { gold: 10, silver: 20, bronze: 30 },
  elements: [
    { type: 'box', position: [0, -1, 0], size: [5, 0.5, 5] },
    { type: 'box', position: [0, -0.25, 2.25], size: [5, 1, 0.5] },
    { type: 'box', position: [0, -0.25, -2.25], size: [5, 1, 0.5] },
    { type: 'box', position: [2.25, -0.25, 0], size: [0.5, 1, 4] },
    { type: 'box', position: [-2.25, -0.25, 0], size: [0.5, 1, 4] },
    { type: 'water', position: [0, -0.375, 0], size: [4, 0.75, 4], spacing: 0.125 },
  ],
});

async function openGame(browser: Browser, url: string, query = '?test', frames = 1): Promise<Page> {
  const context = await browser.newContext({ viewport: VIEWPORT });
  const page = await context.newPage();
  page.on('pageerror', (e) => console.error(`  page error: ${e.message}`));
  await page.goto(`${url}${query}`);
  await page.waitForFunction(
    (n) => document.body.dataset.state === 'title' && (window.eoeBoot?.framesRendered ?? 0) >= n,
    frames,
    { timeout: 180_000 },
  );
  return page;
}

async function save(page: Page, path: string): Promise<void> {
  await page.screenshot({ path, type: 'jpeg', quality: JPEG_QUALITY });
  const bytes = statSync(path).size;
  const note = bytes > SIZE_WARNING_BYTES ? ` (over ${SIZE_WARNING_BYTES / 1024} KB)` : '';
  console.log(`${path}: ${(bytes / 1024).toFixed(0)} KB${note}`);
}

/** Steps in chunks (one evaluate never runs for long), draws, and saves the canvas. */
async function capture(page: Page, ticks: number, path: string): Promise<void> {
  let state: EoeState | undefined;
  for (let done = 0; done < ticks; done += 10)
    state = await page.evaluate((n) => window.eoe!.step(n), Math.min(10, ticks - done));
  if (state?.screen !== 'playing') throw new Error(`${path}: the level is on screen "${state?.screen}"`);
  // The level's name flashes over the middle for its first seconds: keep it out of the picture
  // (through the CSSOM: the Content Security Policy refuses an injected <style>).
  await page.evaluate(() =>
    document.getElementById('hud-message')?.style.setProperty('visibility', 'hidden'),
  );
  await page.evaluate(() => window.eoe!.render());
  await save(page, path);
}

async function main(): Promise<void> {
  console.log('building…');
  const served = await serveBuild('screenshots');
  const url = served.url;
  const browser = await launchChromium();
  try {
    mkdirSync(OUT, { recursive: true });
    const title = await openGame(browser, url, '', 3);
    await save(title, `${OUT}/title.jpg`);
    await title.context().close();
    for (const [index, id] of shippedLevelIds().entries()) {
      const page = await openGame(browser, url);
      const loaded = await page.evaluate((level) => window.eoe!.loadLevel(level), id);
      const ticks = loaded.water.length > 0 ? SETTLE_TICKS_WITH_WATER : SETTLE_TICKS;
      await capture(page, ticks, `${OUT}/level-${index + 1}.jpg`);
      await page.context().close();
    }
    const page = await openGame(browser, url);
    await page.evaluate((text) => window.eoe!.loadLevelText(text, 'levels/screenshot-pool.json'), POOL_LEVEL);
    await capture(page, POOL_TICKS, `${OUT}/water.jpg`);
    await page.context().close();
    // The editor as a shared link opens it: level 2 (bridges, gates, a lift) from the top.
    const link = await encodeShareFragment(JSON.parse(readFileSync('levels/level-2.json', 'utf8')));
    const editor = await (await browser.newContext({ viewport: VIEWPORT })).newPage();
    editor.on('pageerror', (e) => console.error(`  page error: ${e.message}`));
    await editor.goto(`${url}?test${link}`);
    await editor.waitForFunction(() => document.body.dataset.state === 'editor', undefined, {
      timeout: 180_000,
    });
    // Under ?test the page draws on its own about once a second: let a few frames of the editor land.
    const drawn = await editor.evaluate(() => window.eoeBoot?.framesRendered ?? 0);
    await editor.waitForFunction((n) => (window.eoeBoot?.framesRendered ?? 0) >= n + 2, drawn, {
      timeout: 60_000,
    });
    await save(editor, `${OUT}/editor.jpg`);
    await editor.context().close();
  } finally {
    await browser.close();
    await served.close();
  }
}

// No flags and no arguments: anything on the command line is an error, not silently ignored.
parseCli('usage: npm run screenshots', {});
main().then(
  () => process.exit(0),
  (error: unknown) => {
    console.error(error);
    process.exit(1);
  },
);
