import { describe, expect, it } from 'vitest';
import { buildScene, parseScene } from '../../../src/fluid/scene';

/** A 2 × 1 × 1 m tank of water at d = 0.1, a 0.6 m block on its floor, fillTo as given. */
function tank(fillTo?: number) {
  return buildScene(
    parseScene({
      domain: { min: [0, 0, 0], max: [2, 2, 1] },
      spacing: 0.1,
      fluid: [{ min: [0, 0, 0], max: [2, 1, 1] }],
      obstacles: [{ min: [0.7, 0, 0.2], max: [1.3, 0.6, 0.8] }],
      ...(fillTo ? { fillTo } : {}),
      duration: 1,
      recordEvery: 1,
    }),
  );
}

function top(positions: Float32Array): number {
  let y = -Infinity;
  for (let i = 1; i < positions.length; i += 4) y = Math.max(y, positions[i]);
  return y;
}

describe('scene fillTo: the water it had, over what displaces it', () => {
  it('seeds exactly fillTo particles, the extra ones over the boxes’ top in the footprint, outside every solid', () => {
    const plain = tank();
    const n = plain.positions.length / 4;
    // The block takes its 6 × 6 × 6 cells out of the 20 × 10 × 10 (its surface is on the lattice's faces).
    expect(n).toBe(2000 - 216);
    const filled = tank(2000);
    expect(filled.positions.length / 4).toBe(2000);
    expect(top(plain.positions)).toBeCloseTo(0.95, 2);
    // 216 more over 200 columns: one whole layer (y = 1.05) and 16 of the next (1.15), spread
    // (the centres as seeded, then pressed hydrostatically by a fraction of a millimetre).
    expect(top(filled.positions)).toBeCloseTo(1.15, 2);
    const xs: number[] = [];
    for (let i = 0; i < 2000; i++) {
      const [x, y, z] = [0, 1, 2].map((a) => filled.positions[4 * i + a]);
      expect(x > 0.7 && x < 1.3 && z > 0.2 && z < 0.8 && y < 0.6, `particle ${i} in the block`).toBe(false);
      if (y > 1.1) xs.push(x);
    }
    expect(xs.length).toBe(16);
    expect(Math.max(...xs) - Math.min(...xs), 'the partial layer spread over the tank').toBeGreaterThan(1.2);
    // No more than the boxes hold when nothing displaces them; a count already met changes nothing.
    expect(tank(100).positions.length / 4).toBe(n);
  });
});
