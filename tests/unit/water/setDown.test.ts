import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { LevelData } from '../../../src/game/levels/levelSchema';
import { parseLevel } from '../../../src/game/levels/parseLevel';
import { TICK_RATE, WATER_DENSITY } from '../../../src/core/constants';
import type { Quality } from '../../../src/core/quality';
import type { Vec3 } from '../../../src/core/vec';
import { BALL_MATERIALS } from '../../../src/game/rules/materials';
import { POOL_RELAX_SECONDS, type CpuFluidPool } from '../../../src/game/water/fluidPool';
import { poolSpacing } from '../../../src/game/water/poolScene';
import { withSim } from '../physics/harness';
import { waterLevel } from '../fluid/tanks';
import { capFraction, levelWith, NONE } from './pools';

/**
 * Set down gently (issue 17), on the game's coupling (CPU fluid, the two-tick lag with in-flight
 * offsets): a wood ball set down 5 cm above a relaxed pool settles within 3 s to its Archimedes
 * depth (within 5%), then moves at under 0.02 m/s rms, and raises no wave higher than 0.1 m anywhere
 * in the pool. The pools: level 3's first (at medium quality, as the issue measured it; its geyser
 * off: a jet keeps any pool moving), and two others of sizes nobody tuned on. The submerged share is
 * read against the water level beside the ball over the fourth second. (Rubber, 0.9, floats 5% deep at these spacings, and
 * a 500 kg/m³ box keeps bobbing at 0.03 m/s: docs/water-coupling.md, so they are not asserted here.)
 */
const R = BALL_MATERIALS.wood.radius;

interface PoolCase {
  name: string;
  level: LevelData;
  quality: Quality;
  /** The water's box and where the ball goes down (x, z). */
  water: { position: Vec3; size: Vec3 };
  ballAt: [number, number];
}

function level3Pool(): PoolCase {
  const raw = JSON.parse(readFileSync('levels/level-3.json', 'utf8')) as {
    spawn: object;
    elements: { type: string; position: Vec3; size: Vec3 }[];
  };
  const pool = raw.elements.filter((e) => e.type === 'water')[1];
  if (!pool) throw new Error('level 3 lost its first pool');
  const [x, , z] = pool.position;
  const level = parseLevel(
    {
      ...raw,
      spawn: { ...raw.spawn, position: [x, 40, z], material: 'wood' },
      // The other pools cost minutes and are far away; the geyser would keep this one moving.
      elements: raw.elements.filter((e) => (e.type !== 'water' || e === pool) && e.type !== 'geyser'),
    },
    'level-3 (first pool)',
  );
  return {
    name: `level 3's first pool (${pool.size.join(' × ')} m, medium quality)`,
    level,
    // The pool: 30,660 particles at medium. At low (d = 0.24 m, the ball 2 spacings across)
    // the ball kept 0.021 m/s over the fourth second.
    quality: 'medium',
    water: { position: pool.position, size: pool.size },
    ballAt: [x, z - 3],
  };
}

/** A pool of `size` on a floor box, its surface at y = 0. */
function otherPool(size: Vec3, spacing: number): PoolCase {
  const position: Vec3 = [0, -size[1] / 2, 0];
  return {
    name: `a ${size.join(' × ')} m pool (d = ${spacing} m)`,
    level: levelWith(
      [
        { type: 'box', position: [0, -size[1] - 0.25, 0], size: [size[0] + 1, 0.5, size[2] + 1] },
        { type: 'water', position, size, spacing },
      ],
      { position: [0, 45, 0], material: 'wood' },
    ),
    quality: 'medium',
    water: { position, size },
    ballAt: [0, 0],
  };
}

const CASES = [level3Pool(), otherPool([4.5, 1.2, 3], 0.125), otherPool([3.2, 1.5, 3.6], 0.15)];

interface SetDown {
  /** Share of the ball below the water level beside it, over the fourth second. */
  submerged: number;
  /** rms speed (m/s) over the fourth second, from displacement. */
  speed: number;
  /** The highest wave anywhere away from the ball over the 4 s (m). */
  wave: number;
  d: number;
}

