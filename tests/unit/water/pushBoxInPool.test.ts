import { describe, expect, it } from 'vitest';
import { CpuFluidPool } from '../../../src/game/water/fluidPool';
import { waterLevel } from '../fluid/tanks';
import { POOL_FLOOR, POOL_SURFACE, levelWith, withFluidSim } from './pools';
import { TICK_RATE } from '../../../src/core/constants';

/** Push boxes in an SPH pool (GameSimulation, CPU fluid): they float or sink by their density alone. */
describe('a push box in a pool of SPH water (GameSimulation, CPU fluid)', () => {
  const d = 0.1;

  for (const density of [500, 2000]) {
    it(`a push box of ${density} kg/m³ in the pool ${density < 1000 ? 'floats flat, half of it under the surface (within 15%)' : 'sinks to the floor, a stepping stone'}`, async () => {
      const size: [number, number, number] = [0.8, 0.4, 0.8];
      const mass = density * size[0] * size[1] * size[2];
      const level = levelWith(
        [
          { type: 'box', position: [0, -1.75, 0], size: [3, 0.5, 3] },
          { type: 'water', position: [0, -1, 0], size: [2, 1, 2], spacing: d },
          { type: 'box', position: [0, -0.5, 6], size: [2, 1, 2] }, // where the ball waits, dry
          { type: 'pushBox', id: 'raft', position: [0, POOL_SURFACE + 0.3, 0], size, mass },
        ],
        { position: [0, 0.5, 6], material: 'wood' },
      );
      await withFluidSim(level, ({ sim, tick }) => {
        const pool = sim.fluidPools[0] as CpuFluidPool;
        const box = () => pool.solver.bodies[1];
        let sum = 0;
        let samples = 0;
        // A flat box bobs for seconds in a 2 m pool (period ≈ 1.3 s): average over 2 s.
        for (let t = 1; t <= (density < 1000 ? 3.5 : 2) * TICK_RATE; t++) {
          tick();
          if (t <= 1.5 * TICK_RATE || t % 6 !== 0) continue;
          const [bx, by, bz] = box().position;
          const level = waterLevel(
            pool.solver,
            d,
            (x, z) => Math.max(Math.abs(x - bx), Math.abs(z - bz)) > 0.7,
          );
          sum += (level - (by - size[1] / 2)) / size[1];
          samples++;
        }
        const fraction = sum / samples;
        const [qx, , qz] = box().orientation;
        const tilt = (2 * Math.asin(Math.min(1, Math.hypot(qx, qz))) * 180) / Math.PI;
        console.log(
          `push box ${density} kg/m³: submerged fraction ${fraction.toFixed(3)}, centre at ${box().position[1].toFixed(3)} m, tilt ${tilt.toFixed(1)}°`,
        );
        if (density < 1000) {
          expect(Math.abs(fraction - density / 1000) / (density / 1000)).toBeLessThan(0.15);
          expect(tilt).toBeLessThan(10);
        } else {
          // On the floor, or on the one layer of particles a flat face can trap under it (< d).
          expect(box().position[1] - size[1] / 2).toBeLessThan(POOL_FLOOR + d);
        }
      });
    });
  }
});
