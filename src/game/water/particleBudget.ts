import { BOUNDARY_SAMPLES_PER_SPACING } from '../../fluid/boundary';
import { obstacleBox } from '../../fluid/scene';
import type { Quality } from '../../core/quality';
import { DEFAULT_POOL_BUDGET, type PoolScene } from './poolScene';

/**
 * How much water a level may ask of the chosen quality. The pools' fluid particles (and,
 * separately, the boundary samples on their walls and on the geometry in them) must fit the
 * quality's budget; a level over it is scaled down (every pool's particles farther apart) or,
 * where that would leave water too coarse to float the ball, refused: its pools run the analytic
 * fallback. Pure: the game shows the plan's message (a `waterBudget` event), tests call it in Node.
 */

/**
 * Particles (and boundary samples) all pools together may have: four default pools at medium
 * (4 × DEFAULT_POOL_BUDGET), halved at low and doubled at high as QUALITY_SPACING_SCALE changes
 * the count. The shipped levels' largest is level 3: 39,600 / 76,260 / 153,742 particles and
 * 16,560 / 24,992 / 38,609 boundary samples at low / medium / high.
 */
export const WATER_PARTICLE_BUDGET: Readonly<Record<Quality, number>> = {
  low: 2 * DEFAULT_POOL_BUDGET,
  medium: 4 * DEFAULT_POOL_BUDGET,
  high: 8 * DEFAULT_POOL_BUDGET,
};

/**
 * The coarsest spacing a pool may be scaled to, m: the ball's diameter. Coarser, the ball is
 * smaller than a particle and the pressure sum cannot float it (the worker's budget already puts
 * level 3's largest pool at 0.5 m).
 */
export const COARSEST_SPACING = 1;

/**
 * Particles per pool in the worker. Set when a tick of 2,048 particles took 17.5 ms (5.4 sub-steps,
 * TypeScript kernels). `npm run bench -- --worker-budget` (2026-12-22, the 2-core machine, WASM
 * kernels, level 3's largest pool with the ball in it): this budget's 1,792 particles take 2.0 ms a
 * tick (2 sub-steps), 4,096's 3,530 take 5.9 ms (71% of a core for real time), 6,144's 9.9 ms (past
 * the 8.3 ms real time allows). Raising it to 4,096 would re-record levels 6–12's SPH routes, each
 * then 2–3× as long to check in CI; kept until CI has the room.
 * Here, not in app/waterSetup.ts, so Node tools (record.ts) import it without the browser's shaders.
 */
export const WORKER_POOL_BUDGET = 2048;

/** Pools that run as fluid at once: each is a solver of its own, stepped every tick (the shipped levels have at most 3). */
export const MAX_FLUID_POOLS = 8;

export interface WaterBudgetPlan {
  verdict: 'fits' | 'scaled' | 'refused';
  quality: Quality;
  budget: number;
  /** Fluid particles and boundary samples at the quality's own spacing (upper bounds, see below). */
  particles: number;
  boundarySamples: number;
  /** What every pool's spacing is multiplied by (poolScenes' spacingScale): 1 unless scaled. */
  spacingScale: number;
  /** The fluid particles at that scale. */
  scaledParticles: number;
  /** What was done and why, for the player; absent when the water fits. */
  message?: string;
}

/** The lattice the fluid fits in the water box: whole layers per side (fluid/scene.ts fittedLattice); solids only take some away. */
function fluidParticles(pool: PoolScene, d: number): number {
  let n = 1;
  for (let a = 0; a < 3; a++) n *= Math.max(1, Math.round((pool.water.max[a] - pool.water.min[a]) / d));
  return n;
}

/** Samples sampleLocalBoxSurface puts on a box of these half sizes: the grid's nodes less its interior. */
function surfaceSamples(halfSize: readonly number[], spacing: number): number {
  const n = halfSize.map((h) => Math.max(1, Math.round((2 * h) / spacing)));
  return (
    (n[0] + 1) * (n[1] + 1) * (n[2] + 1) -
    Math.max(0, n[0] - 1) * Math.max(0, n[1] - 1) * Math.max(0, n[2] - 1)
  );
}

