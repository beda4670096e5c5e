import { describe, expect, it } from 'vitest';
import type { CpuFluidPool } from '../../../src/game/water/fluidPool';
import { levelWith, withFluidSim } from './pools';
import { TICK_RATE } from '../../../src/core/constants';

/**
 * A moving platform that wades through a pool (GameSimulation, CPU fluid): its script moves it and
 * the water gets out of its way, as from any wall, and is pushed along by it.
 */
describe('a moving platform through a pool of SPH water (GameSimulation, CPU fluid)', () => {
  it('no water stays inside it, and the water ahead of it is pushed along', async () => {
    const d = 0.1;
    const size: [number, number, number] = [0.4, 0.6, 0.8];
    const period = 4;
    const level = levelWith(
      [
        { type: 'box', position: [0, -1.75, 0], size: [4, 0.5, 2.2] },
        { type: 'water', position: [0, -1, 0], size: [3, 1, 1.2], spacing: d },
        { type: 'box', position: [0, -0.5, 6], size: [2, 1, 2] }, // where the ball waits, dry
        // Half under the surface (y = −0.5), from one end of the pool to the other in period/2.
        { type: 'movingPlatform', id: 'wader', from: [-1.1, -0.5, 0], to: [1.1, -0.5, 0], size, period },
      ],
      { position: [0, 0.5, 6], material: 'wood' },
    );
    await withFluidSim(level, ({ sim, tick }) => {
      const pool = sim.fluidPools[0] as CpuFluidPool;
      const solver = pool.solver;
      let worstInside = 0;
      let aheadSpeed = 0;
      let aheadSamples = 0;
      // The platform where Havok moves it (its mesh), not where the fluid thinks it is.
      const mesh = sim.levelRoot.getChildMeshes().find((m) => m.name === 'wader')!;
      let previousX = mesh.position.x;
      for (let t = 1; t <= (period / 2) * TICK_RATE; t++) {
        tick();
        const { x: bx, y: by, z: bz } = mesh.position;
        const v = (bx - previousX) * TICK_RATE;
        previousX = bx;
        let inside = 0;
        let ahead = 0;
        let aheadVx = 0;
        for (let i = 0; i < solver.count; i++) {
          const dx = solver.positions[4 * i] - bx;
          const dy = solver.positions[4 * i + 1] - by;
          const dz = solver.positions[4 * i + 2] - bz;
          const inZ = Math.abs(dz) < size[2] / 2 - d;
          if (Math.abs(dx) < size[0] / 2 - d && Math.abs(dy) < size[1] / 2 - d && inZ) inside++;
          // The layer just ahead of the submerged part of its leading face.
          if (dx > size[0] / 2 && dx < size[0] / 2 + 1.2 * d && dy < 0 && dy > -size[1] / 2 && inZ) {
            ahead++;
            aheadVx += solver.velocities[4 * i];
          }
        }
        worstInside = Math.max(worstInside, inside);
        // Mid-stroke, where it moves fastest (1.5–1.7 m/s).
        if (Math.abs(t / TICK_RATE - period / 4) < 0.25 && ahead > 0) {
          aheadSpeed += aheadVx / ahead / v;
          aheadSamples++;
        }
      }
      const ratio = aheadSpeed / aheadSamples;
      console.log(
        `moving platform: at most ${worstInside} particles deeper than d inside it; the water just ahead moves at ${ratio.toFixed(2)} of its speed (${aheadSamples} samples)`,
      );
      expect(worstInside).toBe(0);
      expect(aheadSamples).toBeGreaterThan(10);
      // The first layer rides on its face (measured 0.79 of its speed), the fluid flowing around and under it.
      expect(ratio).toBeGreaterThan(0.5);
    });
  }, 120_000);
});
