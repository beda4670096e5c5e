import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseLevel } from '../../../src/game/levels/parseLevel';
import type { CpuFluidPool } from '../../../src/game/water/fluidPool';
import { poolSpacing } from '../../../src/game/water/poolScene';
import { FORWARD, withSim } from '../physics/harness';
import { waterLevel } from '../fluid/tanks';
import { TICK_RATE } from '../../../src/core/constants';

/**
 * Level 3's ditch on SPH water (GameSimulation, CPU fluid, low quality): the crate that wood
 * pushes in floats by the fluid's pressure and carries the ball across dry. Only the ditch runs as
 * a pool here: the level's two big pools are not on this path and would cost minutes.
 */
const LEVEL_3 = parseLevel(readFileSync('levels/level-3.json', 'utf8'), 'levels/level-3.json');

describe("level 3's ditch on SPH water (CPU fluid)", () => {
  it('the crate that wood pushes in floats, its bottom clear of the floor, and wood rolls across it dry', async () => {
    const ditch = LEVEL_3.elements.find((e) => e.type === 'water' && e.id === 'ditch');
    const crate = LEVEL_3.elements.find((e) => e.type === 'pushBox' && e.id === 'crate');
    if (ditch?.type !== 'water' || crate?.type !== 'pushBox')
      throw new Error('level 3 lost its ditch or crate');
    const [sx, sy, sz] = crate.size;
    const floorY = ditch.position[1] - ditch.size[1] / 2;
    const farEdge = ditch.position[2] + ditch.size[2] / 2;
    const d = poolSpacing(ditch, 'low');
    // The crate starts with its centre 0.2 m short of the ditch's near edge, the ball right behind
    // it: the SPH pool costs the same every tick, and the level's 2 m of pushing on dry deck (the
    // analytic test's) is not this test.
    const nearEdge = ditch.position[2] - ditch.size[2] / 2;
    const crateZ = nearEdge - 0.2;
    const level = {
      ...LEVEL_3,
      spawn: {
        ...LEVEL_3.spawn,
        position: [0, 0.5, crateZ - sz / 2 - 0.55] as [number, number, number],
        material: 'wood' as const,
      },
      elements: LEVEL_3.elements
        .filter((e) => e.type !== 'water' || e === ditch)
        .map((e) =>
          e === crate
            ? { ...crate, position: [0, crate.position[1], crateZ] as [number, number, number] }
            : e,
        ),
    };
    await withSim(
      level,
      ({ sim, tick, events }) => {
        const pool = sim.fluidPools[0] as CpuFluidPool;
        const crateBody = () => pool.solver.bodies[1];
        let lowestCrateBottom = Infinity;
        let lowestBallClearance = Infinity; // the ball's bottom over the water while on the crate
        let ticksOnCrate = 0;
        let s = tick();
        for (let t = 0; t < 8 * TICK_RATE && s.ball.position[2] < farEdge + 1; t++) {
          s = tick(FORWARD);
          const [bx, by, bz] = crateBody().position;
          if (by >= 0) continue; // still on the deck (its top is y = 0)
          lowestCrateBottom = Math.min(lowestCrateBottom, by - sy / 2);
          const [x, y, z] = s.ball.position;
          const onCrate = Math.abs(x - bx) < sx / 2 && Math.abs(z - bz) < sz / 2;
          if (!onCrate || t % 6 !== 0) continue;
          const surface = waterLevel(
            pool.solver,
            d,
            (px, pz) => Math.abs(px - bx) > sx / 2 + d || Math.abs(pz - bz) > sz / 2 + d,
          );
          lowestBallClearance = Math.min(lowestBallClearance, y - s.ball.radius - surface);
          ticksOnCrate++;
        }
        console.log(
          `ditch (d = ${d.toFixed(3)} m): the crate's lowest bottom ${(lowestCrateBottom - floorY).toFixed(2)} m above the floor; ball's lowest bottom on it ${lowestBallClearance.toFixed(2)} m above the water (${ticksOnCrate} samples); ball at z = ${s.ball.position[2].toFixed(2)} after ${(s.tick / TICK_RATE).toFixed(1)} s`,
        );
        // Sunk, its bottom would sit on the floor (within a particle layer): it floats well above.
        expect(lowestCrateBottom - floorY).toBeGreaterThan(0.3);
        expect(ticksOnCrate).toBeGreaterThan(3);
        expect(lowestBallClearance).toBeGreaterThan(0);
        expect(s.ball.position[2]).toBeGreaterThan(farEdge + 1);
        expect(events.some((e) => e.type === 'lifeLost')).toBe(false);
      },
      { water: 'cpu', waterQuality: 'low' },
    );
  }, 240_000);
});
