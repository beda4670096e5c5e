import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import type { LevelData } from '../../../src/game/levels/levelSchema';
import { LevelError, parseLevel } from '../../../src/game/levels/parseLevel';
import { floatingBodies } from '../../../src/game/levels/floatingBodies';
import { planWaterBudget } from '../../../src/game/water/particleBudget';
import { poolScenes } from '../../../src/game/water/poolScene';
import { QUALITIES } from '../../../src/core/quality';
import {
  clone,
  edgeLevel,
  MEGA_STRINGS,
  mutatedShipped,
  oddValue,
  SHIPPED,
  withAbsurdGeometry,
  type Json,
} from './levelFuzzCases';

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

  run('random JSON values and text', fc.oneof(fc.jsonValue(), fc.json(), fc.string()), 5_000, (value) => {
    judge(value, 'random.json');
  });

  run('shipped levels with one field replaced, removed, added or duplicated', mutatedShipped, 1_500, (c) => {
    const level = judge(c.value, c.file);
    if (level) buildsItsWater(level, c.quality);
  });

  run('shipped levels with absurd geometry added', withAbsurdGeometry, 1_000, (c) => {
    const level = judge(c.value, c.file);
    if (level) buildsItsWater(level, c.quality);
  });

  run('geometry at the edges of the limits, in and around a pool', edgeLevel, 1_100, (c) => {
    const level = judge(c.value, c.file);
    if (level) buildsItsWater(level, c.quality);
  });

  run('megabyte text, deep text and values no JSON holds', fc.nat({ max: 63 }), 400, (kind) => {
    if (kind < 4) {
      // Nested 20,000 deep in 40 kB of text: JSON.parse takes it, the walk stops at 16.
      judge(`{"elements": ${'['.repeat(20_000 + kind)}${']'.repeat(20_000 + kind)}}`, 'deep.json');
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
        // The translated pools build too (one case in four: the pools' scenes cost more than the parse).
        if (v.level >= 2 && v.keepDecorations && v.timeOfDay < 12) buildsItsWater(level!, 'medium');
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
