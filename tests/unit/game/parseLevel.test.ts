import { readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { LevelError, parseLevel } from '../../../src/game/levels/parseLevel';
import { levelJson } from './testLevels';

const box = { type: 'box', position: [0, -0.5, 0], size: [4, 1, 4] };

function errorOf(json: unknown, file = 'levels/broken.json'): LevelError {
  try {
    parseLevel(json, file);
  } catch (error) {
    expect(error).toBeInstanceOf(LevelError);
    return error as LevelError;
  }
  throw new Error('expected parseLevel to throw');
}

describe('shipped levels', () => {
  const files = readdirSync('levels').filter((f) => f.endsWith('.json'));
  it('they are level-1 … level-N, numbered without a gap', () => {
    const numbers = files.map((f) => Number(/^level-(\d+)\.json$/.exec(f)?.[1])).sort((a, b) => a - b);
    expect(numbers.length).toBeGreaterThanOrEqual(5);
    expect(numbers).toEqual(numbers.map((_, i) => i + 1));
  });
  for (const file of files) {
    it(`${file} validates and its id matches its file name`, () => {
      const level = parseLevel(readFileSync(`levels/${file}`, 'utf8'), `levels/${file}`);
      expect(level.id).toBe(file.replace('.json', ''));
      expect(level.elements.length).toBeGreaterThan(5);
    });
  }
});

describe('parseLevel', () => {
  it('accepts a minimal level and fills defaults', () => {
    const level = parseLevel(levelJson([box]), 'ok.json');
    expect(level.elements[0]).toMatchObject({ type: 'box', rotationY: 0, surface: 'stone' });
  });

  it("formats paths like JSON (zod's own path text)", () => {
    const error = errorOf(levelJson([box, box, box, { ...box, size: [4, -1, 4] }]));
    expect(error.path).toBe('elements[3].size[1]');
    expect(error.reason).toMatch(/Too small/);
    expect(errorOf([]).path).toBe('(root)');
  });

  // Each malformed level names the file, the JSON path, and its own reason.
  const cases: { name: string; json: unknown; path: string; reason: RegExp }[] = [
    { name: 'not JSON', json: '{ "schemaVersion": 1, ', path: '(root)', reason: /invalid JSON/ },
    {
      name: 'missing schemaVersion',
      json: (() => {
        const j = levelJson([box]);
        delete j.schemaVersion;
        return j;
      })(),
      path: 'schemaVersion',
      reason: /expected 2/,
    },
    {
      name: 'future schemaVersion',
      json: levelJson([box], { schemaVersion: 3 }),
      path: 'schemaVersion',
      reason: /expected 2/,
    },
    {
      name: 'negative size',
      json: levelJson([box, box, box, { ...box, size: [1, -2, 1] }]),
      path: 'elements[3].size[1]',
      reason: /Too small/,
    },
    {
      name: 'unknown element type',
      json: levelJson([box, box, { type: 'trampoline', position: [0, 0, 0] }]),
      path: 'elements[2].type',
      reason: /Invalid discriminator/,
    },
    {
      name: 'misspelt key',
      json: levelJson([{ ...box, colour: 'red' }]),
      path: 'elements[0]',
      reason: /Unrecognized key: "colour"/,
    },
    {
      name: 'unknown material',
      json: levelJson([box, { type: 'switcher', position: [0, 0.5, 3], material: 'glass' }]),
      path: 'elements[1].material',
      reason: /Invalid option/,
    },
    {
      name: 'short vector',
      json: levelJson([{ ...box, position: [0, 1] }]),
      path: 'elements[0].position',
      reason: /Too small/,
    },
    {
      name: 'bridge without planks',
      json: levelJson([
        { type: 'bridge', id: 'b', from: [0, 0, 0], to: [0, 0, 5], width: 2, planks: 0, maxLoad: 500 },
      ]),
      path: 'elements[0].planks',
      reason: /Too small/,
    },
    {
      name: 'duplicate id',
      json: levelJson([
        { type: 'checkpoint', id: 'cp', position: [0, 1, 0] },
        box,
        { type: 'checkpoint', id: 'cp', position: [0, 1, 5] },
      ]),
      path: 'elements[2].id',
      reason: /duplicate id "cp" \(first at elements\[0\]\)/,
    },
    {
      name: 'block gate without a block',
      json: levelJson([
        {
          type: 'gate',
          id: 'g',
          position: [0, 1, 5],
          size: [4, 2, 0.5],
          trigger: { position: [0, 0.5, 3], size: [1, 1, 1], by: 'block', blockId: 'crate' },
        },
      ]),
      path: 'elements[0].trigger.blockId',
      reason: /no pushBox with id "crate"/,
    },
    {
      name: 'medals out of order',
      json: levelJson([box], { medals: { gold: 30, silver: 20, bronze: 40 } }),
      path: 'medals',
      reason: /gold <= silver <= bronze/,
    },
    {
      name: 'spawn below the kill height',
      json: levelJson([box], { spawn: { position: [0, -8, 0] } }),
      path: 'spawn.position[1]',
      reason: /below killHeight/,
    },
    { name: 'bad id', json: levelJson([box], { id: 'Level One' }), path: 'id', reason: /lower-case id/ },
    {
      name: 'time of day past midnight',
      json: levelJson([box], { timeOfDay: 25 }),
      path: 'timeOfDay',
      reason: /Too big/,
    },
    {
      name: 'too many push boxes and planks for the pools',
      json: levelJson([
        { type: 'water', position: [0, -1, 0], size: [4, 1, 4] },
        ...Array.from({ length: 8 }, (_, i) => ({
          type: 'pushBox',
          id: `b-${i}`,
          position: [i, 0, 5],
          size: [1, 1, 1],
          mass: 50,
        })),
        { type: 'floatingBridge', id: 'deck', from: [-2, 0, 0], to: [2, 0, 0], width: 1, planks: 8 },
      ]),
      path: 'elements',
      reason: /16 push boxes, planks and rafts.*at most 15/,
    },
    {
      name: 'floating bridge whose gaps leave no room for planks',
      json: levelJson([
        {
          type: 'floatingBridge',
          id: 'deck',
          from: [0, 0, 0],
          to: [0, 0, 1],
          width: 1,
          planks: 4,
          gap: 0.25,
        },
      ]),
      path: 'elements[0].planks',
      reason: /do not fit in 1.00 m/,
    },
    {
      name: 'ramp of zero length',
      json: levelJson([{ type: 'ramp', from: [0, 0, 0], to: [0, 0, 0], width: 2 }]),
      path: 'elements[0].to',
      reason: /must differ/,
    },
  ];

  for (const c of cases) {
    it(`reports ${c.name} with file, path and reason`, () => {
      const error = errorOf(c.json);
      expect(error.file).toBe('levels/broken.json');
      expect(error.path).toBe(c.path);
      expect(error.reason).toMatch(c.reason);
      expect(error.message).toBe(`levels/broken.json: ${c.path}: ${error.reason}`);
    });
  }

  it('has at least a dozen distinct malformed cases', () => {
    expect(new Set(cases.map((c) => `${c.path}|${c.reason}`)).size).toBeGreaterThanOrEqual(12);
  });
});
