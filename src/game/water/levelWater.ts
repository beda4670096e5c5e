import { FluidUnstableError } from '../../fluid/cpuSolver';
import { loadFluidKernels } from '../../fluid/wasm/wasmKernels';
import { elementsOfType, type LevelData } from '../levels/levelSchema';
import type { GameEvent } from '../rules/events';
import { TICK_RATE } from '../../core/constants';
import type { WaterQuality } from '../../core/quality';
import type { Vec3 } from '../../core/vec';
import type { CoupledShape } from './addedMass';
import { WaterCoupling, type ArrivedForce, type CoupledForce, type CouplingOptions } from './coupling';
import {
  CpuFluidPool,
  FluidPoolError,
  NO_FORCE,
  type CoupledBodyState,
  type FluidPool,
  type PoolInfo,
} from './fluidPool';
import { AutoQualityProbe, type AutoChoice } from './autoQuality';
import { planWaterBudget } from './particleBudget';
import { poolScenes, type PoolScene, type WaterResolution } from './poolScene';

const reasonOf = (error: unknown): string => (error instanceof Error ? error.message : String(error));

/**
 * How pools run: 'cpu' is the SPH reference solver in this thread (Node tests, tools); a function
 * builds each pool itself (the page: GpuFluidPool on Babylon's device); 'analytic' is the
 * labelled fallback where no fluid runs (Archimedes on the submerged cap, a drag, the geysers'
 * column push).
 */
export type WaterMode = 'analytic' | 'cpu' | PoolFactory;
export type PoolFactory = (pool: PoolScene) => Promise<FluidPool>;

// The WASM kernels compiled first (asynchronously: a page's main thread may not compile them
// synchronously); where they do not load, the pool runs the TypeScript kernels.
export const cpuPools: PoolFactory = (pool) => loadFluidKernels().then(() => new CpuFluidPool(pool));

/** A GPU that keeps falling behind is reported at most this often (ticks). */
const SLOW_REPORT_TICKS = 10 * TICK_RATE;

export interface LevelWaterOptions {
  level: LevelData;
  /** Default 'analytic'. */
  water?: WaterMode;
  /** 'auto': medium's spacing, timed at the start and rebuilt at the finest that fits (autoQuality.ts). */
  waterQuality?: WaterQuality;
  /** Particles per pool at most (the CPU worker's budget); default: the quality's spacing alone. */
  waterBudget?: number;
  /**
   * What builds a pool when `water`'s factory rejects: the app passes its CPU worker. Rebuilds
   * default to a CPU pool here; a pool that fails to start with none given makes the water analytic.
   */
  fallbackWater?: PoolFactory;
  /** How the pools' lagged forces are made implicit (coupling.ts); default: all of it. */
  coupling?: CouplingOptions;
  /** The coupled bodies' shapes: the ball (body 0), then the floaters (floatingBodies order). */
  shapes: readonly CoupledShape[];
  /** Where the water's events go (the budget's verdict, slow-downs, resets, failed builds), as they happen. */
  emit: (event: GameEvent) => void;
}

/** What one tick of the water hands the game. */
export interface WaterTick {
  /** Per coupled body (the ball, then the floaters): what Havok applies this tick. */
  forces: CoupledForce[];
  /** Floaters (body indices ≥ 1) that a relaxing pool asks to be damped with it (PoolRelaxation). */
  relaxingResidents: number[];
}

/**
 * A level's pools and their coupling to Havok's bodies (docs/water-coupling.md): builds the pools,
 * steps them once a tick with the bodies' states, combines their lagged forces into what each body
 * gets, and rebuilds a pool that goes unstable or fails, falling back to the CPU, or to no water
 * with the reason shown (events and `info()`), while the level goes on.
 */
