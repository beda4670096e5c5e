import { describe, expect, it } from 'vitest';
import { BALL_MATERIALS } from '../../../src/game/rules/materials';
import { CpuFluidPool } from '../../../src/game/water/fluidPool';
import { waterLevel } from '../fluid/tanks';
import { createHeadlessSimulation } from '../../../src/game/simulation/headless';
import { loadHavokNode } from '../../../src/physics/havokNode';
import { NONE, POOL_FLOOR, POOL_SURFACE, capFraction, levelWith, poolLevel, withFluidSim } from './pools';
import { TICK_RATE, WATER_DENSITY } from '../../../src/core/constants';
import type { BallMaterialName } from '../../../src/game/levels/ballMaterialNames';

/**
 * The game's ball in an SPH pool on the CPU solver (GameSimulation, water: 'cpu'): Havok moves the
 * ball, the fluid's force and torque from two ticks earlier push it, and nothing else does — no
 * analytic buoyancy or drag runs where the fluid does.
 */
describe('the ball in a pool of SPH water (GameSimulation, CPU fluid)', () => {
  const R = BALL_MATERIALS.wood.radius;
  const d = 0.1;

  for (const material of ['wood', 'rubber'] as BallMaterialName[]) {
    const ratio = BALL_MATERIALS[material].density / WATER_DENSITY;
    it(`${material} (${BALL_MATERIALS[material].density} kg/m³) settles floating, its submerged fraction within 15% of ${ratio}`, async () => {
      await withFluidSim(poolLevel(material, POOL_SURFACE + R + 0.1), ({ sim, tick }) => {
        let sum = 0;
        let samples = 0;
        for (let t = 1; t <= 2.5 * TICK_RATE; t++) {
          const s = tick();
          if (t <= 2 * TICK_RATE || t % 6 !== 0) continue;
          // The level rises by what the ball displaces: measure it away from the ball.
          const [bx, , bz] = s.ball.position;
          const level = waterLevel(
            (sim.fluidPools[0] as CpuFluidPool).solver,
            d,
            (x, z) => Math.hypot(x - bx, z - bz) > R + 0.3,
          );
          sum += capFraction(R, level - (s.ball.position[1] - R));
          samples++;
        }
        const fraction = sum / samples;
        console.log(`${material}: submerged fraction ${fraction.toFixed(3)} (ρ_ball/ρ_water = ${ratio})`);
        expect(Math.abs(fraction - ratio) / ratio).toBeLessThan(0.15);
        expect(sim.snapshot().status).toBe('playing');
      });
    });
  }

  it('a ball dropped in makes a splash: water thrown well above the surface, where still water stays below it', async () => {
    const highestWater = async (spawnY: number) =>
      withFluidSim(poolLevel('rock', spawnY, { spacing: 0.125 }), ({ sim, tick }) => {
        const solver = (sim.fluidPools[0] as CpuFluidPool).solver;
        let highest = -Infinity;
        for (let t = 1; t <= 0.8 * TICK_RATE; t++) {
          tick();
          for (let i = 0; i < solver.count; i++) highest = Math.max(highest, solver.positions[4 * i + 1]);
        }
        return highest;
      });
    // Dropped from 1 m above the water (it hits at 4.4 m/s), and the same pool with the ball far above it.
    const splash = await highestWater(POOL_SURFACE + R + 1);
    const still = await highestWater(40);
    console.log(
      `highest water: ${(splash - POOL_SURFACE).toFixed(2)} m above the surface after the drop, ${(still - POOL_SURFACE).toFixed(2)} m when still`,
    );
    expect(still - POOL_SURFACE).toBeLessThan(0.05);
    expect(splash - POOL_SURFACE).toBeGreaterThan(0.3);
  });

  it('rock (2600 kg/m³) sinks to the pool floor and stays there', async () => {
    await withFluidSim(poolLevel('rock', POOL_SURFACE + R + 0.1, { spacing: 0.125 }), ({ tick }) => {
      let s = tick();
      for (let t = 1; t < 2 * TICK_RATE; t++) s = tick();
      const bottom = s.ball.position[1] - R;
      console.log(`rock: lowest point ${bottom.toFixed(3)} m, floor at ${POOL_FLOOR} m`);
      expect(Math.abs(bottom - POOL_FLOOR)).toBeLessThan(0.02);
      expect(Math.hypot(...s.ball.velocity)).toBeLessThan(0.05);
    });
  });

  it('paper starts to dissolve on the tick fluid particles first touch it, and the life is lost within 1.5 s', async () => {
    await withFluidSim(
      poolLevel('paper', POOL_SURFACE + R + 0.6, { spacing: 0.125 }),
      ({ sim, tick, events }) => {
        let firstContact = -1;
        for (let t = 1; t <= 2.5 * TICK_RATE && !events.some((e) => e.type === 'lifeLost'); t++) {
          tick();
          if (firstContact < 0 && sim.fluidPools[0].ballContacts > 0) firstContact = t;
        }
        const dissolving = events.find((e) => e.type === 'dissolving');
        const lost = events.find((e) => e.type === 'lifeLost');
        expect(firstContact).toBeGreaterThan(0);
        // Falling from 0.6 m, the ball is 0.35 s from the surface: the box alone would not say when the water touches it.
        expect(dissolving?.tick).toBe(firstContact);
        expect(lost).toMatchObject({ cause: 'water', livesLeft: 2 });
        console.log(
          `paper: fluid contact at tick ${firstContact}, life lost ${((lost!.tick - firstContact) / TICK_RATE).toFixed(2)} s later`,
        );
        expect(lost!.tick - firstContact).toBeLessThanOrEqual(1.5 * TICK_RATE);
      },
    );
  });

  it('a geyser in the pool lifts wood by more than one ball diameter above where it floats', async () => {
    const level = poolLevel('wood', POOL_SURFACE + 0.1, {
      length: 3,
      spawnX: -0.75,
      // A 7 m/s jet (height 2.5 m in free flight). The ball starts in the water, which is seeded around it.
      // A 1.8 m geyser lifts it 0.87 m. It read 1.2 m while the ball started inside fresh water,
      // whose overlap blast threw it up.
      extra: [{ type: 'geyser', position: [-0.75, POOL_FLOOR, 0], radius: 0.4, height: 2.5 }],
    });
    // Where wood floats: the cap below the surface holding 70% of the ball.
    let depth = 0;
    while (capFraction(R, depth) < 0.7) depth += 1e-4;
    const floating = POOL_SURFACE - depth + R;
    await withFluidSim(level, ({ tick }) => {
      let highest = -Infinity;
      for (let t = 1; t <= TICK_RATE; t++) highest = Math.max(highest, tick().ball.position[1]);
      console.log(
        `geyser: wood rose to ${highest.toFixed(2)} m, ${(highest - floating).toFixed(2)} m above its floating height`,
      );
      expect(highest - floating).toBeGreaterThan(2 * R);
    });
  });

  it('a ball rolled into water at 4 m/s loses speed faster than on the same ground without water', async () => {
    const ground = { type: 'box', position: [0, -0.5, 0], size: [3, 1, 12] };
    const water = { type: 'water', position: [0, 0.25, 2], size: [2, 0.5, 4], spacing: d };
    const speedAfter = (elements: unknown[]) =>
      withFluidSim(levelWith(elements, { position: [0, R, -2], material: 'rock' }), ({ sim, tick }) => {
        tick();
        sim.placeBall([0, R, -1], [0, 0, 4]);
        let s = tick();
        for (let t = 1; t < TICK_RATE; t++) s = tick(NONE);
        return Math.hypot(...s.ball.velocity);
      });
    const dry = await speedAfter([ground]);
    const wet = await speedAfter([ground, water]);
    console.log(
      `rolled rock after 1 s: ${dry.toFixed(2)} m/s on dry ground, ${wet.toFixed(2)} m/s through water`,
    );
    // 0.5 m of water is half the rock's height: a drag of ½·ρ·C_d·A·v² ≈ 800 N at 2 m/s on 1,360 kg.
    expect(wet).toBeLessThan(0.85 * dry);
  });

  it('the added-mass correction keeps a floating ball steady under a long plain coupling lag (8 ticks, no in-flight offsets: the GPU and worker pools)', async () => {
    const bobbing = (addedMassCorrection: boolean) =>
      (async () => {
        const level = poolLevel('wood', POOL_SURFACE + R + 0.1, { spacing: 0.125 });
        const { sim, dispose } = await createHeadlessSimulation(
          level,
          await loadHavokNode(),
          {},
          {
            water: (pool) => Promise.resolve(new CpuFluidPool(pool, 8, false)),
            coupling: { addedMass: addedMassCorrection },
          },
        );
        try {
          const heights: number[] = [];
          for (let t = 1; t <= 2.5 * TICK_RATE; t++) {
            sim.tick(NONE);
            if (t > 1.25 * TICK_RATE) heights.push(sim.snapshot().ball.position[1]);
          }
          const mean = heights.reduce((a, b) => a + b, 0) / heights.length;
          return Math.sqrt(heights.reduce((a, y) => a + (y - mean) ** 2, 0) / heights.length);
        } finally {
          dispose();
        }
      })();
    const [corrected, explicit] = [await bobbing(true), await bobbing(false)];
    console.log(
      `wood's bobbing (standard deviation of its height, 1.25–2.5 s) at an 8-tick lag: ${(corrected * 100).toFixed(1)} cm corrected, ${(explicit * 100).toFixed(1)} cm without`,
    );
    expect(corrected).toBeLessThan(0.5 * explicit);
  });
});
