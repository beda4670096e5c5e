import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type { Browser } from 'playwright-core';
import { collectErrors, launchChromium } from '../../testing/chromium';

describe('the WASM SIMD fluid kernels in a page (src/fluid/wasm)', () => {
  let browser: Browser;
  beforeAll(async () => {
    browser = await launchChromium();
  });
  afterAll(async () => {
    await browser?.close();
  });

  it("fluid-check.html's CPU solver runs on them on the page's main thread", async () => {
    const page = await browser.newPage();
    const errors = collectErrors(page);
    await page.goto(`${inject('baseUrl')}fluid-check.html`);
    await page.waitForFunction(() => window.fluidCheck !== undefined, undefined, { timeout: 180_000 });
    const report = await page.evaluate(() => window.fluidCheck!);
    expect(report.error).toBeUndefined();
    expect(report.cpuKernels).toBe('wasm');
    expect(report.maxDensityError).toBeLessThan(1e-4);
    expect(errors).toEqual([]);
  });
});