/** The domain's walls (as if closed) and every obstacle's whole surface: ramps and turned boxes are not clipped to the pool. */
function boundarySamples(pool: PoolScene, d: number): number {
  const spacing = d / BOUNDARY_SAMPLES_PER_SPACING;
  const { min, max } = pool.scene.domain;
  let n = surfaceSamples(
    [0, 1, 2].map((a) => (max[a] - min[a]) / 2),
    spacing,
  );
  for (const obstacle of pool.scene.obstacles ?? [])
    n += surfaceSamples(obstacleBox(obstacle).halfSize, spacing);
  return n;
}

const count = (n: number): string =>
  n < 1e7 ? Math.round(n).toLocaleString('en-US') : n.toExponential(1).replace('e+', 'e');

/**
 * The budget's verdict on a level's pools, built at `quality` (poolScenes with spacingScale 1):
 * 'fits' as they are; 'scaled' with the spacingScale ≥ 1 that brings the particles and boundary
 * samples within WATER_PARTICLE_BUDGET; 'refused' when that scale would pass COARSEST_SPACING in
 * some pool, or there are more than MAX_FLUID_POOLS pools.
 */
export function planWaterBudget(pools: readonly PoolScene[], quality: Quality): WaterBudgetPlan {
  const budget = WATER_PARTICLE_BUDGET[quality];
  const cost = (scale: number) => ({
    particles: pools.reduce((n, p) => n + fluidParticles(p, p.scene.spacing * scale), 0),
    boundary: pools.reduce((n, p) => n + boundarySamples(p, p.scene.spacing * scale), 0),
  });
  const fits = (c: { particles: number; boundary: number }) => c.particles <= budget && c.boundary <= budget;
  const asked = cost(1);
  const plan = {
    quality,
    budget,
    particles: asked.particles,
    boundarySamples: asked.boundary,
  };
  const noFluid = 'the pools run without fluid (the simple buoyancy)';
  if (pools.length > MAX_FLUID_POOLS)
    return {
      ...plan,
      verdict: 'refused',
      spacingScale: 1,
      scaledParticles: asked.particles,
      message: `The level has ${pools.length} pools, more than the ${MAX_FLUID_POOLS} that run as fluid: ${noFluid}`,
    };
  // Particles go as 1/scale³, boundary samples as 1/scale²; whole layers per side can round the
  // count up, so step on until it fits (each step 2% coarser; 300 steps are ×380).
  let scale = Math.max(1, Math.cbrt(asked.particles / budget), Math.sqrt(asked.boundary / budget));
  let scaled = cost(scale);
  for (let step = 0; step < 300 && !fits(scaled); step++) scaled = cost((scale *= 1.02));
  const coarsest = Math.max(...pools.map((p) => p.scene.spacing * scale), 0);
  const need =
    `The water needs about ${count(asked.particles)} particles` +
    (asked.boundary > budget ? ` and ${count(asked.boundary)} wall samples` : '') +
    ` at ${quality} quality`;
  if (coarsest > COARSEST_SPACING || !fits(scaled))
    return {
      ...plan,
      verdict: 'refused',
      spacingScale: scale,
      scaledParticles: scaled.particles,
      message: `${need} (budget ${count(budget)}): its particles would be ${coarsest.toPrecision(2)} m apart, coarser than the ${COARSEST_SPACING} m that floats the ball, so ${noFluid}`,
    };
  if (scale === 1) return { ...plan, verdict: 'fits', spacingScale: 1, scaledParticles: asked.particles };
  return {
    ...plan,
    verdict: 'scaled',
    spacingScale: scale,
    scaledParticles: scaled.particles,
    message: `${need}, over its budget of ${count(budget)}: scaled down to ${count(scaled.particles)} particles (${scale.toPrecision(3)}× farther apart)`,
  };
}
