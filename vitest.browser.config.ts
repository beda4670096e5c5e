import { defineConfig } from 'vitest/config';

// Browser tests: each file drives Debian's Chromium through playwright-core against the production
// build, served once by globalSetup. Two files run side by side: much of a file's time is page
// loads and waits rather than SwiftShader's rendering, and on the two-core machines the suite took
// 247 s so against 345 s one file at a time (with a replay recording beside both).
export default defineConfig({
  test: {
    include: ['tests/browser/**/*.test.ts'],
    environment: 'node',
    globalSetup: ['tests/browser/global-setup.ts'],
    testTimeout: 300_000,
    hookTimeout: 180_000,
    fileParallelism: true,
    maxWorkers: 2,
    pool: 'forks',
  },
});
