import { describe, expect, it } from 'vitest';
import { FixedStepLoop } from '../../../src/app/fixedStepLoop';

describe('FixedStepLoop', () => {
  it('runs one tick per 1/tickRate of banked time and reports the leftover fraction', () => {
    const loop = new FixedStepLoop({ tickRate: 120 });
    let ticks = 0;
    const alpha = loop.advance(0.03, () => ticks++); // 3.6 ticks of time
    expect(ticks).toBe(3);
    expect(alpha).toBeCloseTo(0.6, 6);
  });

  it('keeps fractions between frames: 60 Hz frames give exactly 2 ticks each on average', () => {
    const loop = new FixedStepLoop({ tickRate: 120 });
    let ticks = 0;
    for (let i = 0; i < 600; i++) loop.advance(1 / 60, () => ticks++);
    expect(Math.abs(ticks - 1200)).toBeLessThanOrEqual(1);
  });

  it('caps the backlog: a 5 s stall runs at most maxBacklogSeconds of ticks', () => {
    const loop = new FixedStepLoop({ tickRate: 120, maxBacklogSeconds: 0.25 });
    let ticks = 0;
    loop.advance(5, () => ticks++);
    expect(ticks).toBe(30);
  });

  it('ignores zero, negative and NaN deltas, and reset() drops the bank', () => {
    const loop = new FixedStepLoop({ tickRate: 100 });
    let ticks = 0;
    for (const dt of [0, -1, Number.NaN]) loop.advance(dt, () => ticks++);
    expect(ticks).toBe(0);
    loop.advance(0.005, () => ticks++);
    expect(loop.alpha).toBeCloseTo(0.5);
    loop.reset();
    expect(loop.alpha).toBe(0);
  });
});
