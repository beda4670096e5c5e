import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type { Browser } from 'playwright-core';
import { collectErrors, launchChromium, saveScreenshot } from '../../testing/chromium';
import { imageVariety } from './image';

describe('page boot (headless Chromium, WebGPU via SwiftShader)', () => {
  let browser: Browser;
  beforeAll(async () => {
    browser = await launchChromium();
  });
  afterAll(async () => {
    await browser?.close();
  });

  it('starts WebGPU on SwiftShader and renders a non-blank frame', async () => {
    const page = await browser.newPage({ viewport: { width: 640, height: 400 } });
    const errors = await collectErrors(page);
    await page.goto(inject('baseUrl'));
    await page.waitForFunction(() => (window.eoeBoot?.framesRendered ?? 0) >= 3, undefined, {
      timeout: 120_000,
    });
    const boot = await page.evaluate(() => window.eoeBoot!);
    expect(boot.engine).toBe('webgpu');
    expect(boot.adapter.toLowerCase()).toContain('swiftshader');
    expect(await page.locator('#engine-label').textContent()).toContain('WebGPU');

    const png = await saveScreenshot(page, 'test-results/screenshots/boot.png');
    const variety = imageVariety(png);
    // A blank or single-colour canvas has 1–2 colours and ~0 deviation; the scene has sky, stone, wood, water.
    expect(variety.distinctColours).toBeGreaterThan(8);
    expect(variety.lumaStdDev).toBeGreaterThan(5);
    expect(errors).toEqual([]);
  });
});
