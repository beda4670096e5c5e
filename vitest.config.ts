import { defineConfig } from 'vitest/config';

// Unit tests: Node only, no browser. Browser tests live in vitest.browser.config.ts.
export default defineConfig({
  test: {
    include: ['tests/unit/**/*.test.ts'],
    environment: 'node',
    testTimeout: 600_000,
    hookTimeout: 120_000,
    pool: 'forks',
    // Vitest's default is cores − 1: one worker on the 2-core CI machines, which ran the physics
    // files one after another (540 s); two run side by side.
    maxWorkers: 2,
  },
});
