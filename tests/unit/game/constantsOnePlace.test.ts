import { describe, expect, it, vi } from 'vitest';

/**
 * Gravity and water density live in src/core/constants.ts alone (issue 18): Havok's world, the
 * game's rules and every pool's fluid take them from there. Here that one module is replaced
 * (g = 5 m/s², ρ0 = 1200 kg/m³) and the same level is run twice, fresh modules each time: the
 * ball's free fall in Havok and the water's hydrostatic pressure both follow the new values.
 */
const CONSTANTS = '../../../src/core/constants';

interface Measured {
  gravity: number;
  density: number;
  /** The ball's downward speed after its first tick of free fall from rest (m/s). */
  firstTick: number;
  /** The pool's pressure 0.3 m above its floor (mean of three points), and its fall per metre up from there to 0.6 m. */
  pressure: number;
  gradient: number;
}

async function measure(gravity: number, density: number): Promise<Measured> {
  vi.resetModules();
  vi.doMock(CONSTANTS, async (original) => ({
    ...(await original<typeof import('../../../src/core/constants')>()),
    GRAVITY: gravity,
    WATER_DENSITY: density,
  }));
  const { createHeadlessSimulation } = await import('../../../src/game/simulation/headless');
  const { loadHavokNode } = await import('../../../src/physics/havokNode');
  const { CpuFluidPool } = await import('../../../src/game/water/fluidPool');
  const { poolScenes } = await import('../../../src/game/water/poolScene');
  const { FireRelaxation } = await import('../../../src/fluid/relaxation');
  const { probePressure } = await import('../../../src/fluid/diagnostics');
  const { poolLevel, NONE, POOL_FLOOR } = await import('../water/pools');
  // Free fall: a ball spawned 40 m up with no pool, 30 ticks.
  const { sim, dispose } = await createHeadlessSimulation(poolLevel('rock', 40), await loadHavokNode());
  let firstTick: number;
  try {
    sim.tick(NONE);
    firstTick = -sim.ballState().velocity[1];
  } finally {
    dispose();
  }
  // The water: the pool's fluid relaxed to rest (FIRE, as a game pool starts), then its pressure
  // interpolated at three points 0.3 m and 0.6 m above the floor (more than h from it).
  const [scene] = poolScenes(poolLevel('rock', 40, { spacing: 0.125 }));
  const solver = new CpuFluidPool(scene).solver;
  // A fixed count of steps, not of seconds: the step scales with 1/c, and c with √g.
  solver.relaxation = new FireRelaxation();
  for (let step = 0; step < 1500; step++) solver.step();
  solver.updateForces();
  const at = (height: number) =>
    [
      [0, height, 0],
      [0.3, height, -0.2],
      [-0.25, height, 0.3],
    ].reduce(
      (sum, p) => sum + probePressure(solver, solver.grid, solver.kernels.h2, p as [number, number, number]),
      0,
    ) / 3;
  const pressure = at(POOL_FLOOR + 0.3);
  const gradient = (pressure - at(POOL_FLOOR + 0.6)) / 0.3;
  vi.doUnmock(CONSTANTS);
  return { gravity, density, firstTick, pressure, gradient };
}

describe('gravity and water density come from one place', () => {
  it('changed in src/core/constants.ts, Havok’s fall and the water’s hydrostatic pressure both follow', async () => {
    const earth = await measure(9.81, 1000);
    const other = await measure(5, 1200);
    for (const m of [earth, other])
      console.log(
        `g = ${m.gravity}, ρ0 = ${m.density}: after one tick of free fall ${m.firstTick.toFixed(5)} m/s (g·dt ${(m.gravity / 120).toFixed(5)}); ` +
          `pressure gradient ${m.gradient.toFixed(0)} Pa/m (ρ0·g ${(m.density * m.gravity).toFixed(0)})`,
      );
    for (const m of [earth, other]) {
      // One tick from rest: g·dt, less what Havok's first step takes (3.5% at both g: the ratio
      // below is the sharp check).
      expect(Math.abs(m.firstTick / (m.gravity / 120) - 1)).toBeLessThan(0.05);
      // Hydrostatic: the pressure falls by ρ0·g per metre up (measured between two heights, so the
      // relaxed surface's offset from the nominal one does not enter), within 5%.
      expect(Math.abs(m.gradient / (m.density * m.gravity) - 1)).toBeLessThan(0.05);
    }
    // And the two differ by the ratios of g and of ρ0·g: one Havok, one solver, one discretisation
    // error (the sound speed scales with √g, so the relaxed particles sit alike in both pools).
    expect(other.firstTick / earth.firstTick).toBeCloseTo(5 / 9.81, 4);
    expect(Math.abs(other.pressure / earth.pressure / ((5 * 1200) / (9.81 * 1000)) - 1)).toBeLessThan(0.005);
  });
});
