import { z } from 'zod';
import { LEVEL_SCHEMA_VERSION, levelSchema, type LevelData } from './levelSchema';
import { floatingBodies, MAX_FLOATING_BODIES } from './floatingBodies';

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
 * Parses and validates one level. `json` is the file's text or an already
 * parsed value. Throws a LevelError for the first problem found: structural
 * problems first (zod), then the cross-references between elements.
 */
export function parseLevel(json: unknown, fileName: string): LevelData {
  let value = json;
  if (typeof json === 'string') {
    try {
      value = JSON.parse(json);
    } catch (error) {
      throw new LevelError(fileName, '(root)', `invalid JSON: ${(error as Error).message}`);
    }
  }
  const result = levelSchema.safeParse(migrateLevel(value));
  if (!result.success) {
    const issue = result.error.issues[0];
    // zod's own path text: `elements[3].size[1]`; the empty path is the root.
    throw new LevelError(fileName, z.core.toDotPath(issue.path) || '(root)', issue.message);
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
  // Every push box and floating plank is a body in every pool; the GPU solver carries 16 with the ball.
  const floaters = floatingBodies(level).length;
  if (floaters > MAX_FLOATING_BODIES && level.elements.some((e) => e.type === 'water'))
    fail(
      'elements',
      `${floaters} push boxes, planks and rafts: a level with water may have at most ${MAX_FLOATING_BODIES}`,
    );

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
