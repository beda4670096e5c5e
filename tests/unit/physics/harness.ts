import type { LevelData } from '../../../src/game/levels/levelSchema';
import { parseLevel } from '../../../src/game/levels/parseLevel';
import type { GameEvent } from '../../../src/game/rules/events';
import { NEUTRAL_INPUT, type InputFrame } from '../../../src/core/input';
import type { GameSimulation, GameSnapshot } from '../../../src/game/simulation/GameSimulation';
import { createHeadlessSimulation } from '../../../src/game/simulation/headless';
import { loadHavokNode } from '../../../src/physics/havokNode';
import type { BallMaterialName } from '../../../src/game/levels/ballMaterialNames';

export const NONE = NEUTRAL_INPUT;
export const FORWARD: InputFrame = { ...NONE, moveY: 1 };

/**
 * A player's stick along one axis (0: x, 2: z, camera heading 0) that keeps the ball over a moving
 * deck: by how far and how fast the ball is off the deck's centre. A free ball rolls back off a deck
 * that accelerates under it, and down one that its weight tips.
 */
export function stickOver(
  deck: { position: readonly number[]; velocity: readonly number[] },
  ball: { position: readonly number[]; velocity: readonly number[] },
  axis: 0 | 2,
): number {
  const push =
    1.5 * (deck.position[axis] - ball.position[axis]) + 0.8 * (deck.velocity[axis] - ball.velocity[axis]);
  return Math.max(-1, Math.min(1, push));
}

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
