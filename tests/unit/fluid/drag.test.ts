import { describe, expect, it } from 'vitest';
import { dragAt, TEST_CHANNEL } from '../../../tools/bench/dragExperiment';

describe('drag (CPU reference)', () => {
  it('a sphere dragged at constant speed through still water feels a drag that grows with speed', () => {
    const slow = dragAt(0.5, TEST_CHANNEL);
    const fast = dragAt(1, TEST_CHANNEL);
    console.log(
      `drag: ${slow.force.toFixed(3)} N at 0.5 m/s (C_d ${slow.cd.toFixed(2)}), ${fast.force.toFixed(3)} N at 1 m/s (C_d ${fast.cd.toFixed(2)})`,
    );
    expect(slow.force).toBeGreaterThan(0);
    // It must grow clearly. How fast depends on the effective Reynolds number, which Monaghan's
    // viscosity sets at this coarse size (ν ≈ α·c·h/10 ≈ 5e-3 m²/s: Re ≈ 10–30, between Stokes'
    // F ∝ v and form drag's F ∝ v²); measured ×1.47 for ×2 speed. C_d is reported by npm run bench:drag.
    expect(fast.force).toBeGreaterThan(1.2 * slow.force);
  });
});
