import type { LevelData } from '../../../src/game/levels/levelSchema';
import { parseLevel } from '../../../src/game/levels/parseLevel';
import type { BallMaterialName } from '../../../src/game/rules/materials';
import type { GameEvent } from '../../../src/game/rules/events';
import type { GameSimulation, GameSnapshot, InputFrame } from '../../../src/game/simulation/GameSimulation';
import { createHeadlessSimulation } from '../../../src/game/simulation/headless';
import { loadHavokNode } from '../../../src/physics/havokNode';

export const NONE: InputFrame = { moveX: 0, moveY: 0, rotateView: 0, raiseView: false, restart: false };
export const FORWARD: InputFrame = { ...NONE, moveY: 1 };

/** A level of the given elements with a spawn, far-away goal and kill height. */
export function level(
  elements: unknown[],
  spawn: { position: [number, number, number]; material?: BallMaterialName },
  killHeight = -5,
): LevelData {
  return parseLevel(
    {
      schemaVersion: 1,
      id: 'test',
      name: 'Test',
      timeOfDay: 12,
      spawn: { material: 'wood', ...spawn },
      goal: { position: [0, 1, 900], size: [1, 1, 1] },
      killHeight,
      medals: { gold: 1, silver: 2, bronze: 3 },
      elements,
    },
    'test.json',
  );
}

export const floor = (z0: number, z1: number, width = 10) => ({
  type: 'box',
  position: [0, -0.5, (z0 + z1) / 2],
  size: [width, 1, z1 - z0],
});

/** Runs a level headless; `run` gets a ticker that collects every event. */
export async function withSim<T>(
  data: LevelData,
  run: (api: {
    sim: GameSimulation;
    tick: (input?: InputFrame, n?: number) => GameSnapshot;
    events: GameEvent[];
  }) => T | Promise<T>,
  water?: Parameters<typeof createHeadlessSimulation>[3],
): Promise<T> {
  const havok = await loadHavokNode();
  const { sim, dispose } = await createHeadlessSimulation(data, havok, undefined, water);
  const events: GameEvent[] = [];
  const tick = (input: InputFrame = NONE, n = 1) => {
    for (let i = 0; i < n; i++) {
      sim.tick(input);
      events.push(...sim.drainEvents());
    }
    return sim.snapshot();
  };
  try {
    return await run({ sim, tick, events });
  } finally {
    dispose();
  }
}