export class LevelWater {
  /** Why pool k has no water (its rebuild and the fallback's both failed), for the overlay. */
  private readonly failures = new Map<number, string>();
  /** Pools being rebuilt after going unstable: they sit out until ready. */
  private readonly rebuilding = new Set<number>();
  /** Per pool: whether it was behind last tick (to report each slow-down once). */
  private readonly behind: boolean[] = [];
  private readonly coupling: WaterCoupling;
  private readonly fallbackPool: PoolFactory;
  private lastSlowReport = -Infinity;
  private disposed = false;
  /** Wall milliseconds the pools took in the last tick (on the GPU: recording and submitting only). */
  msPerTick = 0;
  /** Counts every replacement of a pool (a rebuild, `auto`'s choice): a view bound to their buffers rebinds. */
  generation = 0;
  /** The pools' resolution now (under `auto`, medium's spacing until the probe chooses). */
  private resolution: WaterResolution;
  private readonly autoProbe: AutoQualityProbe | null;
  /** `auto` quality's choice and why, once made (state().water, the F3 overlay). */
  autoChoice: AutoChoice | null = null;

  /**
   * Builds the level's pools. Water over the quality's particle budget is scaled down or refused
   * (planWaterBudget; a `waterBudget` event says which). A pool whose solver fails to start runs
   * on `fallbackWater` where one is given; where that fails too, or the budget refused the water,
   * the whole level's water is the analytic fallback. Each failure is a `waterFailed` event.
   */
  static async create(opts: LevelWaterOptions): Promise<LevelWater> {
    const mode = opts.water ?? 'analytic';
    const makePool = mode === 'cpu' ? cpuPools : mode === 'analytic' ? null : mode;
    const analytic = () => new LevelWater(opts, [], [], cpuPools, 1);
    if (!makePool) return analytic();
    // `auto` starts at medium's spacing, so medium's budget holds until it chooses (probeQuality).
    const resolution = initialResolution(opts.waterQuality);
    const quality = typeof resolution === 'string' ? resolution : 'medium';
    const asked = poolScenes(opts.level, resolution, undefined, opts.waterBudget);
    const plan = planWaterBudget(asked, quality);
    if (plan.verdict !== 'fits')
      opts.emit({ type: 'waterBudget', tick: 0, verdict: plan.verdict, message: plan.message ?? '' });
    if (plan.verdict === 'refused') return analytic();
    const scenes =
      plan.spacingScale === 1
        ? asked
        : poolScenes(opts.level, resolution, undefined, opts.waterBudget, plan.spacingScale);
    const pools: FluidPool[] = [];
    for (const scene of scenes) {
      const fail = (error: unknown, fallback: 'cpu' | 'analytic') =>
        opts.emit({ type: 'waterFailed', tick: 0, pool: scene.id, reason: reasonOf(error), fallback });
      try {
        pools.push(
          await makePool(scene).catch((error: unknown) => {
            if (!opts.fallbackWater) throw error;
            fail(error, 'cpu');
            return opts.fallbackWater(scene);
          }),
        );
      } catch (error) {
        for (const pool of pools) pool.dispose();
        fail(error, 'analytic');
        return analytic();
      }
    }
    return new LevelWater(opts, scenes, pools, makePool, plan.spacingScale);
  }

  private constructor(
    private readonly opts: LevelWaterOptions,
    /** Each pool's scene as the level built it (none when the water is analytic). */
    readonly scenes: readonly PoolScene[],
    private readonly pools: FluidPool[],
    private makePool: PoolFactory,
    /** The particle budget's scale on every pool's spacing (planWaterBudget; `auto` re-plans it). */
    private spacingScale: number,
  ) {
    this.fallbackPool = opts.fallbackWater ?? cpuPools;
    this.resolution = initialResolution(opts.waterQuality);
    this.autoProbe = opts.waterQuality === 'auto' && pools.length > 0 ? new AutoQualityProbe(1) : null;
    this.coupling = new WaterCoupling(
      opts.shapes,
      scenes.map((p) => p.water),
      opts.coupling,
    );
  }

  /** Whether a fluid solver runs the pools (not the analytic fallback). */
  get fluid(): boolean {
    return this.pools.length > 0;
  }

  /** The pools' fluid (empty under the analytic fallback): for tests, tools and the debug overlay. */
  get fluidPools(): readonly FluidPool[] {
    return this.pools;
  }

  /** Resolves once every pool's force for the next tick has arrived (test mode awaits it; play never waits). */
  async awaitForces(): Promise<void> {
    await Promise.all(this.pools.map((p) => p.awaitForces()));
  }

