import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser } from 'playwright-core';
import { preview, type PreviewServer } from 'vite';
import { collectErrors, launchChromium } from '../../testing/chromium';

/**
 * Offline play. The test serves the production build (dist-test, built by global-setup) on a
 * port of its own, so its service worker lives on an origin no other test uses; loads the game
 * once and waits until the worker controls the page (it has precached the whole build by then);
 * stops the server, checks that nothing answers any more, and loads the game again.
 */
describe('offline after the first load (web app manifest + service worker)', () => {
  let browser: Browser;
  let server: PreviewServer | undefined;
  let url = '';
  beforeAll(async () => {
    browser = await launchChromium();
    server = await preview({
      logLevel: 'error',
      build: { outDir: 'dist-test' },
      preview: { host: '127.0.0.1', port: 0, strictPort: false },
    });
    const address = server.httpServer.address();
    if (!address || typeof address === 'string') throw new Error('no port');
    url = `http://127.0.0.1:${address.port}/`;
  });
  afterAll(async () => {
    await server?.close();
    await browser?.close();
  });

  it('installs a manifest and a service worker; with the server stopped the title and a level load', async () => {
    const context = await browser.newContext({ viewport: { width: 640, height: 400 } });
    const page = await context.newPage();
    const errors = await collectErrors(page);
    await page.goto(url);
    await page.waitForFunction(() => document.body.dataset.state === 'title', undefined, {
      timeout: 120_000,
    });
    const manifest = await page.evaluate(async () => {
      const link = document.querySelector<HTMLLinkElement>('link[rel="manifest"]');
      return link
        ? ((await (await fetch(link.href)).json()) as { name: string; icons: { sizes: string }[] })
        : null;
    });
    expect(manifest?.name).toBe('Edge of Equilibrium');
    expect(manifest?.icons.map((i) => i.sizes)).toEqual(expect.arrayContaining(['192x192', '512x512']));
    // Activated and in control: the precache (every chunk, the Havok wasm, the levels) is complete.
    const started = Date.now();
    await page.waitForFunction(() => navigator.serviceWorker?.controller?.state === 'activated', undefined, {
      timeout: 120_000,
    });
    const cached = await page.evaluate(async () => {
      const names = await caches.keys();
      const urls: string[] = [];
      for (const name of names) for (const r of await (await caches.open(name)).keys()) urls.push(r.url);
      return urls;
    });
    console.log(
      `service worker in control after ${Date.now() - started} ms; ${cached.length} files precached`,
    );
    expect(cached.some((u) => /HavokPhysics-.*\.wasm/.test(u))).toBe(true);
    expect(cached.some((u) => /\/assets\/main-.*\.js/.test(u))).toBe(true);

    // Stop the server, and make sure it is gone (no keep-alive socket left answering).
    (server!.httpServer as import('node:http').Server).closeAllConnections();
    await server!.close();
    server = undefined;
    await expect(fetch(url)).rejects.toThrow();

    await page.reload();
    await page.waitForFunction(
      () => document.body.dataset.state === 'title' && (window.eoeBoot?.framesRendered ?? 0) >= 1,
      undefined,
      { timeout: 120_000 },
    );
    expect(await page.locator('#title-screen').isVisible()).toBe(true);
    // Play, as a player would: level 1 (bundled level JSON, Havok wasm from the cache) starts.
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => document.body.dataset.state === 'playing', undefined, {
      timeout: 120_000,
    });

    // Another address of the same game, never loaded before, opens from the cache too. Leaving
    // the level cancels what it was still loading (its lazy shader chunks: ERR_ABORTED), which is
    // this navigation's doing, not a failed load.
    const leaving = errors.length;
    await page.goto(`${url}?test&water=analytic`);
    const kept = errors.splice(leaving).filter((e) => !e.includes('net::ERR_ABORTED'));
    errors.push(...kept);
    await page.waitForFunction(() => document.body.dataset.state === 'title', undefined, {
      timeout: 120_000,
    });
    const level = await page.evaluate(() => window.eoe!.loadLevel('level-2'));
    expect(level.screen).toBe('playing');
    expect(level.level).toBe('level-2');
    expect(level.ball).not.toBeNull();
    expect(errors).toEqual([]);
    await context.close();
  });
});
