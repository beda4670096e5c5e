import { defineConfig } from 'vitest/config';

// Browser tests: each file drives Debian's Chromium through playwright-core against the production
// build, served once by globalSetup. Run serially: SwiftShader is CPU-bound and the machines have
// two cores (two files at a time took 236 s on a clean clone, one at a time 208 s).
export default defineConfig({
  test: {
    include: ['tests/browser/**/*.test.ts'],
    environment: 'node',
    globalSetup: ['tests/browser/global-setup.ts'],
    testTimeout: 300_000,
    hookTimeout: 180_000,
    fileParallelism: false,
    pool: 'forks',
  },
});
