import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import type { LevelData } from '../../../src/game/levels/levelSchema';
import { LevelError, parseLevel } from '../../../src/game/levels/parseLevel';
import { floatingBodies } from '../../../src/game/levels/floatingBodies';
import { planWaterBudget } from '../../../src/game/water/particleBudget';
import { poolScenes } from '../../../src/game/water/poolScene';
import { QUALITIES } from '../../../src/core/quality';

/**
 * The level validator against what players can feed it: random JSON, the shipped levels with a
 * field changed, removed or added, huge and non-finite numbers, deep nesting, multi-megabyte
 * strings, absurd geometry and values no JSON holds. Every case must end in a level or a
 * LevelError (anything else thrown fails the run), within PER_CASE_MS; a level it accepts must
 * build its pools' fluid scenes at some quality. A fixed seed, so a failure repeats.
 */
const SEED = 21;
/**
 * Far above the slowest case measured (45 ms at load 10 on the 2-core machine, 133 ms at load 30:
 * JSON-parsing a 1 MB text), below a hang (the unlimited validator took 0.6 s for one 6 MB level).
 */
const PER_CASE_MS = 500;

type Json = unknown;
type Path = (string | number)[];

const SHIPPED = [1, 2, 3, 4].map((n) => {
  const file = `levels/level-${n}.json`;
  return { file, json: JSON.parse(readFileSync(file, 'utf8')) as Record<string, Json> };
});

/** Every path to a value inside `json` (the root excluded). */
function pathsOf(json: Json, prefix: Path = []): Path[] {
  if (json === null || typeof json !== 'object') return [];
  const entries = Array.isArray(json) ? json.map((v, i) => [i, v] as const) : Object.entries(json);
  return entries.flatMap(([key, value]) => [[...prefix, key], ...pathsOf(value, [...prefix, key])]);
}
const SHIPPED_PATHS = SHIPPED.map((s) => pathsOf(s.json));

const outcomes = new Map<string, number>();
let cases = 0;
let accepted = 0;
/** Cases and acceptances per property (the one running is `group`). */
const groups = new Map<string, { cases: number; accepted: number }>();
let group = '';
let slowestMs = 0;
let totalMs = 0;

/** The kind of a rejection: its reason with the numbers and quoted names taken out. */
function kindOf(error: LevelError): string {
  const reason = error.reason
    .replace(/"[^"]*"/g, '"…"')
    .replace(/-?\d[\d,.e+-]*/g, '#')
    .replace(/Unexpected token .*/, 'Unexpected token …');
  return reason.length > 78 ? `${reason.slice(0, 77)}…` : reason;
}

/** parseLevel, timed; rethrows anything but a LevelError (a crash), returns the level or null. */
function judge(value: unknown, file: string): LevelData | null {
  const start = performance.now();
  try {
    const level = parseLevel(value, file);
    accepted++;
    groups.get(group)!.accepted++;
    return level;
  } catch (error) {
    if (!(error instanceof LevelError)) throw error;
    expect(error.file).toBe(file);
    expect(error.path.length).toBeGreaterThan(0);
    expect(error.reason.length).toBeGreaterThan(0);
    const kind = kindOf(error);
    outcomes.set(kind, (outcomes.get(kind) ?? 0) + 1);
    return null;
  } finally {
    const ms = performance.now() - start;
    cases++;
    groups.get(group)!.cases++;
    totalMs += ms;
    slowestMs = Math.max(slowestMs, ms);
    expect(ms).toBeLessThan(PER_CASE_MS);
  }
}

/** What the game does next with an accepted level must not throw either: its bodies and its pools' scenes. */
function buildsItsWater(level: LevelData, quality: (typeof QUALITIES)[number]): void {
  floatingBodies(level);
  const plan = planWaterBudget(poolScenes(level, quality), quality);
  if (plan.verdict === 'scaled') poolScenes(level, quality, undefined, Infinity, plan.spacingScale);
}

function clone<T>(json: T): T {
  return structuredClone(json);
}

/** The parent of `path` inside `json` and the last key (the path must exist). */
function parentOf(json: Json, path: Path): { parent: Record<string | number, Json>; key: string | number } {
  let node = json as Record<string | number, Json>;
  for (const key of path.slice(0, -1)) node = node[key] as Record<string | number, Json>;
  return { parent: node, key: path[path.length - 1] };
}

