import { z } from 'zod';
import { LEVEL_SCHEMA_VERSION, levelSchema, type LevelData } from './levelSchema';
import { floatingBodies, MAX_FLOATING_BODIES, movingSolids } from './floatingBodies';
import { findLimitIssue, MAX_POOL_PARTICLES, textTooLong } from './levelLimits';
import type { Box } from '../../core/box';

/** A level that does not load: names the file, the JSON path and the reason. */
export class LevelError extends Error {
  constructor(
    readonly file: string,
    readonly path: string,
    readonly reason: string,
  ) {
    super(`${file}: ${path}: ${reason}`);
    this.name = 'LevelError';
  }
}

/**
 * Parses and validates one level: the one entry point for every level, shipped or a player's
 * (editor, imported file, shared link). `json` is the file's text or an already parsed value.
 * Throws a LevelError for the first problem found: the size limits first (levelLimits.ts: text
 * length, or a bounded walk of a parsed value, before anything else reads it), then the shape
 * (zod), then the cross-references between elements. Nothing else is thrown, whatever `json` is.
 */
export function parseLevel(json: unknown, fileName: string): LevelData {
  try {
    return parseChecked(json, fileName);
  } catch (error) {
    if (error instanceof LevelError) throw error;
    // A value no level is made of (a getter that throws, a proxy, a stack overflow): still the file's fault.
    throw new LevelError(
      fileName,
      '(root)',
      `unreadable level: ${(error as Error)?.message ?? String(error)}`,
    );
  }
}

function parseChecked(json: unknown, fileName: string): LevelData {
  let value = json;
  if (typeof json === 'string') {
    const long = textTooLong(json);
    if (long) throw new LevelError(fileName, long.path, long.reason);
    try {
      value = JSON.parse(json);
    } catch (error) {
      throw new LevelError(fileName, '(root)', `invalid JSON: ${(error as Error).message}`);
    }
  }
  const issue = findLimitIssue(value);
  if (issue) throw new LevelError(fileName, issue.path, issue.reason);
  const result = levelSchema.safeParse(migrateLevel(value));
  if (!result.success) {
    const first = result.error.issues[0];
    // zod's own path text: `elements[3].size[1]`; the empty path is the root.
    throw new LevelError(fileName, z.core.toDotPath(first.path) || '(root)', first.message);
  }
  checkReferences(result.data, fileName);
  return result.data;
}

/**
 * Brings an older level file to LEVEL_SCHEMA_VERSION before validation. Version 1 → 2 adds only
 * optional fields (a pool's spacing and headroom, a geyser's period and duty): the defaults fill
 * them, so the migration is the version number. Anything else passes through for zod to judge.
 */
export function migrateLevel(value: unknown): unknown {
  if (value === null || typeof value !== 'object' || Array.isArray(value)) return value;
  const level = value as Record<string, unknown>;
  if (level.schemaVersion === 1) return { ...level, schemaVersion: LEVEL_SCHEMA_VERSION };
  return value;
}

function checkReferences(level: LevelData, file: string): void {
  const fail = (path: string, reason: string): never => {
    throw new LevelError(file, path, reason);
  };
  const { gold, silver, bronze } = level.medals;
  if (!(gold <= silver && silver <= bronze)) fail('medals', 'expected gold <= silver <= bronze');
  if (level.spawn.position[1] <= level.killHeight) fail('spawn.position[1]', 'spawn is below killHeight');
  if (level.goal.position[1] <= level.killHeight) fail('goal.position[1]', 'goal is below killHeight');

  const seen = new Map<string, number>();
  level.elements.forEach((element, index) => {
    if (!('id' in element) || element.id === undefined) return;
    const first = seen.get(element.id);
    if (first !== undefined)
      fail(`elements[${index}].id`, `duplicate id "${element.id}" (first at elements[${first}])`);
    seen.set(element.id, index);
  });

  level.elements.forEach((element, index) => {
    if (element.type !== 'floatingBridge') return;
    const span = Math.hypot(element.to[0] - element.from[0], element.to[2] - element.from[2]);
    if (span <= (element.planks + 1) * element.gap)
      fail(
        `elements[${index}].planks`,
        `${element.planks} planks and their gaps do not fit in ${span.toFixed(2)} m`,
      );
  });
  // Every push box and floating plank is a body in every pool, and so is every moving platform or
  // gate whose motion reaches into one (game/water/poolScene.ts); the GPU solver carries 16 with the ball.
  const pools = level.elements.flatMap((e) => (e.type === 'water' ? [poolDomain(e)] : []));
  const floaters = floatingBodies(level).length;
  const solids = movingSolids(level).filter((s) => pools.some((d) => overlaps(s.sweep, d))).length;
  if (floaters + solids > MAX_FLOATING_BODIES && pools.length > 0)
    fail(
      'elements',
      `${floaters} push boxes, planks and rafts${solids > 0 ? ` and ${solids} moving platforms or gates reaching into water` : ''}: a level with water may have at most ${MAX_FLOATING_BODIES}`,
    );
  level.elements.forEach((element, index) => {
    if (element.type !== 'water' || element.spacing === undefined) return;
    // The pool's lattice at its own spacing (as the fluid fits it: whole layers per side).
    const particles = element.size.reduce((n, s) => n * Math.max(1, Math.round(s / element.spacing!)), 1);
    if (particles > MAX_POOL_PARTICLES)
      fail(
        `elements[${index}].spacing`,
        `a ${element.size.join(' × ')} m pool at ${element.spacing} m holds ${particles.toExponential(1)} particles; at most ${MAX_POOL_PARTICLES.toLocaleString('en-US')} (a larger spacing or a smaller pool)`,
      );
  });

  level.elements.forEach((element, index) => {
    if (element.type === 'gate') {
      const trig = element.trigger;
      if (trig.by === 'block') {
        if (!trig.blockId) fail(`elements[${index}].trigger.blockId`, 'required when trigger.by is "block"');
        const target = seen.get(trig.blockId as string);
        if (target === undefined || level.elements[target].type !== 'pushBox')
          fail(`elements[${index}].trigger.blockId`, `no pushBox with id "${trig.blockId}"`);
      } else if (trig.blockId) {
        fail(`elements[${index}].trigger.blockId`, 'only allowed when trigger.by is "block"');
      }
    }
    if (
      (element.type === 'bridge' ||
        element.type === 'ramp' ||
        element.type === 'rail' ||
        element.type === 'movingPlatform') &&
      element.from.every((v, i) => v === element.to[i])
    ) {
      fail(`elements[${index}].to`, 'must differ from "from"');
    }
  });
}

/** A pool's fluid domain: its water box with the headroom above it. */
function poolDomain(water: { position: readonly number[]; size: readonly number[]; headroom: number }): Box {
  const [x, y, z] = water.position;
  const [w, h, l] = water.size;
  return {
    min: [x - w / 2, y - h / 2, z - l / 2],
    max: [x + w / 2, y + h / 2 + water.headroom, z + l / 2],
  };
}

/** Whether two boxes share volume (within a micrometre; touching faces do not count), as poolScene judges it. */
function overlaps(a: Box, b: Box): boolean {
  for (let k = 0; k < 3; k++) if (a.max[k] <= b.min[k] + 1e-6 || a.min[k] >= b.max[k] - 1e-6) return false;
  return true;
}
