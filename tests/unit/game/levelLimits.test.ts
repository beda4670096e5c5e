import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  MAX_ELEMENTS,
  MAX_LEVEL_CHARS,
  MAX_NAME_LENGTH,
  MAX_NESTING,
  MAX_POOL_PARTICLES,
  WORLD_BOUND,
} from '../../../src/game/levels/levelLimits';
import { LevelError, parseLevel } from '../../../src/game/levels/parseLevel';
import { poolScenes } from '../../../src/game/water/poolScene';
import { insideBox } from '../../../src/core/box';
import { QUALITIES } from '../../../src/core/quality';
import { levelJson } from './testLevels';

const box = (x = 0) => ({ type: 'box', position: [x, -0.5, 0], size: [1, 1, 1] });
const pool = { type: 'water', position: [0, -1, 0], size: [4, 1, 4] };

/** The LevelError parseLevel throws, and how long it took to say so. */
function rejection(json: unknown, file = 'player.json'): { error: LevelError; ms: number } {
  const start = performance.now();
  try {
    parseLevel(json, file);
  } catch (error) {
    const ms = performance.now() - start;
    expect(error).toBeInstanceOf(LevelError);
    return { error: error as LevelError, ms };
  }
  throw new Error('expected parseLevel to refuse the level');
}

describe('a level too big to read', () => {
  // 120,000 boxes as a player's editor wrote them, indented: 7.8 MB. Unlimited, the same text took
  // 0.6 s to parse and validate here before the game began building 120,000 bodies (over 30 s).
  const boxes = Array.from({ length: 120_000 }, (_, i) => ({
    type: 'box',
    position: [i % 300, -0.5, Math.floor(i / 300)],
    size: [1, 1, 1],
  }));
  // One box a line, with a space after each colon and comma.
  const lines = boxes.map((b) => JSON.stringify(b).replace(/([:,])/g, '$1 '));
  const text = JSON.stringify(levelJson()).replace('"elements":[]', `"elements": [\n${lines.join(',\n')}\n]`);

  it('a 7.8 MB file is refused by its length, before it is parsed', () => {
    expect(text.length).toBeGreaterThan(7.5e6);
    const { error, ms } = rejection(text, 'imports/huge.json');
    expect(error.file).toBe('imports/huge.json');
    expect(error.path).toBe('(root)');
    expect(error.reason).toMatch(
      /the file has 7,\d{3},\d{3} characters \(7\.\d MB\); a level may have at most 1,000,000/,
    );
    // Refused by its length alone (well under the 0.6 s a parse took, with a margin for a busy machine).
    expect(ms).toBeLessThan(100);
  });

  it('the same level handed over parsed is refused at its element list, without visiting the boxes', () => {
    const { error, ms } = rejection(levelJson(boxes));
    expect(error.path).toBe('elements');
    expect(error.reason).toBe('120,000 items; at most 2,000');
    expect(ms).toBeLessThan(100);
  });

  it('a 3 MB name is refused, as text and as a parsed value', () => {
    const level = levelJson([box()], { name: 'x'.repeat(3_000_000) });
    expect(rejection(JSON.stringify(level)).error.reason).toMatch(/3,000,\d{3} characters \(3\.0 MB\)/);
    const parsed = rejection(level).error;
    expect(parsed.path).toBe('name');
    expect(parsed.reason).toBe('a string of 3,000,000 characters; at most 256');
  });

  it('a level just under 1 MB parses; just over, it is refused', () => {
    const under = JSON.stringify(levelJson([box()]));
    const padded = (n: number) => under.replace('"elements"', `${' '.repeat(n - under.length)}"elements"`);
    expect(parseLevel(padded(MAX_LEVEL_CHARS), 'edge.json').elements).toHaveLength(1);
    expect(rejection(padded(MAX_LEVEL_CHARS + 1)).error.reason).toMatch(/1,000,001 characters/);
  });

  it('a parsed value of more than 1 MB of JSON is refused by a walk that stops at the limit', () => {
    // 400 strings of 250 characters in each of 20 extra keys' arrays: ~2 MB, every string within its own limit.
    const bulky = levelJson([box()], {
      ...Object.fromEntries(
        Array.from({ length: 20 }, (_, k) => [`pad${k}`, Array.from({ length: 400 }, () => 'y'.repeat(250))]),
      ),
    });
    const { error } = rejection(bulky);
    expect(error.path).toBe('(root)');
    expect(error.reason).toMatch(/more than 1,000,000 characters of JSON/);
  });

  it(`${MAX_ELEMENTS} elements parse; ${MAX_ELEMENTS + 1} and a million do not`, () => {
    const many = (n: number) => Array.from({ length: n }, (_, i) => box((i % 1000) - 500));
    expect(parseLevel(levelJson(many(MAX_ELEMENTS)), 'big.json').elements).toHaveLength(MAX_ELEMENTS);
    expect(rejection(levelJson(many(MAX_ELEMENTS + 1))).error).toMatchObject({
      path: 'elements',
      reason: '2,001 items; at most 2,000',
    });
    const million = { ...levelJson(), elements: new Array(1_000_000).fill(box()) };
    expect(rejection(million).error.reason).toBe('1,000,000 items; at most 2,000');
  });
});

