import { describe, expect, it } from 'vitest';
import { GRAVITY, WATER_DENSITY } from '../../../src/core/constants';
import type { Vec3 } from '../../../src/core/vec';
import { BODY_SAMPLES_PER_SPACING, boundaryPressureCorrection } from '../../../src/fluid/boundary';
import { defaultSmoothingRadius } from '../../../src/fluid/params';
import { FireRelaxation } from '../../../src/fluid/relaxation';
import { CpuFluidPool } from '../../../src/game/water/fluidPool';
import { poolScenes } from '../../../src/game/water/poolScene';
import { levelWith } from '../water/pools';

/**
 * Archimedes with no free surface to measure: a ball held fully under water (its top 0.4 m below the
 * surface, its bottom 0.6 m above the floor) feels ρ·V·g upward. The pool relaxes around it (FIRE),
 * then the lift is averaged over 0.5 s. With β = boundaryPressureCorrection on the body's samples
 * (FluidParams.bodyPressureCorrection) it does, within 3% (0.975 and 0.977 at d = 0.15 and 0.2 m, 0.99 at 0.1 and 0.125).
 * The default is still Akinci's β = 1, which reads 0.86–0.90 (docs/water-coupling.md says why it stays).
 */
const CENTRE: Vec3 = [0, -1.4, 0];
const RADIUS = 0.5;

function heldLift(spacing: number, bodyPressureCorrection?: number): number {
  const level = levelWith(
    [
      { type: 'box', position: [0, -2.75, 0], size: [4, 0.5, 4] },
      { type: 'water', position: [0, -1.5, 0], size: [3, 2, 3], spacing },
    ],
    { position: CENTRE, material: 'wood' },
  );
  const [built] = poolScenes(level, 'medium', [CENTRE]);
  const scene =
    bodyPressureCorrection === undefined
      ? built
      : { ...built, scene: { ...built.scene, params: { ...built.scene.params, bodyPressureCorrection } } };
  const solver = new CpuFluidPool(scene, 0).solver;
  solver.setBodyState(0, {
    position: CENTRE,
    orientation: [0, 0, 0, 1],
    velocity: [0, 0, 0],
    angularVelocity: [0, 0, 0],
  });
  solver.relaxation = new FireRelaxation();
  for (let i = 0; i < 2500; i++) solver.step();
  solver.relaxation = null;
  let sum = 0;
  let steps = 0;
  const start = solver.time;
  while (solver.time < start + 0.5) {
    solver.step();
    sum += solver.bodyForces()[0].force[1];
    steps++;
  }
  return sum / steps / (WATER_DENSITY * ((4 / 3) * Math.PI * RADIUS ** 3) * GRAVITY);
}

describe('a ball held under water feels ρVg with the body β (CPU solver, the game pool)', () => {
  for (const d of [0.2, 0.15])
    it(`at d = ${d} m (the ball ${((2 * RADIUS) / d).toFixed(1)} spacings across), within 3%`, () => {
      const beta = boundaryPressureCorrection(defaultSmoothingRadius(d), d, d / BODY_SAMPLES_PER_SPACING);
      const lift = heldLift(d, beta);
      console.log(`d = ${d}, β = ${beta.toFixed(3)}: lift ${lift.toFixed(3)} of ρVg`);
      expect(Math.abs(lift - 1)).toBeLessThan(0.03);
    });

  it("Akinci's plain boundary pressure on the body (β = 1, the default) reads 10–15% low: the check can fail", () => {
    const lift = heldLift(0.2);
    console.log(`d = 0.2, β = 1: lift ${lift.toFixed(3)} of ρVg`);
    expect(lift).toBeLessThan(0.95);
  });
});
