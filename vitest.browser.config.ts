import { defineConfig } from 'vitest/config';

// Browser tests: each file drives Debian's Chromium through playwright-core
// against a Vite dev server started in globalSetup. Run serially: SwiftShader
// is CPU-bound and the machines have two cores.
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
