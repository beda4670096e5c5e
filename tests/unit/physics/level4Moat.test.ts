import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseLevel } from '../../../src/game/levels/parseLevel';
import { TICK_RATE } from '../../../src/game/rules/tickRate';
import { FORWARD, withSim } from './harness';

/** Level 4 as shipped: its moat is crossed on a floating bridge of planks. */
const LEVEL_4 = parseLevel(readFileSync('levels/level-4.json', 'utf8'), 'levels/level-4.json');
const moat = LEVEL_4.elements.find((e) => e.type === 'water')!;
const surface = moat.position[1] + moat.size[1] / 2;
const [zIn, zOut] = [moat.position[2] - moat.size[2] / 2, moat.position[2] + moat.size[2] / 2];

describe('level 4: the moat is crossed on a floating bridge (analytic fallback water)', () => {
  it('a wood ball rolled from the platform rides the planks to the far shore and never gets wet', async () => {
    const start: [number, number, number] = [0, 5.5, zIn - 3];
    const run = await withSim(
      { ...LEVEL_4, spawn: { ...LEVEL_4.spawn, position: start } },
      ({ tick, events }) => {
        let lowest = Infinity;
        let s = tick(FORWARD);
        for (let i = 0; i < 12 * TICK_RATE && s.ball.position[2] < zOut + 2; i++) {
          s = tick(FORWARD);
          const [, y, z] = s.ball.position;
          if (z > zIn && z < zOut) lowest = Math.min(lowest, y - 0.5);
        }
        return { z: s.ball.position[2], lowest, lost: events.some((e) => e.type === 'lifeLost') };
      },
    );
    expect(run.lost).toBe(false);
    expect(run.z).toBeGreaterThan(zOut + 2);
    // The ball's bottom stays above the water all the way across (the deck sinks 0.09 m under its own weight).
    expect(run.lowest).toBeGreaterThan(surface);
  });

  it('without the bridge the same roll ends in the water', async () => {
    const start: [number, number, number] = [0, 5.5, zIn - 3];
    const level = {
      ...LEVEL_4,
      spawn: { ...LEVEL_4.spawn, position: start },
      elements: LEVEL_4.elements.filter((e) => e.type !== 'floatingBridge'),
    };
    const lowest = await withSim(level, ({ tick }) => {
      let min = Infinity;
      for (let i = 0; i < 6 * TICK_RATE; i++) min = Math.min(min, tick(FORWARD).ball.position[1] - 0.5);
      return min;
    });
    expect(lowest).toBeLessThan(surface - 0.2);
  });
});
