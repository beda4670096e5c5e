import { TICK_RATE } from '../../core/constants';
import { ESCAPE_RECOUNT_SECONDS } from '../../fluid/cpuSolver';

/**
 * The pools' watchdog beyond non-finite values (issue 21): a pool is rebuilt (LevelWater.rebuild,
 * that pool only, the bodies keeping their state) when its density error keeps growing, or when
 * particles keep leaving a domain that should hold them. Pure: each tick's largest density and the
 * solver's count of particles caught outside come in, a reason goes out when it trips.
 */

/** Four times the rest density at once: no weakly compressible water gets there (c = 10·√(2gH)). */
export const WATCHDOG_HARD_DENSITY_ERROR = 3;

/**
 * Above twice the rest density, and still rising after half a second. A geyser's nozzle holds its
 * particles at up to +50% while it pushes (ballInPool's geyser pool peaked at 0.496), a splash for a
 * few ticks; a blow-up keeps compressing.
 */
export const WATCHDOG_DENSITY_ERROR = 1;
export const WATCHDOG_GROWING_TICKS = 60;

/**
 * Particles caught outside the walls within WATCHDOG_ESCAPE_WINDOW ticks (the solvers count each one
 * at most once per ESCAPE_RECOUNT_SECONDS, the window's length), per particle of the pool: the
 * integrator's safety net puts a particle back. A twentieth of the pool within the window, and at
 * least 20, is a boundary that has failed or water that has blown up. Counted so, no pool of the
 * geyser and ditch tests, nor of levels 6, 7 and 9's SPH routes, got to 0.5%. One particle a body
 * pins against the net is one, however long it stays there: counted per particle-step (as this
 * used to, against a fifth of the pool) it was 360 a second, and tripped any pool under 1,800.
 */
export const WATCHDOG_ESCAPED_FRACTION = 0.05;
const WATCHDOG_MIN_ESCAPES = 20;
export const WATCHDOG_ESCAPE_WINDOW = ESCAPE_RECOUNT_SECONDS * TICK_RATE;

export interface WatchdogSample {
  /** The largest density of the tick's last step (kg/m³). */
  maxDensity: number;
  /** Particles caught outside the domain since the pool started (the solver's `escapedParticles`). */
  escapedParticles: number;
}

export class PoolWatchdog {
  /** Consecutive ticks above WATCHDOG_DENSITY_ERROR, and the error when that spell began. */
  private spell = 0;
  private spellStart = 0;
  /** escapedParticles at each of the last WATCHDOG_ESCAPE_WINDOW ticks (a ring). */
  private readonly escapes: number[] = [];
  /** The largest density error met (for tools and tests). */
  peakDensityError = 0;
  /** The most particles caught outside within a window, as a fraction of the pool (for tools and tests). */
  peakEscapedFraction = 0;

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
    this.escapes.push(sample.escapedParticles);
    if (this.escapes.length > WATCHDOG_ESCAPE_WINDOW) this.escapes.shift();
    const recent = sample.escapedParticles - this.escapes[0];
    this.peakEscapedFraction = Math.max(this.peakEscapedFraction, recent / this.particles);
    if (recent > Math.max(WATCHDOG_MIN_ESCAPES, WATCHDOG_ESCAPED_FRACTION * this.particles))
      return `${recent} particles left its walls within ${(WATCHDOG_ESCAPE_WINDOW / TICK_RATE).toFixed(0)} s`;
    return null;
  }
}
