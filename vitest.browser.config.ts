import { configDefaults, defineConfig } from 'vitest/config';
import suites from './tests/suites.json' with { type: 'json' };

// EOE_SUITE=full runs only the long files (tests/suites.json); by default every other one.
const full = Object.keys(suites.browser);
const files =
  process.env.EOE_SUITE === 'full'
    ? { include: full, exclude: [] }
    : { include: ['tests/browser/**/*.test.ts'], exclude: full };

// Browser tests: each file drives Debian's Chromium through playwright-core against the production
// build, served once by globalSetup. Two files run side by side: much of a file's time is page
// loads and waits, not SwiftShader's rendering. Back to back on the two-core machine, the suite
// took 211 s this way and 260 s one file at a time. The GPU pools' file runs only under EOE_SUITE=full
// (`npm run test:full`, tests/suites.json).
export default defineConfig({
  test: {
    include: files.include,
    exclude: [...configDefaults.exclude, ...files.exclude],
    environment: 'node',
    // The WASM fluid kernels (src/fluid/wasm) first, when missing or stale: the build imports them.
    globalSetup: ['scripts/build-wasm.mjs', 'tests/browser/global-setup.ts'],
    testTimeout: 480_000,
    hookTimeout: 180_000,
    fileParallelism: true,
    maxWorkers: 2,
    pool: 'forks',
  },
});
