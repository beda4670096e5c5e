/**
 * FIRE, the fast inertial relaxation engine (Bitzek, Koskinen, Gähler, Moseler and Gumbsch 2006):
 * brings a fluid at rest to a minimum of its SPH energy before play. Each step, while the forces
 * do work on the particles (P = Σ a·v > 0), it turns the velocities toward the accelerations,
 * v ← (1 − α) v + α |v| â, and lets α fall; the moment P turns negative (past a minimum) it stops
 * every particle and starts again. Global sums, so one step's decision is the whole fluid's.
 *
 * Why not a velocity damper: a damped cubic lattice under gravity creeps toward its minimum over
 * many seconds, and released early it falls the rest of the way, 0.9 mm in the first second of a
 * 2 × 1 × 2 m pool (9e-3 J/kg of potential energy turned into jitter). FIRE reaches the minimum in
 * ~1,400 steps there and the released pool then keeps 1e-5 J/kg (docs/water-coupling.md).
 * The time step stays the solver's own (FIRE's dt growth is left out): the SPH's stable step is
 * the bound anyway, and the GPU runs the same rule (relaxState.wgsl).
 */
export const FIRE = {
  /** α at the start and after every stop. */
  alphaStart: 0.1,
  /** α ← α·alphaShrink per step after `delaySteps` steps with P > 0. */
  alphaShrink: 0.99,
  delaySteps: 5,
} as const;

/** The FIRE state of one fluid: α and the steps since the last stop. */
export class FireRelaxation {
  alpha: number = FIRE.alphaStart;
  stepsSinceStop = 0;
  /** Stops so far (P ≤ 0): a diagnostic. */
  stops = 0;

  /**
   * Steers `velocities` (vec4 per particle, the first `count`) toward `accelerations`, or stops
   * them all; call with the forces of the current positions, before the step integrates them.
   */
  steer(velocities: Float32Array, accelerations: Float32Array, count: number): void {
    let power = 0;
    let v2 = 0;
    let a2 = 0;
    for (let i = 0; i < count; i++) {
      for (let c = 0; c < 3; c++) {
        const v = velocities[4 * i + c];
        const a = accelerations[4 * i + c];
        power += a * v;
        v2 += v * v;
        a2 += a * a;
      }
    }
    const mix = fireMix(this, power, v2, a2);
    for (let i = 0; i < count; i++) {
      for (let c = 0; c < 3; c++)
        velocities[4 * i + c] = mix.keep * velocities[4 * i + c] + mix.toward * accelerations[4 * i + c];
    }
  }
}

/**
 * One FIRE decision from the step's sums (P = Σ a·v, Σ v², Σ a²), updating `state`: the new
 * velocity is keep·v + toward·a.
 */
export function fireMix(
  state: { alpha: number; stepsSinceStop: number; stops: number },
  power: number,
  v2: number,
  a2: number,
): { keep: number; toward: number } {
  if (!(power > 0)) {
    state.alpha = FIRE.alphaStart;
    state.stepsSinceStop = 0;
    state.stops++;
    return { keep: 0, toward: 0 };
  }
  const alpha = state.alpha;
  state.stepsSinceStop++;
  if (state.stepsSinceStop > FIRE.delaySteps) state.alpha *= FIRE.alphaShrink;
  return { keep: 1 - alpha, toward: a2 > 0 ? (alpha * Math.sqrt(v2)) / Math.sqrt(a2) : 0 };
}
