/**
 * Which test files run where. `npm test` runs every file but these, so it answers in minutes;
 * `npm run test:full` runs these, then the levels' routes on SPH water, and `.ci/run` runs both,
 * so no test is lost. Each file here took 40 s or more on the 2-core machine (the durations beside
 * them, from vitest's own record, contended): full-size tanks, pools stepped for seconds, the GPU
 * solver on SwiftShader. Smaller versions of what they prove belong in `npm test` (issue 18).
 */
export const FULL_SUITE_UNIT = [
  'tests/unit/water/coupling.test.ts', // 238 s: 20 s of game coupling against lock-step
  'tests/unit/fluid/bodies.test.ts', // 214 s
  'tests/unit/fluid/archimedes.test.ts', // 162 s
  'tests/unit/fluid/hydrostaticWidths.test.ts', // 161 s
  'tests/unit/water/ballInPool.test.ts', // 155 s
  'tests/unit/fluid/gpu/physics.test.ts', // 138 s
  'tests/unit/fluid/gpu/hydrostaticWide.test.ts', // 135 s
  'tests/unit/water/level3Geyser.test.ts', // 125 s
  'tests/unit/water/level3Ditch.test.ts', // 108 s
  'tests/unit/fluid/archimedesDense.test.ts', // 98 s
  'tests/unit/fluid/emitters.test.ts', // 82 s
  'tests/unit/fluid/gpu/scale.test.ts', // 82 s
  'tests/unit/water/gpuPool.test.ts', // 71 s
  'tests/unit/fluid/gpu/bodies.test.ts', // 69 s
  'tests/unit/water/pushBoxInPool.test.ts', // 57 s
  'tests/unit/fluid/hydrostatics.test.ts', // 48 s
  'tests/unit/water/splash.test.ts', // 45 s
  'tests/unit/fluid/gpu/diffuse.test.ts', // 41 s
  'tests/unit/fluid/damBreak.test.ts', // 41 s
];

export const FULL_SUITE_BROWSER = [
  'tests/browser/game-water.test.ts', // 724 s: GPU pools in the page, the energy test among them
];

/** The files a config runs: the full suite's under EOE_SUITE=full, everything else by default. */
export function suiteFiles(all: string[], full: string[]): { include: string[]; exclude: string[] } {
  return process.env.EOE_SUITE === 'full' ? { include: full, exclude: [] } : { include: all, exclude: full };
}
