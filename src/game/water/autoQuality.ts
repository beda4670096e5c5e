/**
 * `auto` water quality (issue 19): the pools start at medium's spacing, the fluid's cost per tick is
 * timed while they relax at the level's start (nobody is near them yet), and the finest spacing that
 * keeps the water within AUTO_BUDGET_MS a tick is chosen; the pools are then rebuilt at it. Pure: the
 * timings come in, a choice goes out, so a test can inject a fast or a slow machine.
 */

/** The water's share of a 120 Hz tick (8.3 ms): half, leaving the rest to Havok, rules and drawing. */
export const AUTO_BUDGET_MS = 4;

/**
 * At most 4× medium's particles (spacing × 4^(−1/3) = 0.63): beyond that the surface passes and
 * the GPU's memory for a level of several pools grow past what a mid-range card is sure to carry,
 * and the ball (0.5 m) is already 8 spacings across at the finest default spacing.
 */
export const AUTO_MAX_PARTICLE_FACTOR = 4;
export const AUTO_FINEST_SCALE = AUTO_MAX_PARTICLE_FACTOR ** (-1 / 3);

/** No coarser than 1.5× medium's spacing (0.3× its particles): coarser, the ball is under 4 spacings across and floats wrong. */
export const AUTO_COARSEST_SCALE = 1.5;

/** Ticks skipped first (shader compilation, the first read-backs), then ticks timed. */
export const AUTO_WARMUP_TICKS = 20;
export const AUTO_SAMPLE_TICKS = 60;

/** A change smaller than this (in spacing) is not worth rebuilding the pools for. */
export const AUTO_MIN_CHANGE = 0.08;

export interface AutoChoice {
  /** The median fluid cost per tick measured (ms), all pools together. */
  measuredMs: number;
  /** The spacing scale (× medium's spacing) it was measured at. */
  measuredScale: number;
  /** The spacing scale chosen. */
  spacingScale: number;
  /** Particles relative to medium's: scale⁻³. */
  particleFactor: number;
  /** Why, in words, for state().water and the F3 overlay. */
  reason: string;
}

/**
 * The spacing scale whose predicted cost meets the budget. A tick's cost goes as particles × sub-steps:
 * particles as s⁻³, and sub-steps as s⁻¹ (the CFL step is ∝ h, and the speed of sound depends on the
 * pool's depth only), so cost ∝ s⁻⁴ and s = s_measured · (ms / budget)^(1/4), then clamped.
 */
export function chooseSpacingScale(
  measuredMs: number,
  measuredScale = 1,
  budgetMs = AUTO_BUDGET_MS,
): AutoChoice {
  if (!(measuredMs >= 0) || !Number.isFinite(measuredMs))
    throw new Error(`chooseSpacingScale: measuredMs must be a finite time, got ${measuredMs}`);
  const ideal = (measuredScale * Math.max(measuredMs, 1e-3 * budgetMs) ** 0.25) / budgetMs ** 0.25;
  const spacingScale = Math.min(AUTO_COARSEST_SCALE, Math.max(AUTO_FINEST_SCALE, ideal));
  const fmt = (v: number) => v.toFixed(2);
  const measured = `the water took ${measuredMs.toFixed(1)} ms a tick at ${fmt(measuredScale)}× medium's spacing`;
  const reason =
    spacingScale === AUTO_FINEST_SCALE && ideal < spacingScale
      ? `${measured}; the budget allows finer, capped at ${AUTO_MAX_PARTICLE_FACTOR}× medium's particles`
      : spacingScale === AUTO_COARSEST_SCALE && ideal > spacingScale
        ? `${measured}; over the ${budgetMs} ms budget even at the coarsest spacing allowed (${fmt(AUTO_COARSEST_SCALE)}×)`
        : `${measured}; ${fmt(spacingScale)}× keeps it within ${budgetMs} ms`;
  return { measuredMs, measuredScale, spacingScale, particleFactor: spacingScale ** -3, reason };
}

/** Collects one cost per tick after the warm-up and decides once. */
export class AutoQualityProbe {
  private readonly samples: number[] = [];
  private ticks = 0;
  choice: AutoChoice | null = null;

  constructor(
    readonly measuredScale = 1,
    private readonly budgetMs = AUTO_BUDGET_MS,
  ) {}

  /** Feeds one tick's fluid cost (null: not measured yet); returns the choice on the tick it is made. */
  record(ms: number | null): AutoChoice | null {
    if (this.choice) return null;
    this.ticks++;
    if (this.ticks <= AUTO_WARMUP_TICKS || ms === null || !Number.isFinite(ms)) return null;
    this.samples.push(ms);
    if (this.samples.length < AUTO_SAMPLE_TICKS) return null;
    // The median: a garbage collection or a late read-back now and then is not the machine.
    const sorted = [...this.samples].sort((a, b) => a - b);
    this.choice = chooseSpacingScale(sorted[sorted.length >> 1], this.measuredScale, this.budgetMs);
    return this.choice;
  }

  /** Whether the choice differs enough from the measured spacing to rebuild the pools. */
  static worthRebuilding(choice: AutoChoice): boolean {
    return Math.abs(choice.spacingScale / choice.measuredScale - 1) > AUTO_MIN_CHANGE;
  }
}
