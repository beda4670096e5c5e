import { describe, expect, it } from 'vitest';
import { TICK_RATE } from '../../../src/core/constants';
import type { CpuFluidPool } from '../../../src/game/water/fluidPool';
import { levelWith, withFluidSim } from './pools';

/** A 3.2 × 1.2 × 2 m pool (d = 0.2 m) and a 1 m, 3 t block parked on dry land beside it. */
function poolAndBlock() {
  return levelWith(
    [
      { type: 'box', position: [0, -1.75, 0], size: [4, 0.5, 3] },
      { type: 'water', id: 'pool', position: [0, -0.9, 0], size: [3.2, 1.2, 2], spacing: 0.2 },
      { type: 'box', position: [0, -0.25, 6], size: [4, 0.5, 4] },
      { type: 'pushBox', id: 'block', position: [0, 0.5, 6], size: [1, 1, 1], mass: 3000 },
    ],
    { position: [1.5, 0.5, 7], material: 'rock' },
  );
}

/** The height under which 95% of the pool's particles lie: its surface, spray left out. */
function surface(pool: CpuFluidPool): number {
  const s = pool.solver;
  const ys = Array.from({ length: s.count }, (_, i) => s.positions[4 * i + 1]).sort((a, b) => a - b);
  return ys[Math.floor(0.95 * ys.length)];
}

describe('a pool rebuilt around a body sunk in it (GameSimulation, CPU pools)', () => {
  it('holds the water it had, standing where it stood, not a box’s worth less', async () => {
    const run = await withFluidSim(poolAndBlock(), async ({ sim, tick, events }) => {
      const settle = async (seconds: number) => {
        for (let t = 0; t < seconds * TICK_RATE; t++) {
          tick();
          await new Promise((resolve) => setTimeout(resolve, 0)); // a rebuild lands between ticks
        }
      };
      await settle(0.5);
      const start = sim.fluidPools[0] as CpuFluidPool;
      const dry = { particles: start.solver.count, surface: surface(start) };
      sim.placeFloatingBody(0, [0, 0.1, 0]); // just over the water: it falls in and sinks
      await settle(3);
      const sunkPool = sim.fluidPools[0] as CpuFluidPool;
      const sunk = { surface: surface(sunkPool), block: sim.floatingBodyStates()[0].position[1] };
      sunkPool.solver.positions[4 * 5 + 1] = Number.NaN;
      await settle(3);
      const rebuilt = sim.fluidPools[0] as CpuFluidPool;
      const resets = events.filter((e) => e.type === 'waterReset').length;
      return {
        dry,
        sunk,
        resets,
        replaced: rebuilt !== sunkPool,
        particles: rebuilt.solver.count,
        surface: surface(rebuilt),
      };
    });
    console.log(JSON.stringify(run));
    const d = 0.2;
    // The block sank to the floor (its centre 0.5 m over the floor at −1.5) and raised the water:
    // its 1 m³, all under, over the pool's 6.4 m² is 0.16 m (read here by whole layers, and some
    // of it in the waves: more than half of that).
    expect(run.sunk.block).toBeLessThan(-0.9);
    expect(run.sunk.surface - run.dry.surface).toBeGreaterThan(0.5 * (1 / 6.4));
    expect(run.resets).toBe(1);
    expect(run.replaced).toBe(true);
    // Rebuilt around it: every particle back, the surface where it stood before the reset.
    expect(run.particles).toBe(run.dry.particles);
    expect(Math.abs(run.surface - run.sunk.surface)).toBeLessThan(d / 2);
  });
});