describe('strings, nesting and numbers', () => {
  it(`a name of ${MAX_NAME_LENGTH} characters is fine, one more is not; nor a line break`, () => {
    expect(
      parseLevel(levelJson([box()], { name: 'n'.repeat(MAX_NAME_LENGTH) }), 'ok.json').name,
    ).toHaveLength(100);
    expect(rejection(levelJson([box()], { name: 'n'.repeat(MAX_NAME_LENGTH + 1) })).error).toMatchObject({
      path: 'name',
      reason: expect.stringMatching(/Too big: expected string to have <=100 characters/),
    });
    expect(rejection(levelJson([box()], { name: 'two\nlines' })).error.reason).toMatch(/control characters/);
  });

  it('ids are bounded too', () => {
    const error = rejection(
      levelJson([{ type: 'checkpoint', id: 'c'.repeat(65), position: [0, 1, 0] }]),
    ).error;
    expect(error.path).toBe('elements[0].id');
    expect(error.reason).toMatch(/<=64 characters/);
  });

  it('nesting past the limit is named where it starts, as text or as a value, and a cycle is called one', () => {
    const deep = (n: number): unknown => (n === 0 ? 0 : [deep(n - 1)]);
    const text = JSON.stringify(levelJson([box()], { extra: deep(100_000 / 50) }));
    const asText = rejection(text).error;
    expect(asText.path.startsWith('extra[0][0]')).toBe(true);
    expect(asText.path.split('[').length - 1).toBe(MAX_NESTING - 1);
    expect(asText.reason).toBe(`nested deeper than ${MAX_NESTING} objects and arrays`);
    // A million arrays deep: the walk is iterative and stops at the limit.
    let value: unknown = 0;
    for (let i = 0; i < 1_000_000; i++) value = [value];
    expect(rejection(levelJson([value])).error.reason).toMatch(/nested deeper/);
    const cyclic = levelJson([box()]);
    (cyclic.spawn as Record<string, unknown>).self = cyclic;
    expect(rejection(cyclic).error.reason).toBe('refers to an object that contains it (a cycle)');
  });

  it('NaN and ±Infinity are named with their field (JSON text turns 1e400 into Infinity)', () => {
    expect(rejection(levelJson([box()], { timeOfDay: NaN })).error).toMatchObject({
      path: 'timeOfDay',
      reason: 'expected a finite number, got NaN',
    });
    const text = JSON.stringify(levelJson([{ ...box(), size: [1, 1, 1] }])).replace(
      '"size":[1,1,1]',
      '"size":[1,1e400,1]',
    );
    expect(rejection(text).error).toMatchObject({
      path: 'elements[0].size[1]',
      reason: 'expected a finite number, got Infinity',
    });
  });

  it('a value that cannot be read is a LevelError, not whatever it threw', () => {
    const trap = new Proxy(
      {},
      {
        ownKeys: () => {
          throw new RangeError('no keys for you');
        },
      },
    );
    expect(rejection(trap).error).toMatchObject({
      path: '(root)',
      reason: 'unreadable level: no keys for you',
    });
    const getter = levelJson([box()]);
    Object.defineProperty(getter, 'name', {
      enumerable: true,
      get: () => {
        throw new Error('gone');
      },
    });
    expect(rejection(getter).error.reason).toBe('unreadable level: gone');
  });
});

