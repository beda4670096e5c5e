import { readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type { Browser } from 'playwright-core';
import { collectErrors, launchChromium } from '../../testing/chromium';

/** The directives of a policy text, name → sources. */
function directives(policy: string): Map<string, string[]> {
  return new Map(
    policy
      .split(';')
      .map((d) => d.trim().split(/\s+/))
      .filter((d) => d[0])
      .map(([name, ...sources]) => [name, sources]),
  );
}

/** The policy of the build's meta tag in `file` (tests/browser/global-setup.ts builds into dist-test). */
function metaPolicy(file: string): string {
  const html = readFileSync(`dist-test/${file}`, 'utf8');
  const match = /<meta http-equiv="Content-Security-Policy" content="([^"]+)"/.exec(html);
  if (!match) throw new Error(`dist-test/${file} has no CSP meta tag`);
  // The tag must come before any script or stylesheet: a policy covers only what follows it.
  expect(html.indexOf(match[0])).toBeLessThan(html.search(/<script|<link rel="stylesheet"/));
  return match[1];
}

describe('Content Security Policy (headless Chromium against the build)', () => {
  let browser: Browser;
  beforeAll(async () => {
    browser = await launchChromium();
  });
  afterAll(async () => {
    await browser?.close();
  });

  it('the built pages carry the policy as a meta tag: own origin only, no eval, no inline script', () => {
    for (const file of ['index.html', 'fluid-check.html']) {
      const policy = directives(metaPolicy(file));
      expect(policy.get('default-src')).toEqual(["'self'"]);
      expect(policy.get('script-src')).toEqual(["'self'", "'wasm-unsafe-eval'"]);
      expect(policy.get('style-src')).toEqual(["'self'"]);
      expect(policy.get('object-src')).toEqual(["'none'"]);
      for (const sources of policy.values()) {
        expect(sources).not.toContain("'unsafe-eval'");
        expect(sources).not.toContain("'unsafe-inline'");
        expect(sources.some((s) => s === '*' || /^(https?:|data:)/.test(s))).toBe(false);
      }
    }
  });

  it('the preview server sends it as a header too; the game boots with no violation, an inline script is refused and reported, eval refused', async () => {
    const page = await browser.newPage({ viewport: { width: 320, height: 200 } });
    const errors = await collectErrors(page);
    const response = await page.goto(`${inject('baseUrl')}?test`);
    const header = directives(response!.headers()['content-security-policy'] ?? '');
    const meta = directives(metaPolicy('index.html'));
    expect(header.get('frame-ancestors')).toEqual(["'none'"]);
    header.delete('frame-ancestors');
    expect(header).toEqual(meta);
    await page.waitForFunction(() => document.body.dataset.state === 'title', undefined, {
      timeout: 120_000,
    });
    // Every browser test checks this: the game itself breaks no rule of the policy.
    expect(errors).toEqual([]);

    const refused = await page.evaluate(
      () =>
        new Promise<{ inlineRan: boolean; evalRefused: boolean }>((resolve) => {
          const script = document.createElement('script');
          script.textContent = 'window.inlineRan = true;';
          document.body.append(script);
          // From a timer, not from this evaluate call: DevTools' own evaluation may bypass the policy.
          setTimeout(() => {
            let evalRefused = false;
            try {
              new Function('return 1')();
            } catch (error) {
              evalRefused = error instanceof EvalError;
            }
            resolve({ inlineRan: (window as { inlineRan?: boolean }).inlineRan === true, evalRefused });
          }, 0);
        }),
    );
    expect(refused).toEqual({ inlineRan: false, evalRefused: true });
    // The refused inline script reached collectErrors as a violation event (the failure every test checks for).
    await expect
      .poll(() => errors.filter((e) => /CSP violation: script-src-elem blocked inline/.test(e)).length)
      .toBeGreaterThan(0);
    await page.close();
  });
});
