import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { LevelData } from '../../../src/game/levels/levelSchema';
import { parseLevel } from '../../../src/game/levels/parseLevel';
import { FORWARD, NONE, withSim } from './harness';
import { TICK_RATE } from '../../../src/core/constants';
import type { BallMaterialName } from '../../../src/game/levels/ballMaterialNames';

/**
 * Level 2's puzzle as shipped: only rock moves the crate onto the gate's plate,
 * and only paper crosses the fragile bridge. Each case starts the ball where the
 * player would stand, as the material under test.
 */
const LEVEL_2 = parseLevel(readFileSync('levels/level-2.json', 'utf8'), 'levels/level-2.json');
/** In the slot between the backstop and the crate, centred behind it. */
const BEHIND_CRATE: [number, number, number] = [4.5, 0.5, 23.05];
/** On the path after the gate, just before the fragile bridge. */
const BEFORE_FRAGILE_BRIDGE: [number, number, number] = [0, 0.5, 48.5];

function startingAt(position: [number, number, number], material: BallMaterialName): LevelData {
  return { ...LEVEL_2, spawn: { ...LEVEL_2.spawn, position, material } };
}

describe('level 2: rock opens the gate, paper crosses the fragile bridge', () => {
  it('the main line does not solve itself: rolling straight on as wood meets no switcher and stops at the gate', async () => {
    await withSim(LEVEL_2, ({ tick, events }) => {
      const s = tick(FORWARD, 15 * TICK_RATE);
      expect(events.map((e) => e.type)).toEqual(['checkpoint']);
      expect(s.ball.material).toBe('wood');
      expect(s.ball.position[2]).toBeGreaterThan(38);
      expect(s.ball.position[2]).toBeLessThan(40);
    });
  });

  const pushCrate = (material: BallMaterialName) =>
    withSim(startingAt(BEHIND_CRATE, material), ({ sim, tick, events }) => {
      tick(FORWARD, 25 * TICK_RATE);
      const crate = sim.levelRoot.getChildMeshes().find((m) => m.name === 'crate')!;
      return { opened: events.some((e) => e.type === 'gateOpened'), crateZ: crate.position.z };
    });

  it('rock pushes the crate onto the plate and the gate opens', async () => {
    const rock = await pushCrate('rock');
    expect(rock.opened).toBe(true);
    expect(rock.crateZ).toBeGreaterThan(32.5);
  });

  it('wood cannot: pushing for 25 s leaves the crate where it was and the gate shut', async () => {
    const wood = await pushCrate('wood');
    expect(wood.opened).toBe(false);
    expect(wood.crateZ).toBeLessThan(24.6);
  });

  it('wood ramming the crate again and again does not get it onto the plate either', async () => {
    await withSim(startingAt(BEHIND_CRATE, 'wood'), ({ sim, tick, events }) => {
      for (let ram = 0; ram < 20; ram++) {
        tick({ ...NONE, moveY: -1 }, TICK_RATE); // back off as far as the slot allows
        tick(FORWARD, 2 * TICK_RATE);
      }
      const crate = sim.levelRoot.getChildMeshes().find((m) => m.name === 'crate')!;
      // A 4.5 t block takes a wood ram as a nudge: measured 2.3 m over these 20 rams, 8.4 m are needed.
      expect(crate.position.z - 24.1).toBeLessThan(3.5);
      expect(events.some((e) => e.type === 'gateOpened')).toBe(false);
    });
  });

  it('the shut gate holds back even a rock ball', async () => {
    await withSim(startingAt([0, 0.5, 36], 'rock'), ({ tick, events }) => {
      const s = tick(FORWARD, 5 * TICK_RATE);
      expect(s.ball.position[2]).toBeLessThan(40);
      expect(events).toEqual([]);
    });
  });

  it('a crate not yet on the plate goes back home when the ball respawns', async () => {
    await withSim(startingAt(BEHIND_CRATE, 'rock'), ({ sim, tick }) => {
      const crate = sim.levelRoot.getChildMeshes().find((m) => m.name === 'crate')!;
      tick(FORWARD, 5 * TICK_RATE);
      expect(crate.position.z).toBeGreaterThan(25);
      tick({ ...NONE, restart: true });
      tick(NONE, 10);
      expect(crate.position.z).toBeCloseTo(24.1, 2);
    });
  });

  const crossFragileBridge = (material: BallMaterialName) =>
    withSim(startingAt(BEFORE_FRAGILE_BRIDGE, material), ({ tick, events }) => {
      const s = tick(FORWARD, 8 * TICK_RATE);
      return { z: s.ball.position[2], types: events.map((e) => e.type), status: s.status };
    });

  it('paper crosses the fragile bridge to the goal', async () => {
    const paper = await crossFragileBridge('paper');
    expect(paper.types).not.toContain('bridgeCollapsed');
    expect(paper.types).not.toContain('lifeLost');
    expect(paper.status).toBe('complete');
  });

  for (const material of ['wood', 'rock'] as const) {
    it(`${material} breaks the fragile bridge and falls`, async () => {
      const heavy = await crossFragileBridge(material);
      expect(heavy.types.slice(0, 2)).toEqual(['bridgeCollapsed', 'lifeLost']);
      expect(heavy.status).toBe('playing');
    });
  }

  it('the fallen bridge is back in place after the respawn: a wrong-material try costs a life, not the level', async () => {
    await withSim(startingAt(BEFORE_FRAGILE_BRIDGE, 'wood'), ({ sim, tick, events }) => {
      const plank = sim.levelRoot.getChildMeshes().find((m) => m.name === 'bridge-2-6')!;
      const home = plank.position.y;
      let lowest = home;
      for (let i = 0; i < 8 * TICK_RATE && !events.some((e) => e.type === 'lifeLost'); i++) {
        tick(FORWARD);
        lowest = Math.min(lowest, plank.position.y);
      }
      expect(events.map((e) => e.type)).toEqual(['bridgeCollapsed', 'lifeLost', 'respawn']);
      expect(lowest).toBeLessThan(home - 5); // it did fall
      tick(NONE, 2);
      expect(plank.position.y).toBeCloseTo(home, 6);
    });
  });
});
