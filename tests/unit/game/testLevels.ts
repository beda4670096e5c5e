import {
  LEVEL_SCHEMA_VERSION,
  type LevelData,
  type LevelElement,
} from '../../../src/game/levels/levelSchema';
import { parseLevel } from '../../../src/game/levels/parseLevel';

/** A minimal valid level as plain JSON, for tests to extend or break. */
export function levelJson(
  elements: unknown[] = [],
  overrides: Record<string, unknown> = {},
): Record<string, unknown> {
  return {
    schemaVersion: LEVEL_SCHEMA_VERSION,
    id: 'test',
    name: 'Test',
    timeOfDay: 12,
    spawn: { position: [0, 0.5, 0], material: 'wood', heading: 0 },
    goal: { position: [0, 1, 50], size: [2, 2, 2] },
    killHeight: -5,
    medals: { gold: 10, silver: 20, bronze: 30 },
    elements,
    ...overrides,
  };
}

export function testLevel(
  elements: Partial<LevelElement>[] | unknown[] = [],
  overrides: Record<string, unknown> = {},
): LevelData {
  return parseLevel(levelJson(elements as unknown[], overrides), 'test.json');
}
