import { describe, expect, it } from 'vitest';
import { runSceneOnCpu } from '../../../src/fluid/run';
import { loadScene } from './helpers';

describe('stability', () => {
  it('a dam break runs 3 s of simulated time with no non-finite value and no escaped particle', () => {
    // The shipped scene at a coarser spacing (0.04 m instead of 0.025 m) to keep the suite fast.
    const result = runSceneOnCpu(loadScene('dam-break', { spacing: 0.04, recordEvery: 0.1 }));
    expect(result.simulatedSeconds).toBeCloseTo(3, 6);
    expect(result.error).toBeUndefined();
    expect(result.nonFinite).toBe(0);
    expect(result.escaped).toBe(0);
    // The column did collapse: the front reached the far wall (1.6 m) region.
    expect(Math.max(...result.series.frontX)).toBeGreaterThan(1.4);
  });
});