// Values built once: generating megabytes per case would cost more than judging them.
const deep = (n: number): Json => {
  let value: Json = 0;
  for (let i = 0; i < n; i++) value = [value];
  return value;
};
const MEGA_STRINGS = [1_000_001, 3_000_000].map((n) => 'x'.repeat(n));
const LONG_STRINGS = [257, 5_000, 100_000].map((n) => 'y'.repeat(n));
// Deep enough to pass the limit; JSON.stringify (the cases handed over as text) recurses, so not deeper.
const DEEP = [17, 200, 2_000].map(deep);
const BIG_ARRAYS = [2_001, 120_000].map((n) => new Array<number>(n).fill(0));

const extremeNumber = fc.oneof(
  fc.constantFrom(NaN, Infinity, -Infinity, 1e30, -1e30, 1e308, -1e308, 5e-324, -0, 0, 1e-30, 2 ** 53),
  fc.constantFrom(1000, 1000.0001, -1000.0001, 2000, 2000.5, 0.01, 0.0099, 1e6, 1e6 + 1, -1e6 - 1),
  fc.double(),
  fc.integer(),
);

const nastyValue: fc.Arbitrary<Json> = fc.oneof(
  extremeNumber,
  fc.array(extremeNumber, { maxLength: 4 }),
  fc.string({ maxLength: 40 }),
  fc.constantFrom(...LONG_STRINGS, ...MEGA_STRINGS),
  fc.constantFrom(...DEEP, ...BIG_ARRAYS),
  fc.jsonValue({ maxDepth: 3 }),
  fc.constantFrom(null, true, false, [], {}, 'box', 'water', 'wood', 'cp-1', '__proto__'),
);

type Mutation =
  | { op: 'replace'; value: Json }
  | { op: 'delete' }
  | { op: 'addKey'; key: string; value: Json }
  | { op: 'duplicate' };

const mutation: fc.Arbitrary<Mutation> = fc.oneof(
  { weight: 6, arbitrary: nastyValue.map((value): Mutation => ({ op: 'replace', value })) },
  { weight: 1, arbitrary: fc.constant<Mutation>({ op: 'delete' }) },
  {
    weight: 1,
    arbitrary: fc
      .tuple(fc.constantFrom('id', 'size', 'spacing', 'colour', '__proto__', 'constructor', 'x'), nastyValue)
      .map(([key, value]): Mutation => ({ op: 'addKey', key, value })),
  },
  { weight: 1, arbitrary: fc.constant<Mutation>({ op: 'duplicate' }) },
);

function mutate(json: Json, path: Path, m: Mutation): Json {
  const copy = clone(json);
  const { parent, key } = parentOf(copy, path);
  if (m.op === 'replace') parent[key] = m.value;
  else if (m.op === 'delete') {
    if (Array.isArray(parent)) parent.splice(key as number, 1);
    else delete parent[key];
  } else if (m.op === 'addKey') {
    const target = parent[key];
    if (target !== null && typeof target === 'object' && !Array.isArray(target))
      Object.defineProperty(target, m.key, {
        value: m.value,
        enumerable: true,
        configurable: true,
        writable: true,
      });
    else parent[key] = { [m.key]: m.value };
  } else if (Array.isArray(parent)) parent.push(clone(parent[key]));
  else parent[`${key}2`] = clone(parent[key]);
  return copy;
}

/** A shipped level with one field mutated, handed over parsed or as JSON text. */
const mutatedShipped = fc
  .tuple(fc.nat({ max: SHIPPED.length - 1 }), fc.nat(), mutation, fc.boolean(), fc.constantFrom(...QUALITIES))
  .map(([level, pick, m, asText, quality]) => {
    const paths = SHIPPED_PATHS[level];
    const value = mutate(SHIPPED[level].json, paths[pick % paths.length], m);
    return { value: asText ? JSON.stringify(value) : value, file: SHIPPED[level].file, quality };
  });

