import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { buildScene } from '../../../src/fluid/scene';
import { LEVEL_SCHEMA_VERSION } from '../../../src/game/levels/levelSchema';
import { parseLevel } from '../../../src/game/levels/parseLevel';
import {
  DEFAULT_POOL_BUDGET,
  QUALITY_SPACING_SCALE,
  dryGeysers,
  poolScenes,
  poolSpacing,
} from '../../../src/game/water/poolScene';
import { levelWith } from './pools';
import { GRAVITY } from '../../../src/core/constants';
import { QUALITIES } from '../../../src/core/quality';

const water = { type: 'water', position: [0, -1, 0], size: [4, 2, 6], spacing: 0.2 };

describe('level → fluid scene (pure)', () => {
  it('a version-1 file loads, migrated: pools take the budget spacing and 1.5 m of headroom, geysers keep their push', () => {
    const v1 = {
      schemaVersion: 1,
      id: 'old',
      name: 'Old',
      timeOfDay: 12,
      spawn: { position: [0, 0.5, -3] },
      goal: { position: [0, 1, 60], size: [3, 2, 3] },
      killHeight: -10,
      medals: { gold: 30, silver: 40, bronze: 55 },
      elements: [
        { type: 'water', position: [0, -1.1, 23], size: [8, 2, 14] },
        { type: 'geyser', position: [0, -2, 20], radius: 1, height: 3, acceleration: 18 },
      ],
    };
    const level = parseLevel(JSON.stringify(v1), 'old.json');
    expect(level.schemaVersion).toBe(LEVEL_SCHEMA_VERSION);
    const [w, g] = level.elements;
    expect(w).toMatchObject({ type: 'water', headroom: 1.5 });
    expect(w.type === 'water' && w.spacing).toBe(undefined);
    expect(g).toMatchObject({ type: 'geyser', acceleration: 18 });
    const [pool] = poolScenes(level);
    // 224 m³ at the budget: d = ∛(224 / 32768) = 0.19 m, a little more where whole layers round up.
    expect(pool.scene.spacing).toBeGreaterThanOrEqual(Math.cbrt(224 / DEFAULT_POOL_BUDGET));
    expect(pool.scene.spacing).toBeLessThan(1.05 * Math.cbrt(224 / DEFAULT_POOL_BUDGET));
    const cells = [8, 2, 14].map((s) => Math.round(s / pool.scene.spacing));
    expect(cells[0] * cells[1] * cells[2]).toBeLessThanOrEqual(DEFAULT_POOL_BUDGET);
    expect(pool.scene.emitters).toHaveLength(1);
  });

  it('the domain is the water box with headroom and an open top; the ball is body 0, parked above the water', () => {
    const [pool] = poolScenes(levelWith([water], { position: [0, 1, 0], material: 'wood' }));
    expect(pool.id).toBe('water-0');
    expect(pool.scene.domain).toMatchObject({ min: [-2, -2, -3], max: [2, 1.5, 3], open: ['+y'] });
    expect(pool.scene.fluid).toEqual([{ min: [-2, -2, -3], max: [2, 0, 3] }]);
    const [ball] = pool.scene.bodies!;
    expect(ball).toMatchObject({ shape: 'sphere', radius: 0.5, position: [0, 1, 0] });
    expect(pool.bodyIds).toEqual(['ball']);
    // Away from the pool it waits clear of the water, inside the domain.
    expect(pool.parked[0][1] - 0.5).toBeGreaterThan(0);
    expect(pool.parked[0][1]).toBeLessThan(1.5);
  });

  it('a body that starts in the water (a rebuild after a device loss, a push box placed in a pool) displaces it', () => {
    // Faces on the lattice's cell boundaries (the cells of side d = 0.2 m start at the pool's corner):
    // it then takes exactly its own cells. Elsewhere a cell it cuts is emptied too.
    const box = { type: 'pushBox', id: 'raft', position: [-0.1, -1.1, -0.1], size: [1, 0.6, 1], mass: 300 };
    const level = levelWith([water, box], { position: [0, 1, 0], material: 'wood' });
    const count = (at?: [number, number, number][]) =>
      buildScene(poolScenes(level, 'medium', at)[0].scene, { balanceAtWalls: false }).positions.length / 4;
    const [inWater, parked] = [
      count(),
      count([
        [0, 1, 0],
        [0, 5, 0],
      ]),
    ];
    const cells = (1 * 0.6 * 1) / 0.2 ** 3;
    console.log(
      `particles with the box in the water: ${inWater}, with it parked: ${parked} (its volume: ${cells} cells)`,
    );
    expect(parked - inWater).toBe(Math.round(cells));
    expect(poolScenes(level)[0].bodyIds).toEqual(['ball', 'raft']);
  });

  it('the floaters in the water from the start are its residents (they settle with it); a box above it, the ball and a moving platform are not', () => {
    const floating = { type: 'pushBox', id: 'float', position: [1, -0.1, 0], size: [1, 0.4, 1], mass: 200 };
    // Its bottom 5 cm above the surface: it is dropped in.
    const above = { ...floating, id: 'above', position: [-1, 0.25, 0] };
    const beside = { ...floating, id: 'beside', position: [3, -0.1, 0] };
    const platform = {
      type: 'movingPlatform',
      id: 'wader',
      from: [0, 0, -2],
      to: [0, 0, 2],
      size: [1, 0.4, 1],
      period: 4,
    };
    const level = levelWith([water, floating, above, beside, platform], {
      position: [0, -0.3, 1.5],
      material: 'wood',
    });
    const [pool] = poolScenes(level);
    expect(pool.bodyIds).toEqual(['ball', 'float', 'above', 'beside', 'wader']);
    expect(pool.residents).toEqual([1]);
    // Level 4's moat: the bridge's twelve planks and the raft float in it from the start.
    const level4 = parseLevel(readFileSync('levels/level-4.json', 'utf8'), 'level-4.json');
    const [moat] = poolScenes(level4, 'low');
    expect(moat.residents).toEqual(
      moat.bodyIds.flatMap((id, k) => (id.startsWith('moat-bridge') || id === 'raft' ? [k] : [])),
    );
    expect(moat.residents).toHaveLength(13);
  });

  it('a moving platform or gate whose motion reaches into the pool is a body moved by its script; one that stays clear is not', () => {
    const through = {
      type: 'movingPlatform',
      id: 'wader',
      from: [-1.5, 0, 0],
      to: [1.5, 0, 0],
      size: [0.6, 0.8, 1.6],
      period: 4,
    };
    // Sinking by its height, the gate's bottom goes from 1 m above the water to its surface: it
    // reaches into the 1.5 m of headroom, where splashes fly.
    const gate = {
      type: 'gate',
      id: 'sluice',
      position: [0, 2, 2],
      size: [4, 2, 0.4],
      trigger: { position: [0, 0.5, 9], size: [1, 1, 1], by: 'ball' },
    };
    const away = { ...through, id: 'ferry', from: [0, 0, 9], to: [0, 0, 12] };
    const level = levelWith(
      [water, through, gate, away, { type: 'box', position: [0, -0.5, 10], size: [4, 1, 6] }],
      {
        position: [0, 1, 9],
        material: 'wood',
      },
    );
    const [pool] = poolScenes(level);
    expect(pool.bodyIds).toEqual(['ball', 'wader', 'sluice']);
    const bodies = pool.scene.bodies!;
    expect(bodies.slice(1).map((b) => b.shape === 'box' && b.fixed)).toEqual([true, true]);
    expect(bodies[1].shape === 'box' && bodies[1].size).toEqual([0.6, 0.8, 1.6]);
  });

  it('level geometry sharing volume with the pool becomes obstacles; geometry beside or away from it does not', () => {
    const level = levelWith(
      [
        water,
        { type: 'box', position: [0, -1.5, 0], size: [1, 1, 1] }, // inside
        { type: 'box', position: [2.25, -1, 0], size: [0.5, 4, 6] }, // side wall, touching only
        { type: 'box', position: [0, -1, 20], size: [1, 1, 1] }, // far away
        { type: 'box', position: [1, -1.5, 1], size: [1, 1, 1], rotationY: 30 }, // rotated, inside
        { type: 'box', position: [0, -2.25, 0], size: [40, 1, 40] }, // a floor 0.25 m into it, clipped
        { type: 'ramp', from: [0, -2, 2], to: [0, 0.5, 4], width: 2 }, // out of the water
        { type: 'cylinder', position: [-1, -1.5, -1], radius: 0.3, height: 1 },
      ],
      { position: [0, 1, 0], material: 'wood' },
    );
    const obstacles = poolScenes(level)[0].scene.obstacles!;
    expect(obstacles).toHaveLength(5);
    expect(obstacles[0]).toEqual({ min: [-0.5, -2, -0.5], max: [0.5, -1, 0.5] });
    expect(obstacles[1]).toEqual({ center: [1, -1.5, 1], size: [1, 1, 1], rotation: 30 });
    // Clipped to the domain plus two kernel radii (2 · 1.9 · 0.2 m): nothing farther reaches a particle.
    const floor = obstacles[2] as { min: number[]; max: number[] };
    [-2.76, -2.75, -3.76].forEach((v, a) => expect(floor.min[a]).toBeCloseTo(v, 9));
    [2.76, -1.75, 3.76].forEach((v, a) => expect(floor.max[a]).toBeCloseTo(v, 9));
    expect(obstacles[3]).toEqual({
      shape: 'ramp',
      from: [0, -2, 2],
      to: [0, 0.5, 4],
      width: 2,
      thickness: 0.4,
    });
    // The cylinder: an upright box of the same cross-section, π·r².
    const c = obstacles[4] as { min: number[]; max: number[] };
    expect((c.max[0] - c.min[0]) * (c.max[2] - c.min[2])).toBeCloseTo(Math.PI * 0.09, 9);
    expect(c.max[1] - c.min[1]).toBeCloseTo(1, 9);
  });

  it('a geyser in a pool becomes an emitter jetting at √(2·g·height) from the far half’s water; one on dry land stays a push', () => {
    const level = levelWith(
      [
        water,
        { type: 'geyser', position: [0, -2, -2], radius: 0.3, height: 1.8, period: 4, duty: 0.25 },
        { type: 'geyser', position: [10, 0, 0], radius: 1, height: 5 },
      ],
      { position: [0, 1, 0], material: 'wood' },
    );
    const [pool] = poolScenes(level);
    expect(pool.geyserElements).toEqual([1]);
    const [e] = pool.scene.emitters!;
    expect(e.speed).toBeCloseTo(Math.sqrt(2 * GRAVITY * 1.8), 9);
    expect(e).toMatchObject({ direction: [0, 1, 0], radius: 0.3, period: 4, duty: 0.25 });
    // At 1.5 spacings above the floor, inside the water.
    expect(e.position).toEqual([0, -2 + 1.5 * 0.2, -2]);
    // The nozzle is at x = 0, z = −2 of a pool running x −2 … 2, z −3 … 3: the sink is the water
    // below mid-depth within 1.5 m of it (3 radii would be 0.9 m), cut at the pool's end.
    expect(e.sink).toEqual({ min: [-1.5, -2, -3], max: [1.5, -1, -0.5] });
    expect(dryGeysers(level)).toEqual([level.elements[2]]);
  });

  it('quality scales the spacing: low holds about half the particles of medium, high about twice', () => {
    const level = levelWith([water], { position: [0, 1, 0], material: 'wood' });
    const counts = QUALITIES.map((q) => {
      const [pool] = poolScenes(level, q);
      expect(pool.scene.spacing).toBeCloseTo(0.2 * QUALITY_SPACING_SCALE[q], 9);
      return buildScene(pool.scene, { balanceAtWalls: false }).positions.length / 4;
    });
    console.log(`particles at low / medium / high: ${counts.join(' / ')}`);
    expect(counts[0] / counts[1]).toBeGreaterThan(0.4);
    expect(counts[0] / counts[1]).toBeLessThan(0.6);
    expect(counts[2] / counts[1]).toBeGreaterThan(1.7);
    expect(counts[2] / counts[1]).toBeLessThan(2.3);
    expect(poolSpacing({ type: 'water', position: [0, 0, 0], size: [1, 1, 1], headroom: 1 })).toBe(0.1);
  });

  it('every shipped level maps to fluid scenes within the particle budget at medium quality', () => {
    for (const n of [1, 2, 3, 4]) {
      const file = `levels/level-${n}.json`;
      const level = parseLevel(readFileSync(file, 'utf8'), file);
      for (const pool of poolScenes(level)) {
        const count = buildScene(pool.scene, { balanceAtWalls: false }).positions.length / 4;
        expect(count, `${file} ${pool.id}`).toBeGreaterThan(0);
        expect(count, `${file} ${pool.id}`).toBeLessThanOrEqual(DEFAULT_POOL_BUDGET);
      }
    }
  });
});
