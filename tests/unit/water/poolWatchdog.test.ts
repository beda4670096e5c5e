import { describe, expect, it } from 'vitest';
import { WATER_DENSITY } from '../../../src/core/constants';
import { countWaterIncident, type GameEvent } from '../../../src/game/rules/events';
import type { CpuFluidPool } from '../../../src/game/water/fluidPool';
import {
  PoolWatchdog,
  WATCHDOG_DENSITY_ERROR,
  WATCHDOG_ESCAPE_WINDOW,
  WATCHDOG_ESCAPED_FRACTION,
  WATCHDOG_GROWING_TICKS,
} from '../../../src/game/water/poolWatchdog';
import { levelWith, withFluidSim } from './pools';

describe('the pools’ watchdog (pure)', () => {
  const rho0 = WATER_DENSITY;

  it('forgives a splash’s compression for a few ticks, trips on one that keeps growing, and at once at 4ρ0', () => {
    const splash = new PoolWatchdog(rho0, 1000);
    for (let t = 0; t < 200; t++) {
      // 2.5× over for 20 ticks, then back to 2%.
      const error = t > 50 && t < 70 ? 2.5 : 0.02;
      expect(splash.update({ maxDensity: rho0 * (1 + error), escapedParticles: 0 })).toBeNull();
    }
    expect(splash.peakDensityError).toBeCloseTo(2.5, 9);

    const growing = new PoolWatchdog(rho0, 1000);
    let tripped: string | null = null;
    let ticks = 0;
    while (!tripped && ticks < 1000) {
      ticks++;
      tripped = growing.update({
        maxDensity: rho0 * (1 + WATCHDOG_DENSITY_ERROR + 0.001 * ticks),
        escapedParticles: 0,
      });
    }
    expect(ticks).toBe(WATCHDOG_GROWING_TICKS);
    expect(tripped).toMatch(/kept growing/);

    // Held high but not growing (a deep, stiff corner): not a blow-up.
    const steady = new PoolWatchdog(rho0, 1000);
    for (let t = 0; t < 300; t++)
      expect(
        steady.update({ maxDensity: rho0 * (1 + WATCHDOG_DENSITY_ERROR + 0.1), escapedParticles: 0 }),
      ).toBeNull();

    expect(new PoolWatchdog(rho0, 1000).update({ maxDensity: 4.01 * rho0, escapedParticles: 0 })).toMatch(
      /density reached/,
    );
    expect(new PoolWatchdog(rho0, 1000).update({ maxDensity: Number.NaN, escapedParticles: 0 })).toMatch(
      /density/,
    );
  });

  it('trips when particles keep leaving the walls (a twentieth of the pool within the window), not on fewer', () => {
    const window = WATCHDOG_ESCAPE_WINDOW;
    const limit = WATCHDOG_ESCAPED_FRACTION * 10_000;
    const few = new PoolWatchdog(rho0, 10_000);
    // Just under the limit every window, for four windows.
    for (let t = 0; t < 4 * window; t++)
      expect(
        few.update({ maxDensity: rho0, escapedParticles: Math.floor(((limit - 1) * t) / window) }),
      ).toBeNull();
    expect(few.peakEscapedFraction).toBeGreaterThan(0.9 * WATCHDOG_ESCAPED_FRACTION);
    const many = new PoolWatchdog(rho0, 10_000);
    let tripped: string | null = null;
    for (let t = 0; t < window && !tripped; t++)
      tripped = many.update({ maxDensity: rho0, escapedParticles: Math.ceil((2 * limit * t) / window) });
    expect(tripped).toMatch(/particles left its walls/);
  });
});

/** Two pools 12 m apart, the ball rolling on dry land between them. */
function twoPools() {
  return levelWith(
    [
      { type: 'box', position: [0, -1.25, 0], size: [3, 0.5, 3] },
      { type: 'water', id: 'near', position: [0, -0.5, 0], size: [1.6, 1, 1.6], spacing: 0.2 },
      { type: 'box', position: [12, -1.25, 0], size: [3, 0.5, 3] },
      { type: 'water', id: 'far', position: [12, -0.5, 0], size: [1.6, 1, 1.6], spacing: 0.2 },
      { type: 'box', position: [6, -0.25, 20], size: [4, 0.5, 40] },
    ],
    { position: [6, 0.5, 2], material: 'rock' },
  );
}

type Tamper = (pool: CpuFluidPool) => void;

