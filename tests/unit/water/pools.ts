import type { LevelData } from '../../../src/game/levels/levelSchema';
import { parseLevel } from '../../../src/game/levels/parseLevel';
import type { GameEvent } from '../../../src/game/rules/events';
import { NEUTRAL_INPUT, type InputFrame } from '../../../src/core/input';
import type { GameSimulation, GameSnapshot } from '../../../src/game/simulation/GameSimulation';
import { withSim } from '../physics/harness';
import type { BallMaterialName } from '../../../src/game/levels/ballMaterialNames';

export const NONE = NEUTRAL_INPUT;

/** A version-2 level of the given elements, its goal far away. */
export function levelWith(
  elements: unknown[],
  spawn: { position: [number, number, number]; material: BallMaterialName },
): LevelData {
  return parseLevel(
    {
      schemaVersion: 2,
      id: 'pool-test',
      name: 'Pool test',
      timeOfDay: 12,
      spawn,
      goal: { position: [0, 1, 900], size: [1, 1, 1] },
      killHeight: -10,
      medals: { gold: 1, silver: 2, bronze: 3 },
      elements,
    },
    'pool-test.json',
  );
}

/**
 * A pool 1 m deep whose water runs from y = −1.5 to −0.5 on a floor box, `width` × `length` wide,
 * at spacing d (the ball's radius, 0.5 m, is 5 spacings at d = 0.1).
 */
export function poolLevel(
  material: BallMaterialName,
  spawnY: number,
  options: { width?: number; length?: number; spacing?: number; extra?: unknown[]; spawnX?: number } = {},
): LevelData {
  const width = options.width ?? 2;
  const length = options.length ?? width;
  return levelWith(
    [
      { type: 'box', position: [0, -1.75, 0], size: [length + 1, 0.5, width + 1] },
      { type: 'water', position: [0, -1, 0], size: [length, 1, width], spacing: options.spacing ?? 0.1 },
      ...(options.extra ?? []),
    ],
    { position: [options.spawnX ?? 0, spawnY, 0], material },
  );
}

export const POOL_FLOOR = -1.5;
export const POOL_SURFACE = -0.5;

/** Runs a level headless with the CPU fluid; `run` gets a ticker that collects every event. */
export function withFluidSim<T>(
  data: LevelData,
  run: (api: {
    sim: GameSimulation;
    tick: (input?: InputFrame) => GameSnapshot;
    events: GameEvent[];
  }) => T | Promise<T>,
): Promise<T> {
  return withSim(data, run, { water: 'cpu' });
}

/** Volume fraction of a sphere of radius R below a level `depth` above its lowest point. */
export function capFraction(radius: number, depth: number): number {
  const h = Math.min(Math.max(depth, 0), 2 * radius);
  return (Math.PI * h * h * (3 * radius - h)) / 3 / ((4 / 3) * Math.PI * radius ** 3);
}
