import { configDefaults, defineConfig } from 'vitest/config';
import { FULL_SUITE_UNIT, suiteFiles } from './tests/suites';

const files = suiteFiles(['tests/unit/**/*.test.ts'], FULL_SUITE_UNIT);

// Unit tests: Node only, no browser. Browser tests live in vitest.browser.config.ts. The long
// physics files run only under EOE_SUITE=full (`npm run test:full`, tests/suites.ts).
export default defineConfig({
  test: {
    include: files.include,
    exclude: [...configDefaults.exclude, ...files.exclude],
    environment: 'node',
    testTimeout: 600_000,
    hookTimeout: 120_000,
    pool: 'forks',
    // Vitest's default is cores − 1: one worker on the 2-core CI machines, which ran the physics
    // files one after another (540 s); two run side by side.
    maxWorkers: 2,
  },
});
