import { describe, expect, it } from 'vitest';
import {
  fanAirSpeed,
  fanColumn,
  fanForce,
  fanOn,
  SPHERE_DRAG_COEFFICIENT,
} from '../../../src/game/rules/airFlow';
import { padLaunchSpeed, padStruck, padSurface } from '../../../src/game/rules/bouncePad';
import { AIR_DENSITY, TICK_SECONDS } from '../../../src/core/constants';
import { parseLevel } from '../../../src/game/levels/parseLevel';
import { levelJson } from './testLevels';
import { levelElementSchema } from '../../../src/game/levels/levelSchema';

const level = (elements: unknown[]) => parseLevel(levelJson(elements), 'fans.json');
const fanLevel = (fan: Record<string, unknown>) =>
  level([{ type: 'fan', position: [0, 0, 0], ...fan }]).elements[0] as Parameters<typeof fanColumn>[0];

describe('the schema of fans and bounce pads', () => {
  it('describes every field (what the level editor shows beside it)', () => {
    for (const type of ['fan', 'bouncePad']) {
      const option = levelElementSchema.options.find((o) => o.shape.type.value === type)!;
      const fields = Object.entries(option.shape).filter(([key]) => key !== 'type' && key !== 'id');
      expect(fields.length).toBeGreaterThan(3);
      for (const [key, field] of fields)
        expect((field as { description?: string }).description, `${type}.${key}`).toMatch(/\w{3}/);
    }
  });
});

describe('fan rules (airFlow.ts)', () => {
  it('fills its defaults and refuses bad values', () => {
    const fan = fanLevel({});
    expect(fan).toMatchObject({ direction: 'up', width: 2, length: 6, airSpeed: 60 });
    expect(() => fanLevel({ airSpeed: 0 })).toThrow(/elements\[0\]\.airSpeed/);
    expect(() => fanLevel({ direction: 'sideways' })).toThrow(/elements\[0\]\.direction/);
    expect(() => fanLevel({ duty: 1.5, period: 2 })).toThrow(/elements\[0\]\.duty/);
  });

  it('at rest at the grille a ball feels ½·ρ·C_d·πr²·u₀² along the axis, whatever its material', () => {
    const column = fanColumn(fanLevel({ direction: '+x', width: 3, airSpeed: 50 }));
    const f = fanForce(column, [0.6, 0, 0], [0, 0, 0], 0.5, 0);
    const expected = 0.5 * AIR_DENSITY * SPHERE_DRAG_COEFFICIENT * Math.PI * 0.25 * 50 ** 2 * (1 - 0.6 / 6);
    expect(f[0]).toBeCloseTo(expected, 6);
    expect(f[1]).toBe(0);
    expect(f[2]).toBe(0);
  });

  it('falls to nothing at the end of the column and outside it; half a ball over the edge gets half', () => {
    const column = fanColumn(fanLevel({ width: 2 }));
    expect(fanAirSpeed(column, 6)).toBe(0);
    expect(fanAirSpeed(column, 3)).toBeCloseTo(60 * Math.sqrt(0.5), 9);
    expect(fanForce(column, [0, 6.5, 0], [0, 0, 0], 0.5, 0)).toEqual([0, 0, 0]);
    expect(fanForce(column, [0, -0.2, 0], [0, 0, 0], 0.5, 0)).toEqual([0, 0, 0]);
    const inside = fanForce(column, [0, 1, 0], [0, 0, 0], 0.5, 0)[1];
    // Centre on the column's edge (x = 1): half the ball's width is in the air.
    expect(fanForce(column, [1, 1, 0], [0, 0, 0], 0.5, 0)[1]).toBeCloseTo(inside / 2, 9);
    expect(fanForce(column, [1.6, 1, 0], [0, 0, 0], 0.5, 0)[1]).toBe(0);
  });

  it('drags by the relative air speed: a ball moving with the air feels less, one outrunning it is held back', () => {
    const column = fanColumn(fanLevel({}));
    const still = fanForce(column, [0, 1, 0], [0, 0, 0], 0.5, 0)[1];
    const rising = fanForce(column, [0, 1, 0], [0, 10, 0], 0.5, 0)[1];
    const outrunning = fanForce(column, [0, 1, 0], [0, 80, 0], 0.5, 0)[1];
    expect(rising).toBeLessThan(still);
    expect(rising).toBeGreaterThan(0);
    expect(outrunning).toBeLessThan(0);
  });

  it('blows only in the on share of its period', () => {
    const column = fanColumn(fanLevel({ period: 4, duty: 0.25 }));
    expect(fanOn(column, 0.5)).toBe(true);
    expect(fanOn(column, 1.5)).toBe(false);
    expect(fanOn(column, 4.5)).toBe(true);
    expect(fanForce(column, [0, 1, 0], [0, 0, 0], 0.5, 2)).toEqual([0, 0, 0]);
    expect(fanOn(fanColumn(fanLevel({})), 123)).toBe(true);
  });
});

describe('bounce pad rules (bouncePad.ts)', () => {
  const pad = padSurface(
    level([{ type: 'bouncePad', position: [0, -0.2, 0], launchSpeed: 4 }]).elements[0] as Parameters<
      typeof padSurface
    >[0],
  );

  it('fills its defaults: a 2 × 0.4 × 2 m pad, top face at y = 0', () => {
    expect(pad).toMatchObject({ minX: -1, maxX: 1, top: 0, launchSpeed: 4, maxSpeed: 14 });
  });

  it('launches at e·v_in + (1 + e)·V, capped; V = 0 is a plain floor', () => {
    expect(padLaunchSpeed(0.9, 5, pad)).toBeCloseTo(0.9 * 5 + 1.9 * 4, 9);
    expect(padLaunchSpeed(0.2, 5, pad)).toBeCloseTo(0.2 * 5 + 1.2 * 4, 9);
    expect(padLaunchSpeed(0.9, 50, pad)).toBe(14);
    expect(padLaunchSpeed(0.9, 5, { ...pad, launchSpeed: 0 })).toBeCloseTo(4.5, 9);
  });

  it('is struck by a ball over it that reaches the plate within the step, not by one rising, beside or far above it', () => {
    expect(padStruck([pad], [0, 0.5, 0], [0, 0, 0], 0.5, TICK_SECONDS)).toBe(0);
    expect(padStruck([pad], [0, 0.54, 0], [0, -6, 0], 0.5, TICK_SECONDS)).toBe(0);
    expect(padStruck([pad], [0, 0.6, 0], [0, -6, 0], 0.5, TICK_SECONDS)).toBe(-1);
    expect(padStruck([pad], [0, 0.5, 0], [0, 1, 0], 0.5, TICK_SECONDS)).toBe(-1);
    expect(padStruck([pad], [1.2, 0.5, 0], [0, 0, 0], 0.5, TICK_SECONDS)).toBe(-1);
  });
});
