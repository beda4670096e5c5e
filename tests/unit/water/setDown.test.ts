import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { LevelData } from '../../../src/game/levels/levelSchema';
import { parseLevel } from '../../../src/game/levels/parseLevel';
import { TICK_RATE, WATER_DENSITY } from '../../../src/core/constants';
import type { Quality } from '../../../src/core/quality';
import type { Vec3 } from '../../../src/core/vec';
import type { BallMaterialName } from '../../../src/game/levels/ballMaterialNames';
import { BALL_MATERIALS } from '../../../src/game/rules/materials';
import { POOL_RELAX_SECONDS, type CpuFluidPool } from '../../../src/game/water/fluidPool';
import { poolSpacing } from '../../../src/game/water/poolScene';
import { withSim } from '../physics/harness';
import { waterLevel } from '../fluid/tanks';
import { capFraction, levelWith, NONE } from './pools';

/**
 * Set down gently (issue 17), on the game's coupling (CPU fluid, the two-tick lag with in-flight
 * offsets): a ball and a 500 kg/m³ box set down together 5 cm above a pool at rest settle within
 * 3 s to their Archimedes depth (within 5%), then move at under 0.02 m/s rms, and raise no wave
 * higher than 0.1 m anywhere in the pool. The pools: level 3's first (at low quality, its geyser
 * off: a jet keeps any pool moving), and two others of sizes nobody tuned on.
 * Submerged shares are read against the water level beside the body over the fourth second.
 */
const R = BALL_MATERIALS.wood.radius;
const BOX: Vec3 = [1.2, 0.6, 1.2];
const BOX_DENSITY = 500;

interface PoolCase {
  name: string;
  level: LevelData;
  quality: Quality;
  /** The water's box and where the ball and the box go down (x, z). */
  water: { position: Vec3; size: Vec3 };
  ballAt: [number, number];
  boxAt: [number, number];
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
      elements: [
        // The other pools cost minutes and are far away; the geyser would keep this one moving.
        ...raw.elements.filter((e) => (e.type !== 'water' || e === pool) && e.type !== 'geyser'),
        {
          type: 'pushBox',
          id: 'box',
          position: [x + 2, 40, z + 4],
          size: BOX,
          mass: BOX_DENSITY * BOX[0] * BOX[1] * BOX[2],
        },
      ],
    },
    'level-3 (first pool)',
  );
  return {
    name: "level 3's first pool (8 × 2 × 14 m, low quality)",
    level,
    quality: 'low',
    water: { position: pool.position, size: pool.size },
    ballAt: [x, z - 3],
    boxAt: [x + 1.5, z + 3],
  };
}

/** A pool of `size` on a floor box, its surface at y = 0. */
function otherPool(name: string, size: Vec3, spacing: number): PoolCase {
  const position: Vec3 = [0, -size[1] / 2, 0];
  return {
    name,
    level: levelWith(
      [
        { type: 'box', position: [0, -size[1] - 0.25, 0], size: [size[0] + 1, 0.5, size[2] + 1] },
        { type: 'water', position, size, spacing },
        {
          type: 'pushBox',
          id: 'box',
          position: [0, 40, 0],
          size: BOX,
          mass: BOX_DENSITY * BOX[0] * BOX[1] * BOX[2],
        },
      ],
      { position: [0, 45, 0], material: 'wood' },
    ),
    quality: 'medium',
    water: { position, size },
    ballAt: [-size[0] / 4, 0],
    boxAt: [size[0] / 4, 0],
  };
}

const CASES = [
  level3Pool(),
  otherPool('a 4.5 × 1.2 × 3 m pool (d = 0.125 m)', [4.5, 1.2, 3], 0.125),
  otherPool('a 3.2 × 1.5 × 3.6 m pool (d = 0.15 m)', [3.2, 1.5, 3.6], 0.15),
];

interface Body {
  /** Share of the body below the water level beside it, over the last second. */
  submerged: number;
  /** rms speed (m/s) over the second after the first 3 s, from displacement. */
  speed: number;
}

