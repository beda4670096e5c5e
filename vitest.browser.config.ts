import { defineConfig } from 'vitest/config';

// Browser tests: each file drives Debian's Chromium through playwright-core against the production
// build, served once by globalSetup. Two files run side by side: much of a file's time is page
// loads and waits, not SwiftShader's rendering. Back to back on the two-core machine, the suite
// took 211 s this way and 260 s one file at a time.
export default defineConfig({
  test: {
    include: ['tests/browser/**/*.test.ts'],
    environment: 'node',
    globalSetup: ['tests/browser/global-setup.ts'],
    testTimeout: 480_000,
    hookTimeout: 180_000,
    fileParallelism: true,
    maxWorkers: 2,
    pool: 'forks',
  },
});
