import { NullEngine } from '@babylonjs/core/Engines/nullEngine';
import { Scene } from '@babylonjs/core/scene';
import { describe, expect, it } from 'vitest';
import { NEUTRAL_INPUT } from '../../../src/core/input';
import type { LevelData } from '../../../src/game/levels/levelSchema';
import type { GameEvent } from '../../../src/game/rules/events';
import { GameSimulation } from '../../../src/game/simulation/GameSimulation';
import { cpuPools, type PoolFactory, type WaterMode } from '../../../src/game/water/levelWater';
import type { PoolScene } from '../../../src/game/water/poolScene';
import { loadHavokNode } from '../../../src/physics/havokNode';
import { levelWith, poolLevel, POOL_SURFACE } from './pools';

const refuse =
  (message: string): PoolFactory =>
  () =>
    Promise.reject(new Error(message));

/** Builds the level on `water`, runs `ticks` ticks and returns what the player would have seen. */
async function play(level: LevelData, water: WaterMode, fallbackWater?: PoolFactory, ticks = 240) {
  const engine = new NullEngine();
  const scene = new Scene(engine);
  const sim = await GameSimulation.create({
    scene,
    havok: await loadHavokNode(),
    level,
    water,
    waterQuality: 'low',
    fallbackWater,
  });
  const events: GameEvent[] = [];
  for (let t = 0; t < ticks; t++) {
    sim.tick(NEUTRAL_INPUT);
    events.push(...sim.drainEvents());
  }
  const result = { events, fluid: sim.fluidWater, snapshot: sim.snapshot() };
  sim.dispose();
  scene.dispose();
  engine.dispose();
  return result;
}

const waterEvents = (events: GameEvent[]) =>
  events.filter((e) => e.type === 'waterFailed' || e.type === 'waterBudget');

describe('a pool whose solver fails to start', () => {
  // The wood ball (367 kg/m³) set 5 cm into a small, coarse pool: it floats on any water that runs.
  const level = poolLevel('wood', -0.5, { spacing: 0.2 });

  it('runs on the fallback, and the player is told why', async () => {
    const { events, fluid, snapshot } = await play(
      level,
      refuse('pipeline "forces" failed to build'),
      cpuPools,
    );
    expect(waterEvents(events)).toEqual([
      {
        type: 'waterFailed',
        tick: 0,
        pool: 'water-0',
        reason: 'pipeline "forces" failed to build',
        fallback: 'cpu',
      },
    ]);
    expect(fluid).toBe(true);
    expect(snapshot.water[0].solver).toBe('cpu');
    expect(snapshot.water[0].failure).toBeUndefined();
    expect(snapshot.water[0].particles).toBeGreaterThan(0);
    expect(snapshot.status).toBe('playing');
    // Held up by the fallback's fluid: its centre within a radius of the surface after 2 s.
    expect(snapshot.ball.position[1]).toBeGreaterThan(POOL_SURFACE - 0.5);
  });

  it('leaves the level to the analytic water when the fallback fails too, and says so', async () => {
    const { events, fluid, snapshot } = await play(
      level,
      refuse('GPU device lost'),
      refuse('no worker here'),
    );
    expect(waterEvents(events).map((e) => e.type === 'waterFailed' && [e.fallback, e.reason])).toEqual([
      ['cpu', 'GPU device lost'],
      ['analytic', 'no worker here'],
    ]);
    expect(fluid).toBe(false);
    expect(snapshot.water[0]).toMatchObject({ solver: 'analytic', particles: 0 });
    expect(snapshot.status).toBe('playing');
    // Archimedes on the submerged cap floats wood as well.
    expect(snapshot.ball.position[1]).toBeGreaterThan(POOL_SURFACE - 0.5);
  });

  it('a level that loads but holds no water the fluid can build (its box inside a solid) plays on the analytic water', async () => {
    const sunk = levelWith(
      [
        { type: 'box', position: [0, -1, 0], size: [6, 2, 6] },
        { type: 'water', position: [0, -1, 0], size: [2, 1, 2], spacing: 0.2 },
      ],
      { position: [0, 0.5, 0], material: 'wood' },
    );
    // The CPU solver in this thread, no fallback given: the fluid's own refusal is what the player reads.
    const { events, fluid, snapshot } = await play(sunk, 'cpu', undefined, 120);
    const failed = waterEvents(events);
    expect(failed).toHaveLength(1);
    expect(failed[0]).toMatchObject({ type: 'waterFailed', tick: 0, fallback: 'analytic' });
    expect((failed[0] as { reason: string }).reason).toMatch(/hold no particle inside the domain/);
    expect(fluid).toBe(false);
    expect(snapshot.status).toBe('playing');
  });
});

describe('the particle budget in the game', () => {
  it('a pool over it is started scaled down, and the player is told', async () => {
    // 10 × 2 × 10 m at 4 cm is 3,125,000 particles; low's budget is 65,536. The factory records what
    // it is asked to start and refuses, so no solver of that size is built here.
    const asked: PoolScene[] = [];
    const recording: PoolFactory = (pool) => {
      asked.push(pool);
      return Promise.reject(new Error('not built in this test'));
    };
    const level = levelWith([{ type: 'water', position: [0, -1, 0], size: [10, 2, 10], spacing: 0.04 }], {
      position: [0, 3, -20],
      material: 'wood',
    });
    const { events } = await play(level, recording, undefined, 1);
    const [budget, failed] = waterEvents(events);
    expect(budget).toMatchObject({ type: 'waterBudget', tick: 0, verdict: 'scaled' });
    expect((budget as { message: string }).message).toMatch(
      /at low quality, over its budget of 65,536: scaled down/,
    );
    expect(failed).toMatchObject({ type: 'waterFailed', fallback: 'analytic' });
    // Low's 1.25 × 4 cm, times the budget's scale: about 65,536 particles.
    expect(asked).toHaveLength(1);
    const d = asked[0].scene.spacing;
    expect(d).toBeGreaterThan(0.05 * Math.cbrt(3_125_000 / 1.25 ** 3 / 65_536));
    expect(Math.round(10 / d) * Math.round(2 / d) * Math.round(10 / d)).toBeLessThanOrEqual(65_536);
  });

  it('water it refuses is never started: the level plays on the analytic water', async () => {
    let started = 0;
    const counting: PoolFactory = (pool) => {
      started++;
      return cpuPools(pool);
    };
    const pools = Array.from({ length: 9 }, (_, i) => ({
      type: 'water',
      position: [i * 10, -1, 0],
      size: [2, 1, 2],
      spacing: 0.2,
    }));
    const level = levelWith(pools, { position: [0, 3, -20], material: 'wood' });
    const { events, fluid, snapshot } = await play(level, counting, undefined, 10);
    expect(started).toBe(0);
    expect(waterEvents(events)).toEqual([
      {
        type: 'waterBudget',
        tick: 0,
        verdict: 'refused',
        message:
          'The level has 9 pools, more than the 8 that run as fluid: the pools run without fluid (the simple buoyancy)',
      },
    ]);
    expect(fluid).toBe(false);
    expect(snapshot.water).toHaveLength(9);
    expect(snapshot.water.every((w) => w.solver === 'analytic')).toBe(true);
  });
});
