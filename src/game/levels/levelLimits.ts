import { z } from 'zod';

/**
 * What a level may hold, whoever wrote it: a shipped file, the editor, an imported file or a
 * shared link. parseLevel enforces every limit here (docs/levels.md, "Limits"), so a level is
 * refused with its file, JSON path and reason before anything is built from it. The shipped
 * levels use a small part of each: at most 4.4 kB, 35 elements, 100 m from the origin.
 */

/** Characters of level text (1 MB of ASCII), and the JSON size a parsed value may come to. */
export const MAX_LEVEL_CHARS = 1_000_000;

/** Objects and arrays inside each other; a level needs 5 (elements[i].trigger.position). */
export const MAX_NESTING = 16;

/**
 * Items in any array, and so elements in a level (the longest list). An element takes about
 * 0.3 ms to build on a NullEngine (4,000 boxes in 1.2 s on the 2-core test machine), and 120,000
 * froze a page for over 30 s: 2,000 build in under a second, 57 times the largest shipped level.
 */
export const MAX_ELEMENTS = 2_000;

/** Characters in any string, keys included; the name and ids have tighter limits of their own. */
export const MAX_STRING_LENGTH = 256;
export const MAX_NAME_LENGTH = 100;
export const MAX_ID_LENGTH = 64;

/**
 * How far from the origin a point may be, m. Havok, Babylon's meshes and the GPU fluid hold
 * positions in float32: at 1 km its step is 6e-5 m, 0.06% of the finest particle spacing (0.1 m)
 * and 1/8000 of the ball's radius. At 1e30 m it is 7.6e22 m: a pool's box there has no size
 * at all (its corners round to the same number, which the fluid engine refuses as `domain.min`).
 */
export const WORLD_BOUND = 1_000;

/** Sizes (a box's sides, a width, a radius), m: from a centimetre to the width of the world. */
export const MIN_SIZE = 0.01;
export const MAX_SIZE = 2 * WORLD_BOUND;

/** Any other number (masses, loads, densities, seconds) stays within ±1e6 of its unit. */
export const MAX_MAGNITUDE = 1e6;

/**
 * Particles a pool's own `spacing` may ask for: 2^23, what a GPU with WebGPU's default limits can
 * hold in one solver (128 MiB bindings of 16 B per particle; docs/gpu-solver.md). Below that, the
 * quality's particle budget scales the water down (game/water/particleBudget.ts).
 */
export const MAX_POOL_PARTICLES = 8_388_608;

/** A problem found before the schema runs: the JSON path (zod's dot-path text) and the reason. */
export interface LimitIssue {
  path: string;
  reason: string;
}

const count = (n: number): string => n.toLocaleString('en-US');

/** Characters of JSON a scalar takes (strings: their length and quotes; escapes not counted). */
function scalarChars(value: unknown): number {
  if (typeof value === 'string') return value.length + 2;
  if (typeof value === 'number') return String(value).length;
  return 5; // true, false, null, or what JSON would drop
}

/**
 * Walks a parsed level (iteratively, so depth costs no stack) and returns the first limit it
 * breaks, or null. It stops as soon as the JSON it has seen passes MAX_LEVEL_CHARS, so its cost
 * is bounded by the limit whatever it is given: every node adds at least a character, a long
 * string or key adds its length without being read, and an array longer than MAX_ELEMENTS is
 * refused before its items are visited. A value that refers to itself nests without end and
 * is refused by MAX_NESTING.
 */
export function findLimitIssue(root: unknown): LimitIssue | null {
  let chars = 0;
  const stack: Visit[] = [{ value: root, parent: null, key: '', depth: 0 }];
  while (stack.length > 0) {
    const visit = stack.pop()!;
    const { value, depth } = visit;
    if (typeof value === 'number' && !Number.isFinite(value))
      return { path: pathOf(visit), reason: `expected a finite number, got ${value}` };
    if (typeof value === 'string' && value.length > MAX_STRING_LENGTH)
      return {
        path: pathOf(visit),
        reason: `a string of ${count(value.length)} characters; at most ${MAX_STRING_LENGTH}`,
      };
    if (value === null || typeof value !== 'object') {
      chars += scalarChars(value);
    } else {
      if (depth >= MAX_NESTING)
        return {
          path: pathOf(visit),
          reason: onItsOwnPath(visit)
            ? 'refers to an object that contains it (a cycle)'
            : `nested deeper than ${MAX_NESTING} objects and arrays`,
        };
      chars += 2;
      if (Array.isArray(value)) {
        if (value.length > MAX_ELEMENTS)
          return {
            path: pathOf(visit),
            reason: `${count(value.length)} items; at most ${count(MAX_ELEMENTS)}`,
          };
        chars += value.length;
        // Pushed last to first, so the first problem found is the first in the file (none past the limit).
        for (let i = value.length - 1; i >= 0 && chars <= MAX_LEVEL_CHARS; i--)
          stack.push({ value: value[i] as unknown, parent: visit, key: i, depth: depth + 1 });
      } else {
        const first = stack.length;
        for (const key in value) {
          if (!Object.prototype.hasOwnProperty.call(value, key)) continue;
          if (key.length > MAX_STRING_LENGTH)
            return {
              path: pathOf(visit),
              reason: `a key of ${count(key.length)} characters; at most ${MAX_STRING_LENGTH}`,
            };
          chars += key.length + 4;
          if (chars > MAX_LEVEL_CHARS) break;
          stack.push({
            value: (value as Record<string, unknown>)[key],
            parent: visit,
            key,
            depth: depth + 1,
          });
        }
        // Keys were pushed first to last: reversed, the first key is visited first.
        reverseFrom(stack, first);
      }
    }
    if (chars > MAX_LEVEL_CHARS)
      return {
        path: '(root)',
        reason: `more than ${count(MAX_LEVEL_CHARS)} characters of JSON; a level may have at most that (1 MB)`,
      };
  }
  return null;
}

/** One value the walk will look at, and how it got there (the path is spelt out only for a problem). */
interface Visit {
  value: unknown;
  parent: Visit | null;
  key: PropertyKey;
  depth: number;
}

function pathOf(visit: Visit): string {
  const keys: PropertyKey[] = [];
  for (let v: Visit | null = visit; v?.parent; v = v.parent) keys.push(v.key);
  return z.core.toDotPath(keys.reverse()) || '(root)';
}

/** Whether some object comes twice on the way down to `visit` (a value that contains itself). */
function onItsOwnPath(visit: Visit): boolean {
  const seen = new Set<unknown>();
  for (let v: Visit | null = visit; v; v = v.parent) {
    if (seen.has(v.value)) return true;
    seen.add(v.value);
  }
  return false;
}

function reverseFrom<T>(items: T[], from: number): void {
  for (let i = from, j = items.length - 1; i < j; i++, j--) [items[i], items[j]] = [items[j], items[i]];
}

/** The text's own size limit, checked before it is parsed. */
export function textTooLong(text: string): LimitIssue | null {
  if (text.length <= MAX_LEVEL_CHARS) return null;
  return {
    path: '(root)',
    reason: `the file has ${count(text.length)} characters (${(text.length / 1e6).toFixed(1)} MB); a level may have at most ${count(MAX_LEVEL_CHARS)} (1 MB)`,
  };
}
