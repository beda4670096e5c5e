import { TICK_RATE } from '../../core/constants';

/**
 * The pools' watchdog beyond non-finite values (issue 21): a pool is rebuilt (LevelWater.rebuild,
 * that pool only, the bodies keeping their state) when its density error keeps growing, or when
 * particles keep leaving a domain that should hold them. Pure: each tick's largest density and the
 * solver's count of particle-steps caught outside come in, a reason goes out when it trips.
 */

/** Twice the rest density at once: no weakly compressible water gets there (c = 10·√(2gH) keeps it within ~1%). */
export const WATCHDOG_HARD_DENSITY_ERROR = 1;

/**
 * Above half again the rest density, and still rising after half a second: a splash or a
 * geyser's nozzle compresses the water for a few ticks (the game's pools peak at 10–20%), a blow-up
 * keeps compressing it.
 */
export const WATCHDOG_DENSITY_ERROR = 0.5;
export const WATCHDOG_GROWING_TICKS = 60;

/**
 * Particle-steps caught outside the walls within WATCHDOG_ESCAPE_WINDOW ticks, per particle of the
 * pool: the integrator's safety net puts a particle back, which a sound boundary never needs; a few
 * in a violent splash are forgiven, 1% of the pool each second is a boundary that has failed.
 */
export const WATCHDOG_ESCAPED_FRACTION = 0.01;
export const WATCHDOG_ESCAPE_WINDOW = 120;

export interface WatchdogSample {
  /** The largest density of the tick's last step (kg/m³). */
  maxDensity: number;
  /** Particle-steps caught outside the domain since the pool started (the solver's running count). */
  escaped: number;
}

export class PoolWatchdog {
  /** Consecutive ticks above WATCHDOG_DENSITY_ERROR, and the error when that spell began. */
  private spell = 0;
  private spellStart = 0;
  /** escaped at each of the last WATCHDOG_ESCAPE_WINDOW ticks (a ring). */
  private readonly escapes: number[] = [];
  /** The largest density error met (for tools and tests). */
  peakDensityError = 0;

  constructor(
    private readonly restDensity: number,
    private readonly particles: number,
  ) {}

  /** One tick; returns why the pool must be rebuilt, or null. */
  update(sample: WatchdogSample): string | null {
    const error = sample.maxDensity / this.restDensity - 1;
    this.peakDensityError = Math.max(this.peakDensityError, error);
    if (!(error < WATCHDOG_HARD_DENSITY_ERROR))
      return `its density reached ${(error * 100).toFixed(0)}% over the rest density`;
    if (error > WATCHDOG_DENSITY_ERROR) {
      if (this.spell === 0) this.spellStart = error;
      this.spell++;
      if (this.spell >= WATCHDOG_GROWING_TICKS && error > this.spellStart)
        return `its density error kept growing for ${this.spell} ticks, to ${(error * 100).toFixed(0)}%`;
    } else this.spell = 0;
    this.escapes.push(sample.escaped);
    if (this.escapes.length > WATCHDOG_ESCAPE_WINDOW) this.escapes.shift();
    const recent = sample.escaped - this.escapes[0];
    if (recent > Math.max(10, WATCHDOG_ESCAPED_FRACTION * this.particles))
      return `${recent} particle-steps left its walls within ${(WATCHDOG_ESCAPE_WINDOW / TICK_RATE).toFixed(0)} s`;
    return null;
  }
}
