/**
 * Wall time between the page's frames, handed to the states as `frame(dt)`. A frame after a long
 * gap (a stall, or a tab in the background, where the browser stops animation frames) counts at
 * most `maxStepSeconds`; `resume()`, called when the tab is shown again, forgets the gap
 * altogether, so the game goes on from where it stood instead of catching up on it.
 */
export class FrameClock {
  private lastMs: number;

  constructor(
    nowMs: number,
    private readonly maxStepSeconds = 0.25,
  ) {
    this.lastMs = nowMs;
  }

  /** Seconds since the last frame (or the last resume), at most maxStepSeconds, never negative. */
  next(nowMs: number): number {
    const seconds = (nowMs - this.lastMs) / 1000;
    this.lastMs = nowMs;
    return Math.min(Math.max(seconds, 0), this.maxStepSeconds);
  }

  /** The time away does not count: the next frame's step starts now. */
  resume(nowMs: number): void {
    this.lastMs = nowMs;
  }
}