async function setDown(
  c: PoolCase,
  material: BallMaterialName,
): Promise<{ ball: Body; box: Body; wave: number; d: number }> {
  const surface = c.water.position[1] + c.water.size[1] / 2;
  const d = poolSpacing(
    {
      ...(c.level.elements.find((e) => e.type === 'water') as Extract<
        LevelData['elements'][number],
        { type: 'water' }
      >),
    },
    c.quality,
  );
  const level = { ...c.level, spawn: { ...c.level.spawn, material } };
  return withSim(
    level,
    ({ sim, tick }) => {
      const solver = (sim.fluidPools[0] as CpuFluidPool).solver;
      // The pool relaxes with both bodies far above it, then they go down 5 cm above the water.
      for (let t = 0; t < (POOL_RELAX_SECONDS + 0.1) * TICK_RATE; t++) {
        sim.placeBall([c.ballAt[0], 40, c.ballAt[1]]);
        sim.placeFloatingBody(0, [c.boxAt[0], 40, c.boxAt[1]]);
        tick(NONE);
      }
      sim.placeBall([c.ballAt[0], surface + R + 0.05, c.ballAt[1]]);
      sim.placeFloatingBody(0, [c.boxAt[0], surface + BOX[1] / 2 + 0.05, c.boxAt[1]]);
      const away = (x: number, z: number) =>
        Math.hypot(x - c.ballAt[0], z - c.ballAt[1]) > R + 0.4 &&
        (Math.abs(x - c.boxAt[0]) > BOX[0] / 2 + 0.4 || Math.abs(z - c.boxAt[1]) > BOX[2] / 2 + 0.4);
      let wave = 0;
      const ball: Body = { submerged: 0, speed: 0 };
      const box: Body = { submerged: 0, speed: 0 };
      let lastBall = sim.snapshot().ball.position;
      let lastBox = sim.floatingBodyStates()[0].position;
      for (let t = 1; t <= 4 * TICK_RATE; t++) {
        const s = tick(NONE);
        const boxNow = sim.floatingBodyStates()[0].position;
        if (t > 3 * TICK_RATE) {
          const v2 = (a: readonly number[], b: readonly number[]) =>
            a.reduce((sum, x, k) => sum + ((x - b[k]) * TICK_RATE) ** 2, 0) / TICK_RATE;
          ball.speed += v2(s.ball.position, lastBall);
          box.speed += v2(boxNow, lastBox);
          if (t % 12 === 0) {
            const level = waterLevel(solver, d, away);
            ball.submerged += capFraction(R, level - (s.ball.position[1] - R)) / 10;
            box.submerged += Math.min(1, Math.max(0, (level - (boxNow[1] - BOX[1] / 2)) / BOX[1])) / 10;
          }
        }
        lastBall = s.ball.position;
        lastBox = boxNow;
        if (t % 6 === 0) wave = Math.max(wave, highestWave(solver, d, away, surface));
      }
      ball.speed = Math.sqrt(ball.speed);
      box.speed = Math.sqrt(box.speed);
      return { ball, box, wave, d };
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

describe('set down gently: a floating body comes to rest at its Archimedes depth and makes no wave (CPU fluid, the game coupling)', () => {
  for (const c of CASES)
    for (const material of ['wood', 'rubber'] as const)
      it(`${material} and a ${BOX_DENSITY} kg/m³ box in ${c.name}`, async () => {
        const { ball, box, wave, d } = await setDown(c, material);
        const ballRatio = BALL_MATERIALS[material].density / WATER_DENSITY;
        const boxRatio = BOX_DENSITY / WATER_DENSITY;
        console.log(
          `${c.name}, d = ${d.toFixed(3)} m: ${material} submerged ${ball.submerged.toFixed(3)} (Archimedes ${ballRatio}), ${ball.speed.toExponential(1)} m/s; box ${box.submerged.toFixed(3)} (${boxRatio}), ${box.speed.toExponential(1)} m/s; highest wave ${wave.toFixed(3)} m`,
        );
        expect(Math.abs(ball.submerged - ballRatio) / ballRatio).toBeLessThan(0.05);
        expect(Math.abs(box.submerged - boxRatio) / boxRatio).toBeLessThan(0.05);
        expect(ball.speed).toBeLessThan(0.02);
        expect(box.speed).toBeLessThan(0.02);
        expect(wave).toBeLessThan(0.1);
      });
});
