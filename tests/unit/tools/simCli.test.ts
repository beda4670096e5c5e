import { execFile } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { promisify } from 'node:util';
import { describe, expect, it } from 'vitest';

const run = promisify(execFile);
const dir = mkdtempSync(join(tmpdir(), 'eoe-sim-'));
const valid = {
  domain: { min: [0, 0, 0], max: [0.2, 0.2, 0.2] },
  spacing: 0.04,
  fluid: [{ min: [0, 0, 0], max: [0.2, 0.1, 0.2] }],
  duration: 0.02,
  recordEvery: 0.01,
  probes: { pressure: [[0.1, 0.02, 0.1]] },
};

function sceneFile(name: string, content: unknown): string {
  const path = join(dir, name);
  writeFileSync(path, typeof content === 'string' ? content : JSON.stringify(content));
  return path;
}

async function sim(...args: string[]): Promise<{ code: number; stdout: string; stderr: string }> {
  try {
    const { stdout, stderr } = await run(
      process.execPath,
      ['--import', 'tsx', 'tools/sim/main.ts', ...args],
      { timeout: 60_000 },
    );
    return { code: 0, stdout, stderr };
  } catch (e) {
    const err = e as { code: number; stdout: string; stderr: string };
    return { code: err.code, stdout: err.stdout, stderr: err.stderr };
  }
}

const badScenes: [string, string | object, RegExp][] = [
  ['unreadable', '', /missing\.json: cannot read the file: ENOENT/],
  ['bad-json.json', '{ "domain": ', /bad-json\.json: not valid JSON/],
  ['missing-field.json', { ...valid, domain: undefined }, /missing-field\.json: field domain: is required/],
  [
    'mistyped-field.json',
    { ...valid, spacing: 'fine' },
    /mistyped-field\.json: field spacing: expected a number/,
  ],
  [
    'mistyped-vector.json',
    { ...valid, fluid: [{ min: [0, 0], max: [1, 1, 1] }] },
    /mistyped-vector\.json: field fluid\[0\]\.min: expected an array of 3 numbers/,
  ],
  [
    'min-over-max.json',
    { ...valid, domain: { min: [0, 0.3, 0], max: [0.2, 0.2, 0.2] } },
    /min-over-max\.json: field domain\.min: min\[1\] = 0\.3 is not less than max\[1\] = 0\.2/,
  ],
  [
    'no-particles.json',
    { ...valid, fluid: [{ min: [5, 5, 5], max: [6, 6, 6] }] },
    /no-particles\.json: field fluid: the boxes hold no particle/,
  ],
  [
    'too-many.json',
    { ...valid, spacing: 1e-5 },
    /too-many\.json: field spacing: about .* particles exceed the memory budget/,
  ],
  [
    'unknown-param.json',
    { ...valid, params: { stifness: 3 } },
    /unknown-param\.json: field params: unknown field\(s\) "stifness"/,
  ],
  [
    'bad-body.json',
    { ...valid, bodies: [{ shape: 'sphere', radius: -1, density: 700, position: [0.1, 0.1, 0.1] }] },
    /bad-body\.json: field bodies\[0\]\.radius: must be greater than 0/,
  ],
  [
    'body-shape.json',
    { ...valid, bodies: [{ shape: 'cone', radius: 0.02, density: 700, position: [0.1, 0.1, 0.1] }] },
    /body-shape\.json: field bodies\[0\]\.shape: expected "shape": "sphere" or "box"/,
  ],
  [
    'body-outside.json',
    { ...valid, bodies: [{ shape: 'box', size: [0.02, 0.02, 0.02], density: 700, position: [1, 0.1, 0.1] }] },
    /body-outside\.json: field bodies\[0\]\.position: lies outside the domain/,
  ],
  [
    'bad-emitter.json',
    { ...valid, emitters: [{ position: [0.1, 0, 0.1], direction: [0, 0, 0], radius: 0.02, speed: 1 }] },
    /bad-emitter\.json: field emitters\[0\]\.direction: must not be the zero vector/,
  ],
  [
    'emitter-duty.json',
    {
      ...valid,
      emitters: [{ position: [0.1, 0, 0.1], direction: [0, 1, 0], radius: 0.02, speed: 1, duty: 2 }],
    },
    /emitter-duty\.json: field emitters\[0\]\.duty: must be at most 1/,
  ],
  [
    'bad-ramp.json',
    { ...valid, obstacles: [{ shape: 'ramp', from: [0, 0, 0], to: [0.1, 0.05, 0], width: 0.05 }] },
    /bad-ramp\.json: field obstacles\[0\]\.thickness: is required/,
  ],
  [
    'bad-open.json',
    { ...valid, domain: { ...valid.domain, open: ['top'] } },
    /bad-open\.json: field domain\.open\[0\]: expected one of -x, \+x, -y, \+y, -z, \+z/,
  ],
];

