/**
 * Fixed-tick accumulator (as MarbleBlast's web port does it): wall time is
 * banked, whole ticks are run from the bank, and the bank is capped so a
 * stalled tab or a slow frame never makes the game "catch up" for seconds.
 * Rendering is separate: `alpha` tells it how far into the next tick we are.
 */
export interface FixedStepOptions {
  tickRate: number;
  /** Largest backlog kept, in seconds; the rest is dropped. */
  maxBacklogSeconds?: number;
}

export class FixedStepLoop {
  readonly tickSeconds: number;
  private readonly maxBacklog: number;
  private bankedSeconds = 0;

  constructor(options: FixedStepOptions) {
    this.tickSeconds = 1 / options.tickRate;
    this.maxBacklog = options.maxBacklogSeconds ?? 0.25;
  }

  /**
   * Banks `deltaSeconds` of wall time and calls `tick` once per whole tick it
   * covers. Returns the fraction of a tick left over, for interpolation.
   */
  advance(deltaSeconds: number, tick: () => void): number {
    if (!(deltaSeconds > 0)) return this.alpha;
    this.bankedSeconds = Math.min(this.bankedSeconds + deltaSeconds, this.maxBacklog);
    while (this.bankedSeconds >= this.tickSeconds) {
      this.bankedSeconds -= this.tickSeconds;
      tick();
    }
    return this.alpha;
  }

  /** Forget banked time, e.g. after a pause, so resuming does not lurch. */
  reset(): void {
    this.bankedSeconds = 0;
  }

  get alpha(): number {
    return this.bankedSeconds / this.tickSeconds;
  }
}