async function setDown(c: PoolCase): Promise<SetDown> {
  const surface = c.water.position[1] + c.water.size[1] / 2;
  const water = c.level.elements.find((e) => e.type === 'water') as Extract<
    LevelData['elements'][number],
    { type: 'water' }
  >;
  const d = poolSpacing(water, c.quality);
  return withSim(
    c.level,
    ({ sim, tick }) => {
      const solver = (sim.fluidPools[0] as CpuFluidPool).solver;
      // The pool relaxes with the ball far above it; then it goes down 5 cm above the water.
      for (let t = 0; t < (POOL_RELAX_SECONDS + 0.1) * TICK_RATE; t++) {
        sim.placeBall([c.ballAt[0], 40, c.ballAt[1]]);
        tick(NONE);
      }
      sim.placeBall([c.ballAt[0], surface + R + 0.05, c.ballAt[1]]);
      const away = (x: number, z: number) => Math.hypot(x - c.ballAt[0], z - c.ballAt[1]) > R + 0.4;
      const result: SetDown = { submerged: 0, speed: 0, wave: -Infinity, d };
      let last = sim.snapshot().ball.position;
      for (let t = 1; t <= 4 * TICK_RATE; t++) {
        const s = tick(NONE);
        if (t > 3 * TICK_RATE) {
          result.speed +=
            s.ball.position.reduce((sum, x, k) => sum + ((x - last[k]) * TICK_RATE) ** 2, 0) / TICK_RATE;
          if (t % 12 === 0) {
            const level = waterLevel(solver, d, away);
            result.submerged += capFraction(R, level - (s.ball.position[1] - R)) / 10;
          }
        }
        last = s.ball.position;
        if (t % 6 === 0) result.wave = Math.max(result.wave, highestWave(solver, d, away, surface));
      }
      result.speed = Math.sqrt(result.speed);
      return result;
    },
    { water: 'cpu', waterQuality: c.quality },
  );
}

/**
 * The highest wave away from the bodies: over 0.5 m squares of the surface, the mean of their
 * columns' top particles (+ d/2) above the still level. A square, not a column: one particle
 * riding a column's top is not a wave.
 */
function highestWave(
  state: { count: number; positions: Float32Array },
  d: number,
  away: (x: number, z: number) => boolean,
  still: number,
): number {
  const tops = new Map<number, { x: number; z: number; y: number }>();
  for (let i = 0; i < state.count; i++) {
    const [x, y, z] = [state.positions[4 * i], state.positions[4 * i + 1], state.positions[4 * i + 2]];
    if (!away(x, z)) continue;
    const key = Math.floor(x / d) * 100_003 + Math.floor(z / d);
    const top = tops.get(key);
    if (!top || y > top.y) tops.set(key, { x, z, y });
  }
  const squares = new Map<number, { sum: number; n: number }>();
  for (const { x, z, y } of tops.values()) {
    const key = Math.floor(x / 0.5) * 100_003 + Math.floor(z / 0.5);
    const sq = squares.get(key) ?? { sum: 0, n: 0 };
    sq.sum += y + d / 2;
    sq.n++;
    squares.set(key, sq);
  }
  let highest = -Infinity;
  for (const { sum, n } of squares.values()) if (n >= 2) highest = Math.max(highest, sum / n - still);
  return highest;
}

describe('set down gently: a wood ball comes to rest at its Archimedes depth and makes no wave (CPU fluid, the game coupling)', () => {
  for (const c of CASES)
    it(`in ${c.name}`, async () => {
      const { submerged, speed, wave, d } = await setDown(c);
      const ratio = BALL_MATERIALS.wood.density / WATER_DENSITY;
      console.log(
        `${c.name}, d = ${d.toFixed(3)} m: wood submerged ${submerged.toFixed(3)} (Archimedes ${ratio}), ${speed.toExponential(1)} m/s rms over the fourth second; highest wave ${wave.toFixed(3)} m`,
      );
      expect(Math.abs(submerged - ratio) / ratio).toBeLessThan(0.05);
      expect(speed).toBeLessThan(0.02);
      expect(wave).toBeLessThan(0.1);
    });
});
