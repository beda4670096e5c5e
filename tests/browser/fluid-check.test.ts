import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type { Browser } from 'playwright-core';
import { collectErrors, launchChromium } from '../../testing/chromium';

describe('the GPU fluid solver in the browser (navigator.gpu, SwiftShader)', () => {
  let browser: Browser;
  beforeAll(async () => {
    browser = await launchChromium();
  });
  afterAll(async () => {
    await browser?.close();
  });

  it('matches the CPU reference (on the WASM kernels): densities within 1e-4, positions after 100 steps within 0.1 × spacing', async () => {
    const page = await browser.newPage();
    const errors = await collectErrors(page);
    await page.goto(`${inject('baseUrl')}fluid-check.html`);
    await page.waitForFunction(() => window.fluidCheck !== undefined, undefined, { timeout: 180_000 });
    const report = await page.evaluate(() => window.fluidCheck!);
    expect(report.error).toBeUndefined();
    expect(report.adapter.toLowerCase()).toContain('swiftshader');
    // Its CPU reference runs on the WASM SIMD kernels (src/fluid/wasm) on the page's main thread.
    expect(report.cpuKernels).toBe('wasm');
    expect(report.particles).toBeGreaterThan(500);
    expect(report.maxDensityError).toBeLessThan(1e-4);
    expect(report.meanPositionDifferenceOverSpacing).toBeLessThan(0.1);
    // The fluid moved much farther than the tolerance, so agreeing is not trivial.
    expect(report.meanDisplacementOverSpacing).toBeGreaterThan(0.3);
    expect(report.nonFinite).toBe(0);
    expect(report.escaped).toBe(0);
    expect(errors).toEqual([]);
  });
});
