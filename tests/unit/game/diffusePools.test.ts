import { afterAll, describe, expect, it } from 'vitest';
import { CpuFluidPool, type CoupledBodyState } from '../../../src/game/water/fluidPool';
import { GpuFluidPool } from '../../../src/game/water/gpuFluidPool';
import { poolScenes } from '../../../src/game/water/poolScene';
import { testGpu } from '../fluid/gpu/gpuContext';
import { poolLevel } from '../water/pools';

/** The ball (radius 0.5 m) driven down through the surface at y = −0.5 at 3 m/s from tick 0. */
function plunging(tick: number): CoupledBodyState {
  return {
    position: [0, 0.3 - (3 * tick) / 120, 0],
    orientation: [0, 0, 0, 1],
    velocity: [0, -3, 0],
    angularVelocity: [0, 0, 0],
  };
}

const ALIVE = (c: { spray: number; foam: number; bubbles: number }): number => c.spray + c.foam + c.bubbles;

/** The game's pools with spray, foam and bubbles: a 2 × 1 × 2 m pool at d = 0.125 m (2,048 particles). */
describe('pools with diffuse particles', () => {
  const [scene] = poolScenes(poolLevel('wood', 0, { spacing: 0.125 }));
  const pools: GpuFluidPool[] = [];
  afterAll(() => pools.forEach((p) => p.dispose()));

  it('a CPU pool: a plunging ball makes them, and the fluid is bit for bit what it is without them', () => {
    const plain = new CpuFluidPool(scene);
    const withDiffuse = new CpuFluidPool(scene, undefined, undefined, { diffuse: true });
    expect(plain.diffuseCounts()).toBeNull();
    for (let t = 0; t < 40; t++) {
      plain.tick([plunging(t)]);
      withDiffuse.tick([plunging(t)]);
    }
    const counts = withDiffuse.diffuseCounts()!;
    console.log(`CPU pool after a plunge: ${JSON.stringify(counts)}`);
    expect(counts.spawned).toBeGreaterThan(0);
    expect(ALIVE(counts)).toBeGreaterThan(0);
    expect(withDiffuse.solver.positions).toEqual(plain.solver.positions);
    expect(withDiffuse.bodyForce(0)).toEqual(plain.bodyForce(0));
  });

  it('a GPU pool has them by default, steps them once a tick it runs, and its counts come back by read-back', async () => {
    const gpu = await GpuFluidPool.create(await testGpu(), scene);
    pools.push(gpu);
    const off = await GpuFluidPool.create(await testGpu(), scene, undefined, { diffuse: false });
    pools.push(off);
    expect(gpu.diffuse).not.toBeNull();
    expect(off.diffuse).toBeNull();
    for (let t = 0; t < 30; t++) {
      await gpu.awaitForces(); // test mode: every tick runs (in play a late GPU holds the water instead)
      // Asking for the counts before the last tick makes it read them back, never waited for.
      if (t === 29) expect(gpu.diffuseCounts()).toBeNull();
      gpu.tick([plunging(t)]);
    }
    expect(gpu.heldTicks).toBe(0);
    expect(gpu.diffuse!.stepCount).toBe(30);
    await gpu.diffuse!.awaitCounts();
    const counts = gpu.diffuseCounts()!;
    console.log(
      `GPU pool after a plunge: ${JSON.stringify(counts)} (read back at step ${gpu.diffuse!.latestCounts!.step})`,
    );
    expect(counts.spawned).toBeGreaterThan(0);
    expect(counts).toEqual(await gpu.diffuse!.readCounts());
  });
});
