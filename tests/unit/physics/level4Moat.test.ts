import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseLevel } from '../../../src/game/levels/parseLevel';
import { BALL_MATERIALS } from '../../../src/game/rules/materials';
import { elementsOfType } from '../../../src/game/levels/levelSchema';
import { FORWARD, NONE, stickOver, withSim } from './harness';
import { TICK_RATE } from '../../../src/core/constants';

/**
 * Level 4 as shipped: a moat that a wood ball floats across and leaves up a ramp, or crosses dry on
 * a floating bridge (right) or a ferry raft (left).
 */
const LEVEL_4 = parseLevel(readFileSync('levels/level-4.json', 'utf8'), 'levels/level-4.json');
const moat = LEVEL_4.elements.find((e) => e.type === 'water')!;
const surface = moat.position[1] + moat.size[1] / 2;
const floor = moat.position[1] - moat.size[1] / 2;
const [zIn, zOut] = [moat.position[2] - moat.size[2] / 2, moat.position[2] + moat.size[2] / 2];
const bridge = LEVEL_4.elements.find((e) => e.type === 'floatingBridge')!;

describe('level 4: the moat (analytic fallback water)', () => {
  it('a wood ball rolled in floats across, its bottom below the surface and far above the floor, and climbs out', async () => {
    const start: [number, number, number] = [0, 5.5, zIn - 3];
    const run = await withSim(
      { ...LEVEL_4, spawn: { ...LEVEL_4.spawn, position: start } },
      ({ tick, events }) => {
        let lowest = Infinity;
        let s = tick(FORWARD);
        for (let i = 0; i < 15 * TICK_RATE && s.ball.position[2] < zOut + 2; i++) {
          s = tick(FORWARD);
          const [, y, z] = s.ball.position;
          if (z > zIn + 4 && z < zOut - 4) lowest = Math.min(lowest, y - BALL_MATERIALS.wood.radius);
        }
        return { z: s.ball.position[2], lowest, lost: events.some((e) => e.type === 'lifeLost') };
      },
    );
    expect(run.lost).toBe(false);
    expect(run.z).toBeGreaterThan(zOut + 2);
    // Afloat once the plunge of its entry is over: wet (700 kg/m³ floats 0.68 of its diameter deep)
    // but well clear of the floor, 1.6 m down.
    expect(run.lowest).toBeLessThan(surface);
    expect(run.lowest).toBeGreaterThan(floor + 0.4);
  });

  /** A ball started on the shore in line with the bridge, rolled along it; its lowest bottom over the moat's middle. */
  const overTheBridge = (material: 'wood' | 'rock') =>
    withSim(
      { ...LEVEL_4, spawn: { ...LEVEL_4.spawn, material, position: [bridge.from[0], 5.5, zIn - 3] } },
      ({ tick, events }) => {
        let lowest = Infinity;
        let s = tick(FORWARD);
        for (let i = 0; i < 12 * TICK_RATE && s.ball.position[2] < zOut + 2; i++) {
          s = tick(FORWARD);
          const [, y, z] = s.ball.position;
          if (z > zIn + 2 && z < zOut - 2) lowest = Math.min(lowest, y - BALL_MATERIALS[material].radius);
        }
        return { z: s.ball.position[2], lowest, lost: events.some((e) => e.type === 'lifeLost') };
      },
    );

  it('the floating bridge carries wood across dry, and a rock ball pushes its planks under', async () => {
    const wood = await overTheBridge('wood');
    expect(wood.lost).toBe(false);
    expect(wood.z).toBeGreaterThan(zOut + 2);
    // 600 kg/m³ planks 0.6 m thick ride 0.24 m proud; wood (366 kg) presses one plank down by less than that.
    expect(wood.lowest).toBeGreaterThan(surface);
    // Rock (1,361 kg) is more than a plank's 0.24 m of reserve holds, even shared with its neighbours: the deck goes under.
    const rock = await overTheBridge('rock');
    console.log(
      `over the bridge, lowest ball bottom from the surface: wood ${(wood.lowest - surface).toFixed(2)} m, rock ${(rock.lowest - surface).toFixed(2)} m`,
    );
    expect(rock.lowest).toBeLessThan(surface - 0.1);
  });

  /**
   * Boards the raft from the shore at the moat's near end and rides it across, the stick keeping the
   * ball over the deck (stickOver), then rolls off forward onto the far shore once the raft rests there.
   */
  const rideRaft = (material: 'wood' | 'rock') => {
    const [raft] = elementsOfType(LEVEL_4, 'raft');
    return withSim(
      { ...LEVEL_4, spawn: { ...LEVEL_4.spawn, material, position: [raft.from[0], 5.5, zIn - 1] } },
      ({ sim, tick, events }) => {
        let s = tick(NONE);
        let lowest = Infinity;
        const deckIndex = sim.floatingBodyStates().length - 1; // the raft comes after the bridge's planks
        for (let t = 0; t < (raft.period / 2 + 2) * TICK_RATE && s.ball.position[2] < zOut + 1; t++) {
          const deck = sim.floatingBodyStates()[deckIndex];
          const atFarEnd = t > (raft.period / 2) * TICK_RATE;
          s = tick({
            ...NONE,
            moveX: stickOver(deck, s.ball, 0),
            moveY: atFarEnd ? 1 : stickOver(deck, s.ball, 2),
          });
          if (s.ball.position[2] > zIn + 1 && s.ball.position[2] < zOut - 1)
            lowest = Math.min(lowest, s.ball.position[1] - BALL_MATERIALS[material].radius);
        }
        return { z: s.ball.position[2], lowest, lost: events.some((e) => e.type === 'lifeLost') };
      },
    );
  };

  it('the ferry raft carries wood across dry, onto the far shore; rock, boarding at its end, tips it and goes in', async () => {
    const wood = await rideRaft('wood');
    const rock = await rideRaft('rock');
    console.log(
      `on the raft, lowest ball bottom from the surface: wood ${(wood.lowest - surface).toFixed(2)} m (ends at z ${wood.z.toFixed(1)}), rock ${(rock.lowest - surface).toFixed(2)} m`,
    );
    expect(wood.lost).toBe(false);
    expect(wood.lowest).toBeGreaterThan(surface);
    expect(wood.z).toBeGreaterThan(zOut + 1);
    // 1,361 kg of rock is within the raft's 0.35 m × 4.8 m² = 1,680 kg of reserve when centred, but it
    // boards at the end: that end goes under and the rock rolls off into the moat.
    expect(rock.lowest).toBeLessThan(surface);
  });
});