  /**
   * Every pool advances one tick (`tick`: the tick being run) with the bodies where Havok will move
   * them (body 0 the ball, then the floaters, then the moved solids; `masses` for the first two
   * kinds, which feel the water); returns each feeling body's force from COUPLING_LAG_TICKS ago,
   * combined over the pools. A pool that goes unstable is rebuilt at rest.
   */
  tick(states: readonly CoupledBodyState[], masses: readonly number[], tick: number): WaterTick {
    const started = performance.now();
    this.coupling.startTick(states);
    const dynamics = masses.map((m, b) => this.coupling.dynamics(b, m));
    const arrived = masses.map(() => [] as ArrivedForce[]);
    this.pools.forEach((pool, k) => {
      if (!this.rebuilding.has(k)) {
        try {
          pool.tick(states, dynamics);
        } catch (error) {
          if (!(error instanceof FluidUnstableError || error instanceof FluidPoolError)) throw error;
          this.rebuild(k, error, tick, states);
        }
      }
      // A pool sitting out (rebuilding) adds nothing; its place keeps the pools' order.
      const sittingOut = this.rebuilding.has(k);
      arrived.forEach((list, b) => list.push(sittingOut ? NO_FORCE : pool.bodyForce(b)));
      if (sittingOut || pool.behind === this.behind[k]) return;
      this.behind[k] = pool.behind;
      if (pool.behind && tick - this.lastSlowReport >= SLOW_REPORT_TICKS) {
        this.lastSlowReport = tick;
        this.opts.emit({ type: 'waterSlowed', tick, pool: pool.id });
      }
    });
    const relaxingResidents = [...new Set(this.pools.flatMap((p) => p.relaxingResidents))];
    const forces = arrived.map((list, b) => this.coupling.forBody(b, list));
    this.msPerTick = performance.now() - started;
    this.probeQuality(states, tick);
    return { forces, relaxingResidents };
  }

  /**
   * `auto` quality: the pools' summed cost of this tick goes to the probe (null while any pool has
   * none measured or is being rebuilt); once it chooses a spacing far enough from medium's, every
   * pool is rebuilt at it around the bodies, the old ones running until the new are ready.
   */
  private probeQuality(states: readonly CoupledBodyState[], tick: number): void {
    if (!this.autoProbe || this.autoChoice) return;
    let ms: number | null = this.rebuilding.size > 0 ? null : 0;
    for (const pool of this.pools) ms = ms === null || pool.fluidMs === null ? null : ms + pool.fluidMs;
    const choice = this.autoProbe.record(ms);
    if (!choice) return;
    this.autoChoice = choice;
    this.opts.emit({
      type: 'waterQualityChosen',
      tick,
      spacingScale: choice.spacingScale,
      reason: choice.reason,
    });
    if (!AutoQualityProbe.worthRebuilding(choice)) return;
    // Finer than medium, all pools together stay within high quality's particle budget.
    const resolution = { spacingScale: choice.spacingScale };
    const { level, waterBudget } = this.opts;
    const plan = planWaterBudget(poolScenes(level, resolution, undefined, waterBudget), 'high');
    if (plan.verdict === 'refused') return;
    this.resolution = resolution;
    this.spacingScale = plan.spacingScale;
    void this.rebuildAll(
      this.makePool,
      states.map((s) => s.position),
      false,
    ).catch((error: unknown) => {
      // The pools at medium's spacing keep running.
      const why = error instanceof Error ? error.message : String(error);
      this.autoChoice = {
        ...choice,
        spacingScale: 1,
        reason: `${choice.reason}; the rebuild failed (${why}), medium kept`,
      };
    });
  }

  /** Whether the ball touches water this tick (paper dissolves); undefined under the analytic water. */
  get ballTouching(): boolean | undefined {
    return this.pools.length > 0 ? this.pools.some((p) => p.ballContacts > 0) : undefined;
  }

  /** A teleport (respawn) breaks every body's history: the coupling starts again. */
  resetCoupling(): void {
    this.coupling.reset();
  }

