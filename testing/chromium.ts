import { chromium, type Browser, type Page } from 'playwright-core';
import { mkdirSync } from 'node:fs';
import { dirname } from 'node:path';

/**
 * Flags for WebGPU through SwiftShader in headless Chromium. Without the
 * three Vulkan/ANGLE flags the WebGPU canvas loses its device right after the first frame.
 */
export const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--enable-unsafe-webgpu',
  '--use-angle=swiftshader',
  '--enable-features=Vulkan',
  '--use-vulkan=swiftshader',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
];

export async function launchChromium(): Promise<Browser> {
  return chromium.launch({
    executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
    headless: true,
    args: CHROMIUM_ARGS,
  });
}

/**
 * Runs in the page before its own scripts (an init script): every Content Security Policy
 * violation (a `securitypolicyviolation` event, at the document or any element) becomes a console
 * error, so collectErrors records it and the test fails.
 */
function reportPolicyViolations(): void {
  window.addEventListener(
    'securitypolicyviolation',
    (e) =>
      console.error(
        `CSP violation: ${e.effectiveDirective} blocked ${e.blockedURI || '(inline)'} at ${e.sourceFile || '?'}:${e.lineNumber}`,
      ),
    true,
  );
}

/**
 * Collects console errors, page errors, failed requests and Content Security Policy violations
 * so a test can assert there were none. Call it before the page's first `goto`.
 */
export async function collectErrors(page: Page): Promise<string[]> {
  const errors: string[] = [];
  await page.addInitScript(reportPolicyViolations);
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('response', (r) => {
    if (r.status() >= 400) errors.push(`http ${r.status()}: ${r.url()}`);
  });
  // A request that never got an answer (refused, blocked, cut off) is an error too, except an
  // object URL (blob:) the page revoked while it still loaded: the offline test's run has one.
  page.on('requestfailed', (r) => {
    const reason = r.failure()?.errorText ?? 'unknown';
    if (r.url().startsWith('blob:') && reason === 'net::ERR_ABORTED') return;
    errors.push(`request failed (${reason}): ${r.url()}`);
  });
  page.on('console', (m) => {
    if (m.type() === 'error' && !m.text().startsWith('Failed to load resource'))
      errors.push(`console: ${m.text()}`);
  });
  return errors;
}

export async function saveScreenshot(page: Page, path: string): Promise<Buffer> {
  mkdirSync(dirname(path), { recursive: true });
  return page.screenshot({ path });
}
