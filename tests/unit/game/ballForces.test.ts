import { describe, expect, it } from 'vitest';
import {
  ballForces,
  boxWaterForce,
  pushDirection,
  submergedFraction,
  submergedVolume,
} from '../../../src/game/rules/ballForces';
import { BALL_MATERIALS, ballMass, ballVolume } from '../../../src/game/rules/materials';
import { boxAround } from '../../../src/core/box';
import type { Vec3 } from '../../../src/core/vec';
import { GRAVITY, WATER_DENSITY } from '../../../src/core/constants';
import { BALL_MATERIAL_NAMES } from '../../../src/game/levels/ballMaterialNames';

describe('materials table', () => {
  it('has physical densities: paper, wood and rubber float, rock sinks', () => {
    for (const name of ['paper', 'wood', 'rubber'] as const)
      expect(BALL_MATERIALS[name].density).toBeLessThan(WATER_DENSITY);
    expect(BALL_MATERIALS.rock.density).toBeGreaterThan(WATER_DENSITY);
    expect(BALL_MATERIALS.paper.density).toBeLessThan(BALL_MATERIALS.wood.density);
  });

  it('orders masses paper < wood < rock like Ballance (0.2 / 1.9 / 10)', () => {
    const m = (n: 'paper' | 'wood' | 'rock') => ballMass(BALL_MATERIALS[n]);
    expect(m('paper')).toBeLessThan(m('wood'));
    expect(m('wood')).toBeLessThan(m('rock'));
    // The seed's four materials, by name (a count alone would pass a renamed or swapped one).
    expect([...BALL_MATERIAL_NAMES].sort()).toEqual(['paper', 'rock', 'rubber', 'wood']);
  });
});

describe('pushDirection', () => {
  it('heading 0 maps forward to +z and right to +x', () => {
    expect(pushDirection(0, 1, 0)).toEqual([0, 1]);
    expect(pushDirection(1, 0, 0)).toEqual([1, 0]);
  });
  it('each quarter turn rotates forward clockwise seen from above: +z, +x, -z, -x', () => {
    const f = [0, 1, 2, 3].map((h) => pushDirection(0, 1, h).map((v) => v + 0));
    expect(f).toEqual([
      [0, 1],
      [1, 0],
      [0, -1],
      [-1, 0],
    ]);
  });
  it('a diagonal stick is clamped to length 1', () => {
    expect(Math.hypot(...pushDirection(1, 1, 0))).toBeCloseTo(1, 12);
  });
});

describe('buoyancy', () => {
  it('the submerged cap is half the sphere at depth r and all of it at 2r', () => {
    expect(submergedVolume(0.5, 0.5)).toBeCloseTo(((4 / 3) * Math.PI * 0.125) / 2, 12);
    expect(submergedVolume(0.5, 1)).toBeCloseTo((4 / 3) * Math.PI * 0.125, 12);
    expect(submergedVolume(0.5, -1)).toBe(0);
  });

  it('wood floats where the submerged fraction equals its density ratio 0.7', () => {
    const water = [boxAround([0, -1, 0], [10, 2, 10])];
    // Bisect the height where buoyancy equals weight.
    let lo = -1;
    let hi = 1;
    for (let i = 0; i < 60; i++) {
      const y = (lo + hi) / 2;
      const f = ballForces({
        material: 'wood',
        position: [0, y, 0],
        velocity: [0, 0, 0],
        push: [0, 0],
        waters: water,
        geysers: [],
      });
      if (f[1] > ballMass(BALL_MATERIALS.wood) * GRAVITY) lo = y;
      else hi = y;
    }
    expect(submergedFraction('wood', [0, lo, 0], water)).toBeCloseTo(0.7, 6);
    // Rock at full immersion still weighs more than the water it displaces.
    const full = ballForces({
      material: 'rock',
      position: [0, -1, 0],
      velocity: [0, 0, 0],
      push: [0, 0],
      waters: water,
      geysers: [],
    });
    expect(full[1]).toBeCloseTo(WATER_DENSITY * ballVolume(BALL_MATERIALS.rock) * GRAVITY, 6);
    expect(full[1]).toBeLessThan(ballMass(BALL_MATERIALS.rock) * GRAVITY);
  });
});

describe('boxWaterForce (the analytic fallback for push boxes, planks and rafts)', () => {
  const size: Vec3 = [1.4, 0.4, 1.2];
  const volume = 1.4 * 0.4 * 1.2;
  const water = boxAround([0, -1, 0], [4, 2, 4]); // surface at y = 0
  const still: Vec3 = [0, 0, 0];

  it('holds a 250 kg/m³ plank at rest where a quarter of it is under the surface (Archimedes)', () => {
    const mass = 250 * volume;
    const centre = 0.4 / 2 - 0.25 * 0.4; // a quarter of the height below y = 0
    const { force } = boxWaterForce(size, mass, [0, centre, 0], still, still, [water]);
    expect(force[1]).toBeCloseTo(mass * GRAVITY, 6);
  });

  it('is zero out of the water, and resists motion and spin in it', () => {
    const dry = boxWaterForce(size, 100, [0, 1, 0], [1, 1, 1], [1, 1, 1], [water]);
    expect([...dry.force, ...dry.torque].map(Math.abs)).toEqual([0, 0, 0, 0, 0, 0]);
    const { force, torque } = boxWaterForce(size, 100, [0, -1, 0], [1, -2, 0.5], [0, 3, 0], [water]);
    expect(force[0]).toBeLessThan(0);
    expect(force[2]).toBeLessThan(0);
    expect(force[1]).toBeGreaterThan(WATER_DENSITY * volume * GRAVITY); // buoyancy plus drag against sinking
    expect(torque[1]).toBeLessThan(0);
  });

  it('rights a tipped box: rolled about x or z, the deeper side lifts more, and the torque turns it back level', () => {
    const mass = 500 * volume;
    const centre = 0; // half under, as 500 kg/m³ floats
    for (const [axis, sign] of [
      [0, 1],
      [0, -1],
      [2, 1],
      [2, -1],
    ] as const) {
      const angle = (sign * 10 * Math.PI) / 180;
      const q = [0, 0, 0, Math.cos(angle / 2)];
      q[axis] = Math.sin(angle / 2);
      const { force, torque } = boxWaterForce(size, mass, [0, centre, 0], still, still, [water], q);
      // Still about its weight held up (a small tilt barely changes the displaced volume),
      expect(force[1] / (mass * GRAVITY)).toBeCloseTo(1, 1);
      // and the torque about the tilt axis opposes the tilt.
      expect(Math.sign(torque[axis])).toBe(-sign);
    }
    // Level, there is none.
    const level = boxWaterForce(size, mass, [0, centre, 0], still, still, [water]).torque;
    expect(Math.hypot(...level)).toBeLessThan(1e-9);
  });
});