async function tampered(tamper: Tamper) {
  return withFluidSim(twoPools(), async ({ sim, tick, events }) => {
    const [near, far] = sim.fluidPools as CpuFluidPool[];
    sim.placeBall([6, 0.5, 2], [0, 0, 3]);
    for (let t = 0; t < 30; t++) tick();
    const speedBefore = Math.hypot(...sim.ballState().velocity);
    tamper(far);
    // The rebuild resolves asynchronously (a GPU pool's creation does): let it land between ticks.
    for (let t = 0; t < 40; t++) {
      tick();
      await new Promise((resolve) => setTimeout(resolve, 0));
    }
    const resets = events.filter(
      (e): e is Extract<GameEvent, { type: 'waterReset' }> => e.type === 'waterReset',
    );
    const incidents = { resets: 0, nonFiniteValues: 0, failures: 0 };
    for (const event of events) countWaterIncident(incidents, event);
    return {
      resets,
      incidents,
      nearKept: sim.fluidPools[0] === near,
      farReplaced: sim.fluidPools[1] !== far,
      speedBefore,
      speedAfter: Math.hypot(...sim.ballState().velocity),
    };
  });
}

describe('a particle held against a pool’s safety net is not a failed boundary (GameSimulation, CPU pools)', () => {
  it('one particle pushed through the floor every tick for 3 s: no reset; a fifth of the pool held so: a reset', async () => {
    const hold = (every: number) =>
      withFluidSim(twoPools(), async ({ sim, tick, events }) => {
        const far = sim.fluidPools[1] as CpuFluidPool;
        const s = far.solver;
        // Small enough that one particle-step a tick was over the limit when particle-steps counted.
        expect(Math.max(50, WATCHDOG_ESCAPED_FRACTION * s.count)).toBeLessThan(WATCHDOG_ESCAPE_WINDOW);
        for (let t = 0; t < 3 * WATCHDOG_ESCAPE_WINDOW; t++) {
          // What a sunk block does to a particle under it: pressed through the floor, each tick.
          for (let i = 0; i < s.count; i++)
            if (s.ids[i] % every === 0) s.positions[4 * i + 1] = s.domain.min[1] - 0.01;
          tick();
          if (sim.fluidPools[1] !== far) break;
        }
        return { resets: events.filter((e) => e.type === 'waterReset').length, particles: s.count };
      });
    const one = await hold(Number.MAX_SAFE_INTEGER); // only id 0
    expect(one.resets).toBe(0);
    const fifth = await hold(5);
    expect(fifth.resets).toBe(1);
  });
});

describe('a tampered pool is rebuilt, and no other (GameSimulation, CPU pools)', () => {
  // The last field: whether the reset was the solver's non-finite values (they are then counted).
  const cases: [string, Tamper, RegExp, boolean][] = [
    [
      'NaN in a position',
      (pool) => {
        pool.solver.positions[4 * 7 + 1] = Number.NaN;
      },
      /unstable|non-finite/,
      true,
    ],
    [
      'a fifth of its particles thrown outside the walls',
      (pool) => {
        const s = pool.solver;
        for (let i = 0; i < s.count; i += 5) s.positions[4 * i] = s.domain.max[0] + 3;
      },
      // The particles pile into the wall as they are put back: the density or the escapes trip it.
      /watchdog stopped it/,
      false,
    ],
    [
      'a third of its particles crushed into one spot',
      (pool) => {
        const s = pool.solver;
        for (let i = 0; i < s.count; i += 3) {
          s.positions[4 * i] = 12 + 0.01 * (i % 7);
          s.positions[4 * i + 1] = -0.8;
          s.positions[4 * i + 2] = 0.01 * (i % 5);
        }
      },
      /watchdog stopped it/,
      false,
    ],
  ];
  for (const [name, tamper, reason, nonFinite] of cases)
    it(`${name}: that pool is reset with the reason, the other keeps running, the ball keeps rolling`, async () => {
      const run = await tampered(tamper);
      console.log(`${name}: ${run.resets.map((e) => `${e.pool}: ${e.reason ?? 'unstable'}`).join('; ')}`);
      expect(run.resets.map((e) => e.pool)).toEqual(['far']);
      expect(run.resets[0].reason ?? 'unstable (non-finite)').toMatch(reason);
      // The tally the test API shows (state().waterIncidents): one reset, the NaN's values counted.
      expect(run.incidents.resets).toBe(1);
      expect(run.incidents.failures).toBe(0);
      if (nonFinite) expect(run.incidents.nonFiniteValues).toBeGreaterThanOrEqual(1);
      else expect(run.incidents.nonFiniteValues).toBe(0);
      expect(run.nearKept).toBe(true);
      expect(run.farReplaced).toBe(true);
      // Rock rolling on dry land: the water's reset does not touch it (friction alone slows it).
      expect(run.speedAfter).toBeGreaterThan(0.8 * run.speedBefore);
    });
});