describe('absurd geometry is refused with the level field, not a fluid engine message', () => {
  const cases: { name: string; elements: unknown[]; path: string; reason: RegExp }[] = [
    {
      name: 'a pool at 1e30 m (the fluid said "domain.min: min[0] = 1e+30 is not less than max[0]")',
      elements: [{ ...pool, position: [1e30, -1, 0] }],
      path: 'elements[0].position[0]',
      reason: /outside the world: at most 1000 m from the origin/,
    },
    {
      name: 'a box just past the world bound',
      elements: [{ ...box(), position: [0, -0.5, -(WORLD_BOUND + 0.001)] }],
      path: 'elements[0].position[2]',
      reason: /outside the world/,
    },
    {
      name: 'a zero-size box',
      elements: [{ ...box(), size: [4, 0, 4] }],
      path: 'elements[0].size[1]',
      reason: /Too small: expected number to be >=0.01/,
    },
    {
      name: 'a box wider than the world',
      elements: [{ ...box(), size: [4, 1, 2001] }],
      path: 'elements[0].size[2]',
      reason: /Too big: expected number to be <=2000/,
    },
    {
      name: 'a ramp 1e12 m wide',
      elements: [{ type: 'ramp', from: [0, 0, 0], to: [0, -1, 5], width: 1e12 }],
      path: 'elements[0].width',
      reason: /Too big/,
    },
    {
      name: 'a pool of 10^12 particles (a 100 m cube at 1 cm)',
      elements: [{ ...pool, size: [100, 100, 100], spacing: 0.01 }],
      path: 'elements[0].spacing',
      reason: /holds 1\.0e\+12 particles; at most 8,388,608/,
    },
    {
      name: 'a push box of 1e30 kg',
      elements: [{ type: 'pushBox', id: 'b', position: [0, 0.5, 3], size: [1, 1, 1], mass: 1e30 }],
      path: 'elements[0].mass',
      reason: /Too big: expected number to be <=1000000/,
    },
    {
      name: 'a kill height far below the world',
      elements: [box()],
      path: 'killHeight',
      reason: /outside the world/,
    },
  ];
  for (const c of cases) {
    it(c.name, () => {
      const overrides = c.path === 'killHeight' ? { killHeight: -1e9 } : {};
      const { error } = rejection(levelJson(c.elements, overrides), 'shared-link');
      expect(error.file).toBe('shared-link');
      expect(error.path).toBe(c.path);
      expect(error.reason).toMatch(c.reason);
    });
  }

  it(`a pool's own spacing may ask for ${MAX_POOL_PARTICLES.toLocaleString('en-US')} particles, not one layer more`, () => {
    // 2048 × 4096 × 1 lattice points at 0.25 m: exactly 2^23.
    const at = (side: number) => levelJson([{ ...pool, size: [512, 0.25, side], spacing: 0.25 }]);
    expect(parseLevel(at(1024), 'ok.json').elements).toHaveLength(1);
    expect(rejection(at(1024.25)).error.path).toBe('elements[0].spacing');
  });

  it('push boxes and the moving platforms reaching into water count together against the GPU bodies', () => {
    const boxes = Array.from({ length: 15 }, (_, i) => ({
      type: 'pushBox',
      id: `b-${i}`,
      position: [i - 7, 0.5, 8],
      size: [0.8, 0.8, 0.8],
      mass: 50,
    }));
    const platform = (z: number) => ({
      type: 'movingPlatform',
      id: 'lift',
      from: [0, -0.5, z],
      to: [0, 1, z],
      size: [2, 0.4, 2],
      period: 6,
    });
    // Away from the pool, the platform is no body of it: 15 boxes are the most a pool takes.
    expect(parseLevel(levelJson([pool, ...boxes, platform(30)]), 'ok.json').elements).toHaveLength(17);
    const error = rejection(levelJson([pool, ...boxes, platform(0)])).error;
    expect(error.path).toBe('elements');
    expect(error.reason).toMatch(
      /15 push boxes, planks and rafts and 1 moving platforms or gates reaching into water.*at most 15/,
    );
  });
});

describe('what the validator lets through, the pools can build', () => {
  it('the shipped levels parse, as they did', () => {
    for (const n of [1, 2, 3, 4]) {
      const file = `levels/level-${n}.json`;
      expect(parseLevel(readFileSync(file, 'utf8'), file).id).toBe(`level-${n}`);
    }
  });

  it('a vertical rail and an upright ramp in a pool are upright boxes for the fluid (it refuses vertical ramps)', () => {
    const level = parseLevel(
      levelJson([
        pool,
        { type: 'rail', from: [1, -1.4, 0], to: [1, 0.5, 0], radius: 0.2 },
        { type: 'ramp', from: [-1, -1.4, 1], to: [-1, 0.5, 1], width: 1, thickness: 0.3 },
      ]),
      'poles.json',
    );
    const [scene] = poolScenes(level);
    expect(scene.scene.obstacles).toEqual([
      { min: [0.8, -1.4, -0.2], max: [1.2, 0.5, 0.2] },
      { min: [-1.3, -1.4, 0.5], max: [-1, 0.5, 1.5] },
    ]);
  });

  it("a shallow pool's geyser nozzle stays inside the water (1.5 spacings above its floor would not)", () => {
    const level = parseLevel(
      levelJson([
        { ...pool, size: [4, 0.05, 4], headroom: 0.05, spacing: 0.2 },
        { type: 'geyser', position: [0, -1.02, 0], radius: 0.3, height: 2 },
      ]),
      'puddle.json',
    );
    for (const quality of QUALITIES) {
      const [scene] = poolScenes(level, quality);
      const nozzle = scene.scene.emitters![0].position;
      expect(insideBox(nozzle, scene.scene.domain)).toBe(true);
      expect(nozzle[1]).toBeCloseTo(-0.975, 9); // the water's top
    }
  });
});