  /** Replaces pool k by a new one at rest, seeded around the bodies where they are now. */
  private rebuild(
    k: number,
    cause: FluidUnstableError | FluidPoolError,
    tick: number,
    states: readonly CoupledBodyState[],
  ): void {
    const old = this.pools[k];
    this.rebuilding.add(k);
    this.opts.emit({
      type: 'waterReset',
      tick,
      pool: old.id,
      ...(cause instanceof FluidPoolError
        ? { reason: cause.message }
        : { nonFiniteValues: cause.nonFiniteValues }),
    });
    const kept: number[] = [];
    kept[k] = old.info().particles; // the water it had, standing over what sank in it since
    old.dispose();
    const scene = this.scenesAround(
      states.map((s) => s.position),
      kept,
    )[k];
    const failed = (error: unknown, fallback: 'cpu' | 'none'): void => {
      const reason = reasonOf(error);
      this.opts.emit({ type: 'waterFailed', tick, pool: old.id, reason, fallback });
      if (fallback === 'none') this.failures.set(k, reason);
    };
    // Each step's failure is reported; a pool that nothing can rebuild sits out (no water force)
    // while the level goes on.
    void this.makePool(scene)
      .catch((error: unknown) => {
        failed(error, 'cpu');
        return this.fallbackPool(scene);
      })
      .then(
        (pool) => {
          if (this.disposed) return pool.dispose();
          this.pools[k] = pool;
          this.generation++;
          this.rebuilding.delete(k);
          this.failures.delete(k);
        },
        (error: unknown) => failed(error, 'none'),
      );
  }

  /**
   * Rebuilds every pool with `makePool` (a new GPU device after Babylon restored a lost one),
   * re-seeded at rest around the bodies at `positions`, each holding the water it had (at its
   * spacing; `auto`'s new spacing seeds the boxes). Resolves when all are running again.
   */
  async rebuildAll(makePool: PoolFactory, positions: readonly Vec3[], sameSpacing = true): Promise<void> {
    // Analytic water (or none) has no pools to rebuild, even on a device that could run them now.
    if (this.scenes.length === 0) return;
    this.makePool = makePool;
    const kept = sameSpacing ? this.pools.map((p) => p.info().particles) : [];
    const fresh = await Promise.all(this.scenesAround(positions, kept).map((scene) => makePool(scene)));
    if (this.disposed) {
      for (const pool of fresh) pool.dispose();
      return;
    }
    for (const pool of this.pools) pool.dispose();
    fresh.forEach((pool, k) => (this.pools[k] = pool));
    this.generation++;
    this.rebuilding.clear();
    this.failures.clear();
  }

  /**
   * Every pool's scene with its water seeded around bodies at `positions` (the pools' body order),
   * pool k with at least keepParticles[k] particles where given (poolScenes).
   */
  private scenesAround(positions: readonly Vec3[], keepParticles: readonly number[] = []): PoolScene[] {
    const { level, waterBudget } = this.opts;
    return poolScenes(level, this.resolution, positions, waterBudget, this.spacingScale, keepParticles);
  }

  /** One entry per water element: which solver runs it, its particles and fluid time. */
  info(): PoolInfo[] {
    if (this.pools.length > 0)
      return this.pools.map((p, k) => {
        const failure = this.failures.get(k);
        const info = this.autoChoice ? { ...p.info(), auto: this.autoInfo(this.autoChoice) } : p.info();
        return failure === undefined ? info : { ...info, particles: 0, failure };
      });
    return elementsOfType(this.opts.level, 'water').map((w, i) => ({
      id: w.id ?? `water-${i}`,
      solver: 'analytic',
      particles: 0,
      simulatedSeconds: 0,
      subSteps: 0,
      heldTicks: 0,
    }));
  }

  private autoInfo(choice: AutoChoice): NonNullable<PoolInfo['auto']> {
    return { spacingScale: choice.spacingScale, measuredMs: choice.measuredMs, reason: choice.reason };
  }

  dispose(): void {
    this.disposed = true;
    for (const pool of this.pools) pool.dispose();
  }
}

/** `auto` starts at medium's spacing (scale 1); a preset is its own. */
function initialResolution(quality: WaterQuality | undefined): WaterResolution {
  return quality === 'auto' ? { spacingScale: 1 } : (quality ?? 'medium');
}
