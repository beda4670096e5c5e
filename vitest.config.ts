import { configDefaults, defineConfig } from 'vitest/config';
import suites from './tests/suites.json' with { type: 'json' };

// EOE_SUITE=full runs only the long files (tests/suites.json); by default every other one.
const full = Object.keys(suites.unit);
const files =
  process.env.EOE_SUITE === 'full'
    ? { include: full, exclude: [] }
    : { include: ['tests/unit/**/*.test.ts'], exclude: full };

// Unit tests: Node only, no browser. Browser tests live in vitest.browser.config.ts. The long
// physics files run only under EOE_SUITE=full (`npm run test:full`, tests/suites.json).
export default defineConfig({
  test: {
    // Builds the WASM fluid kernels (src/fluid/wasm) when missing or stale: `npx vitest run` needs them.
    globalSetup: ['scripts/build-wasm.mjs'],
    setupFiles: ['tests/fluidKernels.setup.ts'],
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