/** Geometry of a valid shape and absurd size, added to a shipped level. */
/** Sane elements of each kind of geometry, a pool's among them, for one of their numbers to be made absurd. */
const SANE_GEOMETRY: Record<string, Json>[] = [
  { type: 'water', position: [0, -20, 0], size: [4, 1, 4], spacing: 0.2, headroom: 1.5 },
  { type: 'water', position: [0, -20, 0], size: [4, 1, 4] },
  { type: 'box', position: [0, -21, 0], size: [6, 1, 6], rotationY: 30 },
  { type: 'ramp', from: [0, -20, -1], to: [0, -19, 1], width: 2, thickness: 0.4 },
  { type: 'rail', from: [-1, -20, 0], to: [1, -20, 0], radius: 0.1 },
  { type: 'cylinder', position: [1, -20, 1], radius: 0.3, height: 1 },
  { type: 'geyser', position: [0, -20.4, 0], radius: 0.3, height: 2 },
  { type: 'pushBox', id: 'crate-x', position: [1, -19.5, 0], size: [0.8, 0.8, 0.8], mass: 60 },
  { type: 'movingPlatform', id: 'lift-x', from: [0, -20, 3], to: [0, -18, 3], size: [2, 0.4, 2], period: 5 },
  { type: 'raft', id: 'raft-x', from: [0, -19.5, -1], to: [0, -19.5, 1], size: [1, 0.5, 1], period: 10 },
];
const SANE_NUMBERS = SANE_GEOMETRY.map((e) => pathsOf(e).filter((p) => typeof pick(e, p) === 'number'));

function pick(json: Json, path: Path): Json {
  return path.reduce<Json>((node, key) => (node as Record<string | number, Json>)[key], json);
}

const absurdElement = fc.oneof(
  // One number of a sane element (a position, a size, a spacing) made huge, tiny, zero or not finite.
  fc.tuple(fc.nat({ max: SANE_GEOMETRY.length - 1 }), fc.nat(), extremeNumber).map(([k, p, x]) => {
    const element = clone(SANE_GEOMETRY[k]);
    const { parent, key } = parentOf(element, SANE_NUMBERS[k][p % SANE_NUMBERS[k].length]);
    parent[key] = x;
    return element;
  }),
  fc.record({
    type: fc.constant('water'),
    position: fc.constant([0, -20, 0]),
    size: fc.tuple(
      fc.constantFrom(1, 10, 100, 1000, 2000),
      fc.constantFrom(0.01, 1, 10, 100),
      fc.constantFrom(1, 10, 100, 1000, 2000),
    ),
    spacing: fc.option(fc.constantFrom(0.01, 0.02, 0.05, 0.1, 0.5, 1, 2), { nil: undefined }),
  }),
  fc.record({
    type: fc.constantFrom('box', 'pushBox', 'gate', 'movingPlatform', 'raft', 'water'),
    position: fc.tuple(extremeNumber, extremeNumber, extremeNumber),
    size: fc.tuple(extremeNumber, extremeNumber, extremeNumber),
  }),
  fc.constant({ type: 'box', position: [0, 0, 0], size: [0, 0, 0] }),
  fc.constant({ type: 'water', position: [1e30, 0, 0], size: [4, 1, 4] }),
);

const withAbsurdGeometry = fc
  .tuple(
    fc.nat({ max: SHIPPED.length - 1 }),
    fc.array(absurdElement, { minLength: 1, maxLength: 3 }),
    fc.constantFrom(...QUALITIES),
  )
  .map(([level, extra, quality]) => {
    const json = clone(SHIPPED[level].json);
    (json.elements as Json[]).push(...extra);
    return { value: json, file: SHIPPED[level].file, quality };
  });

/**
 * Geometry inside the limits but at their edges, in and around a pool: coordinates from a few
 * values (so segments come out vertical or of zero length, boxes flush with the water), sizes from
 * a centimetre to the world's width, pools a centimetre deep. What the validator accepts here, the
 * pools' scenes must take.
 */
const edge = fc.oneof(
  fc.constantFrom(-1000, -1.5, -1, -0.5, 0, 0.5, 1, 2, 1000),
  fc.double({ min: -1000, max: 1000, noNaN: true }),
);
const edgeSize = fc.oneof(
  fc.constantFrom(0.01, 0.05, 0.2, 1, 4, 2000),
  fc.double({ min: 0.01, max: 2000, noNaN: true }),
);
const point = fc.tuple(edge, edge, edge);
const size = fc.tuple(edgeSize, edgeSize, edgeSize);
const edgeElement = fc.oneof(
  fc.record({ type: fc.constant('box'), position: point, size, rotationY: fc.constantFrom(0, 45, 90, 1e6) }),
  fc.record({ type: fc.constantFrom('ramp', 'rail'), from: point, to: point, width: edgeSize }).map((e) => {
    const { width, ...rest } = e;
    return e.type === 'ramp' ? e : { ...rest, radius: width };
  }),
  fc.record({ type: fc.constant('cylinder'), position: point, radius: edgeSize, height: edgeSize }),
  fc.record({ type: fc.constant('geyser'), position: point, radius: edgeSize, height: edgeSize }),
  fc.record({
    type: fc.constant('water'),
    position: point,
    size,
    spacing: fc.option(fc.constantFrom(0.01, 0.05, 0.1, 0.3, 1), { nil: undefined }),
    headroom: fc.constantFrom(0.01, 0.05, 1.5, 2000),
  }),
  fc.record({
    type: fc.constant('pushBox'),
    id: fc.constantFrom('a', 'b'),
    position: point,
    size,
    mass: fc.constantFrom(1, 1e6),
  }),
  fc.record({
    type: fc.constant('movingPlatform'),
    id: fc.constant('m'),
    from: point,
    to: point,
    size,
    period: fc.constant(4),
  }),
);
const edgeLevel = fc
  .tuple(fc.array(edgeElement, { minLength: 1, maxLength: 4 }), fc.constantFrom(...QUALITIES))
  .map(([extra, quality]) => {
    const json = clone(SHIPPED[0].json);
    json.elements = [{ type: 'water', position: [0, -1, 0], size: [4, 1, 4], spacing: 0.2 }, ...extra];
    return { value: json, file: 'edge.json', quality };
  });

