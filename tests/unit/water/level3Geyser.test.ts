import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseLevel } from '../../../src/game/levels/parseLevel';
import { NONE, stickOver, withSim } from '../physics/harness';
import { TICK_RATE } from '../../../src/core/constants';

/**
 * Level 3's first geyser on SPH water (GameSimulation, CPU fluid, low quality; only that pool
 * runs): the jet lifts a floating wooden ball out of the water and onto the ledge beyond, with the
 * player holding forward and keeping the ball over the jet's line. A 0.9 m, 7.7 m/s jet (20 m³/s)
 * did not: its outflow held the ball back 1.4 m short, its downflow held it 0.3–0.5 m deep.
 */
const LEVEL_3 = parseLevel(readFileSync('levels/level-3.json', 'utf8'), 'levels/level-3.json');

describe("level 3's first geyser on SPH water (CPU fluid)", () => {
  it('lifts wood from the pool onto the ledge', async () => {
    const geyser = LEVEL_3.elements.find((e) => e.type === 'geyser' && e.position[2] < 30);
    const pools = LEVEL_3.elements.filter((e) => e.type === 'water');
    const pool = pools.find((w) => w.type === 'water' && Math.abs(w.position[2] - 23) < 1);
    if (geyser?.type !== 'geyser' || pool?.type !== 'water') throw new Error('level 3 lost its first pool');
    const ledgeZ = pool.position[2] + pool.size[2] / 2;
    const level = {
      ...LEVEL_3,
      spawn: {
        ...LEVEL_3.spawn,
        position: [0, 0.2, geyser.position[2] - 3] as [number, number, number],
        material: 'wood' as const,
      },
      elements: LEVEL_3.elements.filter((e) => e.type !== 'water' || e === pool),
    };
    await withSim(
      level,
      ({ sim, tick, events }) => {
        const still = { position: [geyser.position[0], 0, 0], velocity: [0, 0, 0] };
        let s = tick();
        let highest = -Infinity;
        for (let t = 0; t < 5 * TICK_RATE && !(s.ball.position[2] > ledgeZ + 1.5); t++) {
          s = tick(t < TICK_RATE / 4 ? NONE : { ...NONE, moveY: 1, moveX: stickOver(still, s.ball, 0) });
          highest = Math.max(highest, s.ball.position[1]);
        }
        const over = s.ball.position[2] > ledgeZ + 1.5;
        if (over) s = tick(NONE, TICK_RATE / 2); // lands and rolls on
        console.log(
          `level 3 geyser (${sim.snapshot().water[0].particles} particles): the ball rose to y = ${highest.toFixed(2)}, at z = ${s.ball.position[2].toFixed(2)}, y = ${s.ball.position[1].toFixed(2)} after ${(s.tick / TICK_RATE).toFixed(1)} s`,
        );
        expect(over).toBe(true);
        // Resting on the ledge (its top is y = 0, the ball's radius 0.5 m), not in the water below it.
        expect(s.ball.position[2]).toBeGreaterThan(ledgeZ + 1);
        expect(s.ball.position[1]).toBeCloseTo(0.5, 1);
        expect(events.some((e) => e.type === 'lifeLost')).toBe(false);
      },
      { water: 'cpu', waterQuality: 'low' },
    );
  }, 300_000);
});
