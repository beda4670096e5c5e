import { describe, expect, it } from 'vitest';
import { FixedStepLoop } from '../../../src/app/fixedStepLoop';
import { FrameClock } from '../../../src/app/frameClock';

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

describe('a tab hidden for a minute, then shown again', () => {
  const FRAME_MS = 1000 / 60;
  /** 60 Hz frames through the clock and the loop, then one frame a minute later; the ticks of each frame. */
  function ticksPerFrame(resumeOnShow: boolean): { beforeGap: number[]; gap: number; after: number[] } {
    const clock = new FrameClock(0);
    const loop = new FixedStepLoop({ tickRate: 120, maxBacklogSeconds: 0.25 });
    let now = 0;
    const frame = () => {
      let ticks = 0;
      loop.advance(clock.next(now), () => ticks++);
      // A tick is the only step the simulation takes: what is left is less than one of them.
      expect(loop.alpha).toBeGreaterThanOrEqual(0);
      expect(loop.alpha).toBeLessThan(1);
      return ticks;
    };
    const frames = (n: number) =>
      Array.from({ length: n }, () => {
        now += FRAME_MS;
        return frame();
      });
    const beforeGap = frames(30);
    now += 60_000;
    if (resumeOnShow) clock.resume(now - FRAME_MS);
    const gap = frame();
    return { beforeGap, gap, after: frames(30) };
  }

  it('without resume, the frame after the gap runs at most the capped backlog (0.25 s = 30 ticks), then 2 a frame again', () => {
    const { beforeGap, gap, after } = ticksPerFrame(false);
    expect(beforeGap.reduce((a, b) => a + b)).toBeCloseTo(60, -1);
    expect(gap).toBeLessThanOrEqual(30);
    expect(gap).toBeGreaterThan(0);
    // No backlog carried on: the next frames are ordinary ones.
    expect(Math.max(...after)).toBeLessThanOrEqual(3);
  });

  it('with resume on showing the tab (GameApp), the frame after the gap is an ordinary frame: 1 to 3 ticks', () => {
    const { gap, after } = ticksPerFrame(true);
    expect(gap).toBeGreaterThanOrEqual(1);
    expect(gap).toBeLessThanOrEqual(3);
    expect(Math.max(...after)).toBeLessThanOrEqual(3);
  });

  it('the loop alone, given the whole 60 s gap, runs 30 ticks and keeps less than a tick', () => {
    const loop = new FixedStepLoop({ tickRate: 120, maxBacklogSeconds: 0.25 });
    let ticks = 0;
    loop.advance(60, () => ticks++);
    expect(ticks).toBe(30);
    expect(loop.alpha).toBeLessThan(1);
  });

  it('the frame clock caps a step at 0.25 s, never goes negative, and forgets the gap on resume', () => {
    const clock = new FrameClock(1_000);
    expect(clock.next(61_000)).toBe(0.25);
    expect(clock.next(60_000)).toBe(0); // a clock that went back
    clock.resume(120_000);
    expect(clock.next(120_016)).toBeCloseTo(0.016, 9);
  });
});
