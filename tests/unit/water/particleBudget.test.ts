import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { buildScene } from '../../../src/fluid/scene';
import { parseLevel } from '../../../src/game/levels/parseLevel';
import {
  COARSEST_SPACING,
  MAX_FLUID_POOLS,
  WATER_PARTICLE_BUDGET,
  WORKER_POOL_BUDGET,
  planWaterBudget,
} from '../../../src/game/water/particleBudget';
import { poolScenes } from '../../../src/game/water/poolScene';
import { QUALITIES, type Quality } from '../../../src/core/quality';
import { levelWith } from './pools';
import { shippedLevelIds } from '../../../testing/shippedLevels';

const spawn = { position: [0, 3, -20] as [number, number, number], material: 'wood' as const };
const plan = (elements: unknown[], quality: Quality = 'medium') =>
  planWaterBudget(poolScenes(levelWith(elements, spawn), quality), quality);

describe('the water particle budget (pure)', () => {
  const level3 = parseLevel(readFileSync('levels/level-3.json', 'utf8'), 'level-3');
  // Every shipped level with water (docs/levels.md states each one's budget).
  const shipped = shippedLevelIds()
    .map((id) => parseLevel(readFileSync(`levels/${id}.json`, 'utf8'), id))
    .filter((level) => level.elements.some((e) => e.type === 'water'));

  it('the shipped pools fit every quality, and the worker’s per-pool budget too', () => {
    for (const level of shipped)
      for (const quality of QUALITIES) {
        const result = planWaterBudget(poolScenes(level, quality), quality);
        expect(result).toMatchObject({ verdict: 'fits', spacingScale: 1 });
        expect(result.message).toBeUndefined();
        expect(result.particles).toBeLessThan(0.65 * WATER_PARTICLE_BUDGET[quality]);
      }
    for (const level of shipped) {
      const worker = planWaterBudget(poolScenes(level, 'low', undefined, WORKER_POOL_BUDGET), 'low');
      expect(worker.verdict).toBe('fits');
    }
  });

  it('its counts are what the fluid builds: particles at most the lattice (solids take some), boundary samples at least as many and within 30% (the walls counted closed)', () => {
    // Level 3 at medium: three pools, one with geometry in it (built without the wall balance, as counts go).
    const pools = poolScenes(level3, 'medium');
    let particles = 0;
    let boundary = 0;
    for (const pool of pools) {
      const setup = buildScene(pool.scene, { balanceAtWalls: false });
      particles += setup.positions.length / 4;
      boundary += setup.boundary.length / 4;
    }
    const estimate = planWaterBudget(pools, 'medium');
    expect(estimate.particles).toBeGreaterThanOrEqual(particles);
    expect(estimate.particles).toBeLessThan(1.05 * particles);
    expect(estimate.boundarySamples).toBeGreaterThanOrEqual(boundary);
    expect(estimate.boundarySamples).toBeLessThan(1.3 * boundary);
  });

  it('water over the budget is scaled down to just within it, and says so', () => {
    // 10 × 2 × 10 m at 4 cm: 3,125,000 particles, 24 times medium's 131,072.
    const result = plan([{ type: 'water', position: [0, -1, 0], size: [10, 2, 10], spacing: 0.04 }]);
    expect(result.verdict).toBe('scaled');
    expect(result.particles).toBe(3_125_000);
    expect(result.scaledParticles).toBeLessThanOrEqual(WATER_PARTICLE_BUDGET.medium);
    expect(result.scaledParticles).toBeGreaterThan(0.9 * WATER_PARTICLE_BUDGET.medium);
    expect(result.spacingScale).toBeCloseTo(Math.cbrt(3_125_000 / 131_072), 1);
    expect(result.message).toBe(
      'The water needs about 3,125,000 particles and 213,002 wall samples at medium quality, over its budget of 131,072: ' +
        `scaled down to ${result.scaledParticles.toLocaleString('en-US')} particles (${result.spacingScale.toPrecision(3)}× farther apart)`,
    );
    // The scale is the one poolScenes builds with.
    const level = levelWith(
      [{ type: 'water', position: [0, -1, 0], size: [10, 2, 10], spacing: 0.04 }],
      spawn,
    );
    const [scaled] = poolScenes(level, 'medium', undefined, Infinity, result.spacingScale);
    expect(scaled.scene.spacing).toBeCloseTo(0.04 * result.spacingScale, 12);
    expect(planWaterBudget([scaled], 'medium')).toMatchObject({
      verdict: 'fits',
      particles: result.scaledParticles,
    });
  });

  it("each quality's budget follows its particle count: one pool fits all three, two are scaled at all three", () => {
    // 120,000 particles at medium's 0.1 m (61,440 at low, 243,750 at high): each within its budget.
    const pool = { type: 'water', position: [0, -1, 0], size: [12, 1, 10], spacing: 0.1 };
    const two = [pool, { ...pool, position: [0, -1, 30] }];
    for (const quality of QUALITIES) {
      expect(plan([pool], quality).verdict).toBe('fits');
      expect(plan(two, quality).verdict).toBe('scaled');
    }
  });

  it('water too large to run at a spacing that floats the ball is refused, and says what runs instead', () => {
    // 200 × 5 × 200 m at 0.3 m: 7.6 million particles; within medium's budget they would be 1.2 m apart.
    const result = plan([{ type: 'water', position: [0, -2, 0], size: [200, 5, 200], spacing: 0.3 }]);
    expect(result.verdict).toBe('refused');
    // Its floor alone needs 948,476 boundary samples at 0.3 m: the message names both.
    expect(result.message).toBe(
      'The water needs about 7,563,113 particles and 948,476 wall samples at medium quality (budget 131,072): ' +
        'its particles would be 1.2 m apart, coarser than the 1 m that floats the ball, so the pools run without fluid (the simple buoyancy)',
    );
    // A lake without its own spacing fits its default budget only 3.5 m apart: refused as well.
    const lake = plan([{ type: 'water', position: [0, -2, 0], size: [600, 4, 600] }]);
    expect(lake.verdict).toBe('refused');
    expect(lake.message).toMatch(/its particles would be 3\.5 m apart/);
    // The limit itself: a pool at exactly COARSEST_SPACING runs, one a little coarser does not.
    const at = (spacing: number) => plan([{ type: 'water', position: [0, -1, 0], size: [8, 2, 8], spacing }]);
    expect(at(COARSEST_SPACING).verdict).toBe('fits');
    expect(at(COARSEST_SPACING * 1.01).verdict).toBe('refused');
  });

  it('a huge slab crossing a small pool counts its whole surface, and is refused rather than sampled', () => {
    // A ramp 2 km long and 2 km wide through a 4 m pool: 8e8 boundary samples at 0.1 m.
    const result = plan([
      { type: 'water', position: [0, -1, 0], size: [4, 1, 4], spacing: 0.1 },
      { type: 'ramp', from: [-999, -1, 0], to: [999, -1.2, 0], width: 2000 },
    ]);
    expect(result.boundarySamples).toBeGreaterThan(7e8);
    expect(result.verdict).toBe('refused');
    expect(result.message).toMatch(/and 8\.\de8 wall samples at medium quality/);
  });

  it(`more than ${MAX_FLUID_POOLS} pools are refused`, () => {
    const pools = (n: number) =>
      Array.from({ length: n }, (_, i) => ({
        type: 'water',
        position: [i * 10, -1, 0],
        size: [2, 1, 2],
        spacing: 0.2,
      }));
    expect(plan(pools(MAX_FLUID_POOLS)).verdict).toBe('fits');
    expect(plan(pools(MAX_FLUID_POOLS + 1))).toMatchObject({
      verdict: 'refused',
      message: `The level has 9 pools, more than the 8 that run as fluid: the pools run without fluid (the simple buoyancy)`,
    });
  });
});
