import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { LevelData } from '../../../src/game/levels/levelSchema';
import { parseLevel } from '../../../src/game/levels/parseLevel';
import { FORWARD, withSim } from './harness';
import { TICK_RATE } from '../../../src/core/constants';
import type { BallMaterialName } from '../../../src/game/levels/ballMaterialNames';

/**
 * Level 3 as shipped: a ditch that only the floating crate lets a ball across; only a floating ball
 * crosses the first pool (rock sinks, paper dissolves), and only its geyser lifts it onto the ledge
 * beyond; only rock passes the second's barrier.
 */
const LEVEL_3 = parseLevel(readFileSync('levels/level-3.json', 'utf8'), 'levels/level-3.json');

const FIRST_CHECKPOINT: [number, number, number] = [0, 0.5, 15];
const DITCH = LEVEL_3.elements.find((e) => e.type === 'water' && e.id === 'ditch') as {
  position: number[];
  size: number[];
};
const DITCH_FAR_EDGE = DITCH.position[2] + DITCH.size[2] / 2;

function startingAt(position: [number, number, number], material: BallMaterialName): LevelData {
  return { ...LEVEL_3, spawn: { ...LEVEL_3.spawn, position, material } };
}

/** Rolls forward from the first checkpoint into the first pool for 10 s. */
const crossFirstPool = (material: BallMaterialName) =>
  withSim(startingAt(FIRST_CHECKPOINT, material), ({ tick, events }) => {
    let s = tick(FORWARD);
    for (let i = 0; i < 10 * TICK_RATE && !events.some((e) => e.type === 'lifeLost'); i++) s = tick(FORWARD);
    // Spawned on the first checkpoint: its activation is not what these tests look at.
    return { z: s.ball.position[2], types: events.map((e) => e.type).filter((t) => t !== 'checkpoint') };
  });

/**
 * From the spawn platform, straight at the crate and the ditch beyond it for 10 s: the ball's z at
 * the end, whether it lost a life, the crate's lowest corner.
 */
const pushCrateIntoDitch = (material: BallMaterialName, crate = true) =>
  withSim(
    {
      ...startingAt([0, 0.5, 4.5], material),
      elements: LEVEL_3.elements.filter((e) => crate || e.type !== 'pushBox'),
    },
    ({ sim, tick, events }) => {
      const s = tick(FORWARD, 10 * TICK_RATE);
      const box = sim.levelRoot.getChildMeshes().find((m) => m.name === 'crate');
      return {
        z: s.ball.position[2],
        y: s.ball.position[1],
        crateY: box?.position.y ?? NaN,
        lost: events.some((e) => e.type === 'lifeLost'),
      };
    },
  );

describe('level 3: a ditch that the crate bridges by floating in it', () => {
  it('wood pushes the crate into the ditch, where it floats, and rolls across on it', async () => {
    const run = await pushCrateIntoDitch('wood');
    expect(run.lost).toBe(false);
    expect(run.z).toBeGreaterThan(DITCH_FAR_EDGE + 1);
    // Afloat: its bottom above the ditch's floor, its top near the deck.
    expect(run.crateY - 0.4).toBeGreaterThan(DITCH.position[1] - DITCH.size[1] / 2 + 0.2);
  });

  it('without the crate, a ball that rolls into the ditch floats there and cannot climb out', async () => {
    const run = await pushCrateIntoDitch('wood', false);
    expect(run.z).toBeLessThan(DITCH_FAR_EDGE);
    expect(run.y).toBeLessThan(0);
  });

  it('paper is too light to move the crate', async () => {
    const run = await pushCrateIntoDitch('paper');
    expect(run.z).toBeLessThan(7.5 - 1.3);
  });

  it('rock pushes it in but sinks it and stays in the ditch', async () => {
    const run = await pushCrateIntoDitch('rock');
    expect(run.z).toBeLessThan(DITCH_FAR_EDGE);
  });
});

describe('level 3: crossing the pools needs a floating ball', () => {
  it('the ball arrives as paper, so the player has to choose', () => {
    expect(LEVEL_3.spawn.material).toBe('paper');
  });

  for (const material of ['wood', 'rubber'] as const) {
    it(`${material} floats across the first pool and climbs out`, async () => {
      const run = await crossFirstPool(material);
      expect(run.types).toEqual([]);
      expect(run.z).toBeGreaterThan(31);
    });
  }

  it('the first pool ends at a ledge: without its geyser a floating ball stays in the water below it', async () => {
    const noGeyser = {
      ...startingAt(FIRST_CHECKPOINT, 'wood'),
      elements: LEVEL_3.elements.filter((e) => !(e.type === 'geyser' && e.position[2] < 30)),
    };
    const z = await withSim(noGeyser, ({ tick }) => tick(FORWARD, 10 * TICK_RATE).ball.position[2]);
    expect(z).toBeLessThan(30);
  });

  it('paper dissolves in the first pool', async () => {
    expect((await crossFirstPool('paper')).types).toEqual(['dissolving', 'lifeLost', 'respawn']);
  });

  it('rock sinks in the first pool', async () => {
    expect((await crossFirstPool('rock')).types).toEqual(['lifeLost', 'respawn']);
  });

  const rollOntoPlate = (material: BallMaterialName) =>
    withSim(startingAt([3, 0.5, 33], material), ({ tick, events }) => {
      tick(FORWARD, 1.5 * TICK_RATE);
      return events.some((e) => e.type === 'gateOpened');
    });

  it('the plate before the second pool opens its gate for rock only', async () => {
    expect(await rollOntoPlate('wood')).toBe(false);
    expect(await rollOntoPlate('rock')).toBe(true);
  });

  /** From the second checkpoint into the second pool, for 12 s: the gate is opened first. */
  const crossSecondPool = (material: BallMaterialName) =>
    withSim(
      { ...startingAt([0, 0.5, 40], material), elements: LEVEL_3.elements.filter((e) => e.type !== 'gate') },
      ({ tick }) => {
        let s = tick(FORWARD);
        for (let i = 0; i < 12 * TICK_RATE; i++) s = tick(FORWARD);
        return s.ball.position;
      },
    );

  it('the second pool is a channel: rock rolls along its floor under the barrier, a floating ball is stopped by it', async () => {
    const barrier = LEVEL_3.elements.find(
      (e) => e.type === 'box' && e.surface === 'wood' && e.position[2] > 45,
    )!;
    const barrierZ = (barrier as { position: number[] }).position[2];
    const rock = await crossSecondPool('rock');
    const wood = await crossSecondPool('wood');
    expect(rock[2]).toBeGreaterThan(barrierZ + 5);
    expect(wood[2]).toBeLessThan(barrierZ);
    expect(wood[1]).toBeGreaterThan(-1); // afloat against it
  });
});
