import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import { QUALITIES } from '../../../src/core/quality';

/**
 * What levelFuzz.test.ts feeds the level validator: the shipped levels, and fast-check's
 * arbitraries for their mutations, absurd and edge geometry, and values no JSON holds.
 */
export type Json = unknown;
type Path = (string | number)[];

export const SHIPPED = [1, 2, 3, 4].map((n) => {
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

export function clone<T>(json: T): T {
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
export const MEGA_STRINGS = [1_000_001, 3_000_000].map((n) => 'x'.repeat(n));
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
export const mutatedShipped = fc
  .tuple(fc.nat({ max: SHIPPED.length - 1 }), fc.nat(), mutation, fc.boolean(), fc.constantFrom(...QUALITIES))
  .map(([level, pick, m, asText, quality]) => {
    const paths = SHIPPED_PATHS[level];
    const value = mutate(SHIPPED[level].json, paths[pick % paths.length], m);
    return { value: asText ? JSON.stringify(value) : value, file: SHIPPED[level].file, quality };
  });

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

export const withAbsurdGeometry = fc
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
export const edgeLevel = fc
  .tuple(fc.array(edgeElement, { minLength: 1, maxLength: 4 }), fc.constantFrom(...QUALITIES))
  .map(([extra, quality]) => {
    const json = clone(SHIPPED[0].json);
    json.elements = [{ type: 'water', position: [0, -1, 0], size: [4, 1, 4], spacing: 0.2 }, ...extra];
    return { value: json, file: 'edge.json', quality };
  });

/** Values no JSON text holds: cycles, throwing getters and proxies, sparse arrays, class instances. */
export function oddValue(kind: number): Json {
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