describe('npm run sim (CLI)', () => {
  it.each(badScenes)(
    '%s: one line naming the file, the field and the reason, exit code 2',
    async (name, content, message) => {
      const path = name === 'unreadable' ? join(dir, 'missing.json') : sceneFile(name, content);
      const { code, stdout, stderr } = await sim(path);
      expect(code).toBe(2);
      expect(stdout).toBe('');
      const lines = stderr.trim().split('\n');
      expect(lines).toHaveLength(1);
      expect(lines[0]).toMatch(/^error: /);
      expect(lines[0]).toMatch(message);
      expect(stderr).not.toMatch(/\n\s+at /); // no stack trace
    },
  );

  it('runs a valid scene and writes the documented result fields', async () => {
    const out = join(dir, 'result.json');
    const { code } = await sim(sceneFile('valid.json', valid), '--out', out);
    expect(code).toBe(0);
    const result = JSON.parse(readFileSync(out, 'utf8'));
    for (const key of [
      'particleCount',
      'steps',
      'wallSeconds',
      'nsPerParticleStep',
      'series',
      'nonFinite',
      'escaped',
    ])
      expect(result).toHaveProperty(key);
    for (const key of ['t', 'frontX', 'kineticEnergy', 'densityErrorMax', 'densityErrorMean', 'pressure'])
      expect(result.series).toHaveProperty(key);
    expect(result.series.t).toHaveLength(3);
    expect(result.series.pressure).toHaveLength(1);
    expect(result.particleCount).toBeGreaterThan(0);
    expect(result.nonFinite).toBe(0);
  });

  it('reads bodies and emitters; the result has series.bodies, particleCount and frontX99 per record', async () => {
    const out = join(dir, 'bodies.json');
    const scene = {
      ...valid,
      bodies: [{ shape: 'sphere', radius: 0.04, density: 700, position: [0.1, 0.12, 0.1] }],
      emitters: [{ position: [0.1, 0, 0.1], direction: [0, 1, 0], radius: 0.03, speed: 1 }],
    };
    const { code } = await sim(sceneFile('with-bodies.json', scene), '--out', out);
    expect(code).toBe(0);
    const { series } = JSON.parse(readFileSync(out, 'utf8'));
    expect(series.bodies).toHaveLength(1);
    for (const key of ['position', 'velocity', 'force', 'torque'])
      expect(series.bodies[0][key]).toHaveLength(3);
    expect(new Set(series.particleCount).size).toBe(1);
    expect(series.frontX99).toHaveLength(3);
  });

  it('the GPU solver refuses an emitter without a sink box with exit code 2, naming the field', async () => {
    const scene = {
      ...valid,
      emitters: [{ position: [0.1, 0, 0.1], direction: [0, 1, 0], radius: 0.03, speed: 1 }],
    };
    const { code, stderr } = await sim(
      sceneFile('gpu-emitters.json', scene),
      '--solver',
      'gpu',
      '--adapter',
      'swiftshader',
    );
    expect(code).toBe(2);
    expect(stderr.trim()).toMatch(/^error: .*gpu-emitters\.json: field emitters\[0\]\.sink: .*sink box/);
  });
});