/** Values no JSON text holds: cycles, throwing getters and proxies, sparse arrays, class instances. */
function oddValue(kind: number): Json {
  const level = clone(SHIPPED[kind % SHIPPED.length].json);
  switch (kind % 8) {
    case 0:
      (level.spawn as Record<string, Json>).loop = level;
      return level;
    case 1:
      Object.defineProperty(level, 'goal', {
        enumerable: true,
        get: () => {
          throw new TypeError('getter');
        },
      });
      return level;
    case 2:
      return new Proxy(level, {
        ownKeys: () => {
          throw new Error('proxy');
        },
      });
    case 3:
      level.elements = new Array(1_000_000);
      return level;
    case 4:
      level.medals = new Map([['gold', 1]]);
      return level;
    case 5:
      level.killHeight = BigInt(-10);
      return level;
    case 6:
      return Object.assign(Object.create(null) as object, level);
    default:
      (level.elements as Json[])[0] = () => 0;
      return level;
  }
}

function startGroup(name: string): void {
  group = name;
  groups.set(name, { cases: 0, accepted: 0 });
}

describe('fuzzing the level validator (fast-check, seed 21)', () => {
  const run = <T>(name: string, arbitrary: fc.Arbitrary<T>, numRuns: number, check: (value: T) => void) =>
    it(`${name}: ${numRuns.toLocaleString('en-US')} cases`, () => {
      startGroup(name);
      fc.assert(fc.property(arbitrary, check), { seed: SEED, numRuns });
    });

  run('random JSON values and text', fc.oneof(fc.jsonValue(), fc.json(), fc.string()), 3_500, (value) => {
    judge(value, 'random.json');
  });

  run('shipped levels with one field replaced, removed, added or duplicated', mutatedShipped, 2_500, (c) => {
    const level = judge(c.value, c.file);
    if (level) buildsItsWater(level, c.quality);
  });

  run('shipped levels with absurd geometry added', withAbsurdGeometry, 1_500, (c) => {
    const level = judge(c.value, c.file);
    if (level) buildsItsWater(level, c.quality);
  });

  run('geometry at the edges of the limits, in and around a pool', edgeLevel, 1_100, (c) => {
    const level = judge(c.value, c.file);
    if (level) buildsItsWater(level, c.quality);
  });

  run('megabyte text, deep text and values no JSON holds', fc.nat({ max: 63 }), 400, (kind) => {
    if (kind < 4) {
      // Nested 100,000 deep within 200 kB of text: JSON.parse takes it, the walk stops at 16.
      judge(`{"elements": ${'['.repeat(100_000 + kind)}${']'.repeat(100_000 + kind)}}`, 'deep.json');
    } else if (kind < 8) {
      const text = JSON.stringify(SHIPPED[kind % 4].json);
      // A string padding the file to 999,999, 1,000,000 or 1,000,001 characters: the first two are
      // parsed (and refused for the string), the last is refused for its length before parsing.
      const pad = MEGA_STRINGS[0].slice(0, 999_988 + (kind % 3) - text.length);
      const padded = text.replace('"elements"', `"pad": "${pad}", "elements"`);
      expect(padded.length).toBe(999_999 + (kind % 3));
      judge(padded, 'padded.json');
    } else judge(oddValue(kind), 'odd.json');
  });

  it('levels changed in ways that keep them valid still parse, as changed: 1,000 cases', () => {
    startGroup('valid');
    const surfaces = ['stone', 'wood', 'grass', 'metal'];
    const valid = fc.record({
      level: fc.nat({ max: SHIPPED.length - 1 }),
      offset: fc.tuple(
        fc.double({ min: -400, max: 400, noNaN: true }),
        fc.double({ min: -400, max: 400, noNaN: true }),
        fc.double({ min: -400, max: 400, noNaN: true }),
      ),
      name: fc.oneof(
        fc.string({ unit: 'grapheme-ascii', minLength: 1, maxLength: 100 }).filter((s) => !/\p{Cc}/u.test(s)),
        fc.constantFrom('Étang — 水の道', 'Ünïcödé ✓', 'a'.repeat(100)),
      ),
      timeOfDay: fc.double({ min: 0, max: 24, noNaN: true }),
      surface: fc.constantFrom(...surfaces),
      keepDecorations: fc.boolean(),
    });
    fc.assert(
      fc.property(valid, (v) => {
        const json = clone(SHIPPED[v.level].json);
        const moved = (p: number[]) => p.map((x, a) => x + v.offset[a]);
        const shift = (o: Record<string, Json>) => {
          for (const key of ['position', 'from', 'to'])
            if (Array.isArray(o[key])) o[key] = moved(o[key] as number[]);
        };
        shift(json.spawn as Record<string, Json>);
        shift(json.goal as Record<string, Json>);
        json.killHeight = (json.killHeight as number) + v.offset[1];
        json.name = v.name;
        json.timeOfDay = v.timeOfDay;
        json.elements = (json.elements as Record<string, Json>[])
          .filter((e) => v.keepDecorations || e.type !== 'decoration')
          .map((e) => {
            shift(e);
            if (e.trigger) shift(e.trigger as Record<string, Json>);
            if (['box', 'ramp', 'cylinder'].includes(e.type as string)) e.surface = v.surface;
            return e;
          });
        const level = judge(v.level % 2 === 0 ? json : JSON.stringify(json), SHIPPED[v.level].file);
        expect(level).not.toBeNull();
        expect(level!.name).toBe(v.name);
        expect(level!.spawn.position).toEqual((json.spawn as { position: number[] }).position);
        expect(level!.elements.length).toBe((json.elements as Json[]).length);
        buildsItsWater(level!, 'medium');
      }),
      { seed: SEED, numRuns: 1_000 },
    );
  });

  afterAll(() => {
    const rejected = cases - accepted;
    const rows = [...outcomes.entries()].sort((a, b) => b[1] - a[1]);
    const shown = rows.slice(0, 25);
    const others = rows.slice(25).reduce((n, [, k]) => n + k, 0);
    const n = (k: number) => k.toLocaleString('en-US');
    const lines = [
      `level fuzz: ${n(cases)} cases, ${n(accepted)} accepted, ${n(rejected)} rejected; ` +
        `slowest case ${slowestMs.toFixed(1)} ms, all cases ${(totalMs / 1000).toFixed(2)} s`,
      ...[...groups].map(
        ([name, g]) => `  ${n(g.accepted).padStart(5)} of ${n(g.cases).padStart(5)} accepted: ${name}`,
      ),
      '  count  reason of the rejections (numbers as #)',
      ...shown.map(([kind, k]) => `  ${String(k).padStart(5)}  ${kind}`),
      ...(others > 0 ? [`  ${String(others).padStart(5)}  (${rows.length - 25} other reasons)`] : []),
    ];
    console.log(lines.join('\n'));
    expect(cases).toBeGreaterThanOrEqual(10_000);
    const share = (name: string) => groups.get(name)!.accepted / groups.get(name)!.cases;
    // Random JSON is never a level; one changed field mostly breaks one, but not always (a colour,
    // a removed optional field); absurd additions are mostly refused; valid changes always parse.
    expect(share('random JSON values and text')).toBe(0);
    expect(share('shipped levels with one field replaced, removed, added or duplicated')).toBeGreaterThan(
      0.02,
    );
    expect(share('shipped levels with one field replaced, removed, added or duplicated')).toBeLessThan(0.5);
    expect(share('shipped levels with absurd geometry added')).toBeLessThan(0.5);
    expect(share('valid')).toBe(1);
    // A hang detector, not a benchmark: the cases took 4.6 s on the 2-core machine at load 10 and
    // 22 s at load 30 (npm test beside other sessions); each is held to PER_CASE_MS as well.
    expect(totalMs).toBeLessThan(60_000);
  });
});
