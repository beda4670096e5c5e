import { afterAll, describe, expect, it } from 'vitest';
import { BEHIND_IN_FLIGHT, GpuFluidPool } from '../../../src/game/water/gpuFluidPool';
import { CpuFluidPool, type CoupledBodyState } from '../../../src/game/water/fluidPool';
import { poolScenes } from '../../../src/game/water/poolScene';
import { testGpu } from '../fluid/gpu/gpuContext';
import { poolLevel } from './pools';
import { boxInverseInertia } from '../../../src/game/water/coupling';
import type { Quat } from '../../../src/core/quat';
import type { Vec3 } from '../../../src/core/vec';

/** These tests are about the coupling: spray, foam and bubbles would only cost SwiftShader time. */
const NO_DIFFUSE = { diffuse: false } as const;

const restingBall = (y: number): CoupledBodyState => ({
  position: [0, y, 0],
  orientation: [0, 0, 0, 1],
  velocity: [0, 0, 0],
  angularVelocity: [0, 0, 0],
});

/** The GPU pool the page runs (Babylon's device there, SwiftShader in Node here). */
describe('GpuFluidPool', () => {
  const pools: GpuFluidPool[] = [];
  afterAll(() => pools.forEach((p) => p.dispose()));
  const [scene] = poolScenes(poolLevel('wood', 0, { spacing: 0.125 }));

  it('a ball lowered into the water at 0.5 m/s feels the CPU twin’s lift, two ticks late once read-backs are awaited', async () => {
    const gpu = await GpuFluidPool.create(await testGpu(), scene, undefined, NO_DIFFUSE);
    pools.push(gpu);
    const cpu = new CpuFluidPool(scene);
    const lifts: [number, number][] = [];
    // From 0.1 m above the surface to 0.4 m into it over one second.
    for (let t = 0; t < 120; t++) {
      const ball: CoupledBodyState = { ...restingBall(0.1 - t / 240), velocity: [0, -0.5, 0] };
      await gpu.awaitForces();
      gpu.tick([ball]);
      cpu.tick([ball]);
      lifts.push([gpu.bodyForce(0).force[1], cpu.bodyForce(0).force[1]]);
    }
    console.log(
      `lift (GPU / CPU) every 10 ticks, N: ${lifts
        .filter((_, t) => t % 10 === 9)
        .map(([g, c]) => `${g.toFixed(0)}/${c.toFixed(0)}`)
        .join(' ')}`,
    );
    // Nothing for the first two ticks: the fixed lag.
    expect(lifts[0]).toEqual([0, 0]);
    expect(lifts[1]).toEqual([0, 0]);
    // At the end the ball's lowest point is 0.4 m under the nominal surface: the cap holds about 0.18 m³.
    const mean = (k: 0 | 1) => lifts.slice(100).reduce((s, l) => s + l[k], 0) / 20;
    const [g, c] = [mean(0), mean(1)];
    expect(c).toBeGreaterThan(1500);
    // Both apply the tick's mean force. The GPU's runs differ among themselves: the sort's atomics
    // order the particles differently each run, and over 100 ticks the sums drift apart. Five runs
    // here ended at 2,934 to 3,060 N against the CPU's 2,919 N, so 10%.
    expect(Math.abs(g - c) / c).toBeLessThan(0.1);
    expect(gpu.info()).toMatchObject({ solver: 'gpu', particles: cpu.info().particles, heldTicks: 0 });
  });

  it('moves the body by its in-flight offset as the CPU twin does: the impulses Havok has not applied yet, on the GPU', async () => {
    const gpu = await GpuFluidPool.create(await testGpu(), scene, undefined, NO_DIFFUSE);
    pools.push(gpu);
    const cpu = new CpuFluidPool(scene);
    const dynamics = [{ mass: 300, otherAcceleration: [0, -9.81, 0] as [number, number, number] }];
    const offsets: [number, number][] = [];
    // The ball lowered into the water at 0.5 m/s, as above: the lift rises each tick, and Havok
    // gets it two ticks late, so the offset's velocity points up.
    for (let t = 0; t < 60; t++) {
      const ball: CoupledBodyState = { ...restingBall(0.1 - t / 240), velocity: [0, -0.5, 0] };
      await gpu.awaitForces();
      gpu.tick([ball], dynamics);
      cpu.tick([ball], dynamics);
      if (t % 10 === 9) {
        const [g] = await gpu.solver.readBodyOffsets();
        offsets.push([g.velocity[1], cpu.inFlightOffset(0).velocity[1]]);
      }
    }
    console.log(
      `in-flight offset's vertical velocity (GPU / CPU) every 10 ticks, mm/s: ${offsets.map(([g, c]) => `${(g * 1e3).toFixed(2)}/${(c * 1e3).toFixed(2)}`).join(' ')}`,
    );
    expect(gpu.bodyForce(0).compensated).toBe(true);
    const [g, c] = offsets[offsets.length - 1];
    expect(c).toBeGreaterThan(0);
    expect(Math.abs(g - c)).toBeLessThan(0.2 * Math.abs(c));
  });

  it("turns a box by its spin's in-flight offset as the CPU twin does: the torque Havok has not applied yet, on the GPU", async () => {
    // A 1 × 0.4 × 1 m box tilted 15° about z, lowered into the water: its buoyancy's torque grows
    // each tick and Havok gets it two ticks late, so the spin's offset grows. The ball stays away.
    const [boxScene] = poolScenes(
      poolLevel('wood', 5, {
        spacing: 0.125,
        extra: [{ type: 'pushBox', id: 'box', position: [0, 0, 0], size: [1, 0.4, 1], mass: 200 }],
      }),
    );
    const gpu = await GpuFluidPool.create(await testGpu(), boxScene, undefined, NO_DIFFUSE);
    pools.push(gpu);
    const cpu = new CpuFluidPool(boxScene);
    const tilt: Quat = [0, 0, Math.sin(Math.PI / 24), Math.cos(Math.PI / 24)];
    const dynamics = [
      { mass: 300, otherAcceleration: [0, -9.81, 0] as Vec3 },
      {
        mass: 200,
        otherAcceleration: [0, -9.81, 0] as Vec3,
        inverseInertia: boxInverseInertia([0.5, 0.2, 0.5], 200, tilt),
      },
    ];
    const spins: [number, number][] = [];
    // 40 ticks: the box's low corner is then 0.3 m in; later its splash makes the runs part ways.
    for (let t = 0; t < 40; t++) {
      const box: CoupledBodyState = {
        ...restingBall(-0.3 - t / 240),
        orientation: tilt,
        velocity: [0, -0.5, 0],
      };
      await gpu.awaitForces();
      gpu.tick([restingBall(5), box], dynamics);
      cpu.tick([restingBall(5), box], dynamics);
      if (t % 10 === 9) {
        const [, g] = await gpu.solver.readBodyOffsets();
        spins.push([g.spin[2], cpu.inFlightOffset(1).spin[2]]);
      }
    }
    console.log(
      `the box's spin offset about z (GPU / CPU) every 10 ticks, mrad/s: ${spins.map(([g, c]) => `${(g * 1e3).toFixed(3)}/${(c * 1e3).toFixed(3)}`).join(' ')}`,
    );
    const [g, c] = spins[spins.length - 1];
    expect(Math.abs(c)).toBeGreaterThan(1e-4);
    expect(Math.abs(g - c)).toBeLessThan(0.2 * Math.abs(c));
  });

  it('when the GPU falls behind, ticks hold the water instead of waiting, and it moves again once the GPU catches up', async () => {
    const gpu = await GpuFluidPool.create(await testGpu(), scene, undefined, NO_DIFFUSE);
    pools.push(gpu);
    const ball = restingBall(2);
    // Ticks as fast as the game would call them, never awaiting the GPU.
    for (let t = 0; t < BEHIND_IN_FLIGHT + 3; t++) gpu.tick([ball]);
    expect(gpu.info().heldTicks).toBeGreaterThan(0);
    expect(gpu.behind).toBe(true);
    expect(gpu.info().subSteps).toBe(0);
    const heldAt = gpu.info().simulatedSeconds;
    // Each tick that ran simulated a whole tick; the held ones none.
    const ran = BEHIND_IN_FLIGHT + 3 - gpu.info().heldTicks;
    expect(heldAt).toBeCloseTo(ran / 120, 9);
    await gpu.awaitForces();
    gpu.tick([ball]);
    expect(gpu.behind).toBe(false);
    expect(gpu.info().subSteps).toBeGreaterThan(0);
    expect(gpu.info().simulatedSeconds).toBeCloseTo(heldAt + 1 / 120, 9);
  });
});
