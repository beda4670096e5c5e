import { describe, expect, it } from 'vitest';
import {
  boxAround,
  insideBox,
  insideFootprint,
  sphereOverlapsBox,
  strictlyInsideBox,
} from '../../../src/core/box';
import { NEUTRAL_INPUT } from '../../../src/core/input';
import { hashString, mulberry32, SeededRandom, xorshift32 } from '../../../src/core/random';

describe('core boxes', () => {
  const box = boxAround([1, 2, 3], [2, 4, 6]);

  it('boxAround turns a centre and full size into corners', () => {
    expect(box).toEqual({ min: [0, 0, 0], max: [2, 4, 6] });
  });

  it('insideBox counts a point on a face as inside; strictlyInsideBox does not', () => {
    for (const p of [
      [0, 2, 3],
      [2, 4, 6],
      [1, 0, 3],
    ]) {
      expect(insideBox(p, box), `${p}`).toBe(true);
      expect(strictlyInsideBox(p, box), `${p}`).toBe(false);
    }
    expect(strictlyInsideBox([1, 2, 3], box)).toBe(true);
    expect(insideBox([2.001, 2, 3], box)).toBe(false);
  });

  it('insideFootprint ignores the height and keeps faces inside', () => {
    expect(insideFootprint([2, 100, 0], box)).toBe(true);
    expect(insideFootprint([2.001, 2, 3], box)).toBe(false);
  });

  it('sphereOverlapsBox counts touching', () => {
    expect(sphereOverlapsBox([3, 2, 3], 1, box)).toBe(true);
    expect(sphereOverlapsBox([3.001, 2, 3], 1, box)).toBe(false);
  });
});

describe('core random', () => {
  // The first draws of the streams the game, the nature and the fluid's jittered lattices were
  // recorded with: they must never change.
  it('mulberry32 and SeededRandom draw the same numbers as before', () => {
    const r = mulberry32(42);
    expect([r(), r(), r()]).toEqual([0.6011037519201636, 0.44829055899754167, 0.8524657934904099]);
    const s = new SeededRandom(42);
    expect([s.next(), s.next(), s.next()]).toEqual([
      0.6011037519201636, 0.44829055899754167, 0.8524657934904099,
    ]);
  });

  it('xorshift32 draws the same numbers as before (the fluid scene seed)', () => {
    const r = xorshift32(0x9e3779b9);
    expect([r(), r(), r()]).toEqual([0.31659353361465037, 0.8757069851271808, 0.4833001629449427]);
  });

  it('hashString is FNV-1a', () => {
    expect(hashString('')).toBe(0x811c9dc5);
  });
});

describe('core input', () => {
  it('the neutral frame is frozen', () => {
    expect(Object.isFrozen(NEUTRAL_INPUT)).toBe(true);
    expect({ ...NEUTRAL_INPUT, moveY: 1 }.moveY).toBe(1);
  });
});
