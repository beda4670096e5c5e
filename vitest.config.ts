import { defineConfig } from 'vitest/config';

// Unit tests: Node only, no browser. Browser tests live in vitest.browser.config.ts.
export default defineConfig({
  test: {
    include: ['tests/unit/**/*.test.ts'],
    environment: 'node',
    testTimeout: 600_000,
    hookTimeout: 120_000,
    pool: 'forks',
  },
});
