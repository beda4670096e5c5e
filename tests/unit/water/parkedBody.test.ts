import { describe, expect, it } from 'vitest';
import { CpuFluidPool, POOL_RELAX_SECONDS, type CoupledBodyState } from '../../../src/game/water/fluidPool';
import { TICK_RATE } from '../../../src/core/constants';
import { poolScenes } from '../../../src/game/water/poolScene';
import { poolLevel } from './pools';

/**
 * A body away from a pool waits parked in its headroom (poolScene.ts), half a metre over the
 * water's surface for the ball in a pool with the default 1.5 m of headroom, where a jet or a
 * splash can reach it. What touches it there is not the body's: the pool hands out no force and no
 * contact for it (outOfReachDropped), wherever Havok has the body. Before that, a geyser's jet
 * pushed the ball anywhere in the level, and paper "died in water" metres from any pool.
 */
describe('a body out of the pool’s reach', () => {
  it('feels nothing from the water, though the jet reaches where it is parked', () => {
    const level = poolLevel('paper', 30, {
      spacing: 0.125,
      extra: [{ type: 'geyser', position: [0, -1.5, 0], radius: 0.3, height: 2 }],
    });
    const [scene] = poolScenes(level);
    const pool = new CpuFluidPool(scene);
    const parked = scene.parked[0];
    // The ball far above the pool: out of its reach the whole time.
    const away: CoupledBodyState = {
      position: [0, 30, 0],
      orientation: [0, 0, 0, 1],
      velocity: [0, 0, 0],
      angularVelocity: [0, 0, 0],
    };
    const h = pool.solver.params.smoothingRadius;
    let nearParked = 0;
    let largestForce = 0;
    let touched = false;
    // Past the pool's relaxation (POOL_RELAX_SECONDS: its geyser starts after), two seconds of jet.
    for (let t = 0; t < (POOL_RELAX_SECONDS + 2) * TICK_RATE; t++) {
      pool.tick([away]);
      const s = pool.solver;
      for (let i = 0; i < s.count; i++) {
        const d = Math.hypot(
          s.positions[4 * i] - parked[0],
          s.positions[4 * i + 1] - parked[1],
          s.positions[4 * i + 2] - parked[2],
        );
        if (d < 0.5 + h) nearParked++;
      }
      const f = pool.bodyForce(0);
      largestForce = Math.max(largestForce, Math.hypot(...f.force), Math.hypot(...f.torque));
      touched ||= pool.ballContacts > 0 || f.contacts > 0;
    }
    console.log(
      `particles within the parked ball's reach, summed over 5 s: ${nearParked}; largest force handed out ${largestForce} N`,
    );
    // The situation arises: the jet's water reaches the parked ball (else this test shows nothing;
    // without outOfReachDropped the pool handed out 3.4–3.9 kN and ~100 contacts for it).
    expect(nearParked).toBeGreaterThan(0);
    expect(largestForce).toBe(0);
    expect(touched).toBe(false);
  });
});
