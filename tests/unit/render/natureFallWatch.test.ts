import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseLevel } from '../../../src/game/levels';
import { FallWatch } from '../../../src/render/nature/fallWatch';

// Level 1 starts on a box 8 m wide (x −4..4), 1 m thick (top y = 0), z −6..6; kill height −10.
const level = parseLevel(readFileSync('levels/level-1.json', 'utf8'), 'levels/level-1.json');

describe('FallWatch: when the ball has left the course', () => {
  it('rolling on the course, and over the edge by less than 1.5 m of drop, is not a fall', () => {
    const watch = new FallWatch(level);
    for (let x = 0; x <= 3.5; x += 0.5) watch.observe([x, 0.5, 0]);
    expect(watch.falling).toBe(false);
    // Off the edge (x = 5), dropping: still near the top it left.
    watch.observe([5, -0.5, 0]);
    expect(watch.falling).toBe(false);
    expect(watch.progress).toBe(0);
  });

  it('off the edge and 1.5 m under the top it left: falling; the fade reaches 1 at the kill height', () => {
    const watch = new FallWatch(level);
    watch.observe([3, 0.5, 0]);
    watch.observe([5.5, -1.6, 0]);
    expect(watch.falling).toBe(true);
    const first = watch.progress;
    watch.observe([6, -5.8, 0]);
    const middle = watch.progress;
    watch.observe([6.2, -10, 0]);
    expect(first).toBeLessThan(0.05);
    // From −1.6 to −10 is 8.4 m: at −5.8 m halfway.
    expect(middle).toBeCloseTo(0.5, 2);
    expect(watch.progress).toBe(1);
    watch.reset([0, 0.5, -3]);
    expect(watch.falling).toBe(false);
    expect(watch.progress).toBe(0);
  });

  it('a ball in the air off the course but above the top it left is not falling; one under the course is', () => {
    const watch = new FallWatch(level);
    watch.observe([0, 0.5, 5]);
    watch.observe([0, 2, 9]); // bouncing above the path (x −2..2, z 6..34)
    watch.observe([7, 1, 9]); // off every footprint, but above the top it left (y = 0)
    expect(watch.falling).toBe(false);
    watch.observe([0, -1.6, 3]); // under the start box's bottom (−1) by more than 0.5 m
    expect(watch.falling).toBe(true);
  });
});
