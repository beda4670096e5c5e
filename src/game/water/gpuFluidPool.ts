import { IN_FLIGHT_SECONDS, type ArrivedForce } from './coupling';
import { FluidUnstableError } from '../../fluid/cpuSolver';
import type { GpuContext } from '../../fluid/gpu/context';
import { GpuSolver } from '../../fluid/gpu/gpuSolver';
import { GpuDiffuse } from '../../fluid/gpu/gpuDiffuse';
import { resolveDiffuseParams, type DiffuseCounts } from '../../fluid/diffuse/diffuseParams';
import { buildScene } from '../../fluid/scene';
import {
  COUPLING_LAG_TICKS,
  diffuseOverrides,
  FluidPoolError,
  LaggedForces,
  handedOut,
  outOfReachDropped,
  bodySlots,
  runTick,
  PoolRelaxation,
  PoolSleep,
  sleepingForces,
  type CoupledBodyState,
  type BodyDynamics,
  type BodySlots,
  type FluidPool,
  type PoolInfo,
  type PoolOptions,
} from './fluidPool';
import { BALL_BODY, type PoolScene } from './poolScene';
import { PoolWatchdog } from './poolWatchdog';
import { strictlyInsideBox } from '../../core/box';
import { TICK_SECONDS } from '../../core/constants';
import type { Vec3 } from '../../core/vec';

/**
 * Read-backs in flight at which the GPU counts as behind: each tick asks for one, so this many
 * unanswered means the GPU is this many ticks behind the game. The solver's ring has 3 slots.
 */
export const BEHIND_IN_FLIGHT = 3;

/**
 * One pool on the GPU solver, on the caller's device (the game passes Babylon's). A tick records
 * and submits its CFL sub-steps without waiting; only the last asks for the step statistics, so
 * a tick maps at most one read-back buffer. The bodies' mean forces over the tick (impulses summed
 * on the GPU from beginForceAverage()) arrive with them 1–3 ticks later:
 * bodyForce(k) gives the force of tick t − lagTicks once it has arrived, else the newest there
 * is. awaitForces() waits for what is in flight (test mode: results then do not depend on speed).
 */
/**
 * A quiet GPU pool's water energy is sampled this often (ticks), by a read-back of its velocities
 * that no tick waits for; PoolSleep then sees the newest sample taken since the pool fell quiet.
 */
export const SLEEP_SAMPLE_TICKS = 15;

export class GpuFluidPool implements FluidPool {
  readonly id: string;
  private readonly slots: BodySlots;
  /** Solver step whose statistics were requested → the tick it ended. */
  private readonly stepTicks = new Map<number, number>();
  private readonly forces: LaggedForces;
  private tickCount = 0;
  /**
   * Each tick still awaiting its read-back: when it was submitted (performance.now()) and which
   * bodies were in reach in it (outOfReachDropped).
   */
  private readonly pending = new Map<number, { submittedAt: number; present: boolean[] }>();
  fluidMs: number | null = null;
  private readonly watchdog: PoolWatchdog;
  /** The stats' step the watchdog last saw (one look per read-back). */
  private watchedStep = -1;
  private readonly relaxation: PoolRelaxation;
  private readonly sleep = new PoolSleep();
  /** The newest kinetic energy per kg sampled in the current quiet spell (Infinity: none yet). */
  private quietKinetic = Infinity;
  /** Counts quiet spells: a sample that lands after its spell ended is dropped. */
  private quietSpell = 0;
  private sampling = false;
  private lastSubSteps = 0;
  ballContacts = 0;
  /** Whether the newest tick moved the bodies' samples by their in-flight offsets (dynamics given). */
  private compensating = false;
  /** Ticks the water stood still since the pool was built because the GPU was behind. */
  heldTicks = 0;
  /** Whether the last tick was held (the water slows down instead of the game stalling). */
  behind = false;

  private readonly spacingMetres: number;

  private constructor(
    pool: PoolScene,
    readonly solver: GpuSolver,
    readonly lagTicks: number,
    /** Spray, foam and bubbles on the same device, stepped once a tick after the fluid (null: off). */
    readonly diffuse: GpuDiffuse | null,
  ) {
    this.id = pool.id;
    this.spacingMetres = pool.scene.spacing;
    solver.statsEveryStep = false;
    this.slots = bodySlots(solver.bodies, pool.parked, solver.domain, solver.params.smoothingRadius);
    this.watchdog = new PoolWatchdog(solver.params.restDensity, solver.count);
    this.forces = new LaggedForces(lagTicks);
    this.relaxation = new PoolRelaxation(pool.residents, this.slots.reach);
  }

  get relaxingResidents(): readonly number[] {
    return this.relaxation.residentsDamped;
  }

  /** `options.diffuse` is on unless set false: the game's GPU pools draw their spray, foam and bubbles. */
  static async create(
    ctx: GpuContext,
    pool: PoolScene,
    lagTicks = COUPLING_LAG_TICKS,
    options: PoolOptions = {},
  ): Promise<GpuFluidPool> {
    const setup = buildScene(pool.scene);
    const solver = await GpuSolver.create(ctx, { ...setup, integrateBodies: false });
    const overrides = diffuseOverrides(options.diffuse ?? true);
    const diffuse = overrides
      ? await GpuDiffuse.create(
          ctx,
          solver,
          resolveDiffuseParams(pool.scene.spacing, solver.count, overrides),
        )
      : null;
    return new GpuFluidPool(pool, solver, lagTicks, diffuse);
  }

  /**
   * Live spray, foam and bubbles as last read back (a tick or more late, never waited for; null
   * without them or before the first read-back lands). Each call asks the next tick for newer
   * ones: only a caller that wants counts (tests, the debug overlay) costs a read-back.
   */
  diffuseCounts(): DiffuseCounts | null {
    this.diffuse?.requestCounts();
    const latest = this.diffuse?.latestCounts;
    if (!latest) return null;
    const { step: _step, ...counts } = latest;
    return counts;
  }

  /** The solver's particle positions (vec4 per particle), for drawing straight from GPU memory. */
  get positions(): GPUBuffer {
    return this.solver.buffers.positions;
  }

  get velocities(): GPUBuffer {
    return this.solver.buffers.velocities;
  }

  /** The lattice spacing d (m). */
  get spacing(): number {
    return this.spacingMetres;
  }

  /** Its spray, foam and bubbles (ring buffers, vec4 per slot) for drawing from GPU memory; null without them. */
  get diffuseSource(): {
    positions: GPUBuffer;
    velocities: GPUBuffer;
    capacity: number;
    spacing: number;
  } | null {
    const d = this.diffuse;
    if (!d) return null;
    return {
      positions: d.buffers.diffusePositions,
      velocities: d.buffers.diffuseVelocities,
      capacity: d.capacity,
      spacing: this.spacingMetres,
    };
  }

  tick(bodies: readonly CoupledBodyState[], dynamics?: readonly BodyDynamics[]): void {
    this.collect();
    const stats = this.solver.latestStats;
    if (stats && stats.nonFinite > 0) throw new FluidUnstableError(stats.step, stats.nonFinite);
    if (stats && stats.step !== this.watchedStep) {
      this.watchedStep = stats.step;
      const why = this.watchdog.update({
        maxDensity: stats.maxDensity,
        escapedParticles: stats.escapedParticles,
      });
      if (why) throw new FluidPoolError(`the watchdog stopped it: ${why}`);
    }
    // Behind: submit nothing this tick. The water slows down (less fluid time per tick) and the
    // game's tick never waits for the GPU.
    this.behind = this.solver.statsInFlight >= BEHIND_IN_FLIGHT;
    if (this.behind) {
      this.heldTicks++;
      this.lastSubSteps = 0;
      this.tickCount++;
      return;
    }
    const s = this.solver;
    const relaxing = this.relaxation.relaxing(s.time, bodies);
    if (this.asleep(relaxing, bodies)) {
      // Asleep: nothing is submitted; the clock runs (emitters' schedules read it), no force on anyone.
      s.time += TICK_SECONDS;
      this.lastSubSteps = 0;
      this.ballContacts = 0;
      this.forces.record(this.tickCount, sleepingForces(s.bodies.length));
      this.compensating = dynamics !== undefined;
      this.tickCount++;
      return;
    }
    s.setRelaxing(relaxing);
    s.beginForceAverage();
    // In-flight offsets (coupling.ts): what Havok applies in this tick is the force handed out
    // next; the GPU moves each body's samples by what it has pushed beyond that.
    this.compensating = dynamics !== undefined;
    const present = bodies.map((b, k) => strictlyInsideBox(b.position, this.slots.reach[k]));
    if (dynamics)
      s.setBodyOffsetInputs(
        s.bodies.map((_, k) => {
          const applied = this.forces.forBody(k, this.tickCount + 1);
          return {
            applied: applied.force,
            appliedTorque: applied.torque,
            inverseMass: dynamics[k] ? 1 / dynamics[k].mass : 0,
            inverseInertia: dynamics[k]?.inverseInertia,
            reset: !dynamics[k] || !present[k],
          };
        }),
        IN_FLIGHT_SECONDS,
      );
    this.pending.set(this.tickCount, { submittedAt: performance.now(), present });
    this.lastSubSteps = runTick(s, bodies, this.slots, {
      beforeStep: (_dt, last) => {
        if (!last) return;
        s.requestStats();
        if (dynamics) s.requestBodyOffsetAdvance();
        this.stepTicks.set(s.stepCount, this.tickCount);
      },
    });
    this.diffuse?.step(TICK_SECONDS);
    this.tickCount++;
  }

  /**
   * PoolSleep on the GPU: quiet is no body in reach, no emitter on and not relaxing, as on the CPU;
   * the water's energy comes from a velocity read-back every SLEEP_SAMPLE_TICKS while quiet.
   */
  private asleep(relaxing: boolean, bodies: readonly CoupledBodyState[]): boolean {
    const s = this.solver;
    const quiet =
      !relaxing &&
      !bodies.some((b, k) => strictlyInsideBox(b.position, this.slots.reach[k])) &&
      !s.emitters.some((e) => e.isOn(s.time));
    if (!quiet) {
      this.quietKinetic = Infinity;
      this.quietSpell++;
    } else if (!this.sleep.asleep && !this.sampling && this.tickCount % SLEEP_SAMPLE_TICKS === 0) {
      const spell = this.quietSpell;
      this.sampling = true;
      void s.readKineticEnergyPerKg().then(
        (kinetic) => {
          this.sampling = false;
          if (spell === this.quietSpell) this.quietKinetic = kinetic;
        },
        () => (this.sampling = false),
      );
    }
    return this.sleep.update(quiet, () => this.quietKinetic);
  }

  /** Files the newest read-back under the tick it ended. */
  private collect(): void {
    const stats = this.solver.latestStats;
    if (!stats) return;
    const tick = this.stepTicks.get(stats.step);
    if (tick === undefined || tick <= this.forces.newestTick) return;
    // The tick's mean force and torque (impulse over the tick's fluid time), as on the CPU.
    const pending = this.pending.get(tick);
    const present = pending?.present ?? stats.bodies.map(() => true);
    this.forces.record(
      tick,
      outOfReachDropped(
        stats.bodies.map((b) =>
          b.elapsed > 0
            ? {
                force: b.impulse.map((v) => v / b.elapsed) as Vec3,
                torque: b.angularImpulse.map((v) => v / b.elapsed) as Vec3,
                contacts: b.contacts,
              }
            : { force: [...b.force], torque: [...b.torque], contacts: b.contacts },
        ),
        present,
      ),
    );
    this.ballContacts = present[BALL_BODY] ? stats.bodies[BALL_BODY].contacts : 0;
    if (pending) this.fluidMs = stats.landedAt - pending.submittedAt;
    for (const [step, t] of this.stepTicks) if (t <= tick) this.stepTicks.delete(step);
    for (const t of this.pending.keys()) if (t <= tick) this.pending.delete(t);
  }

  bodyForce(k: number): Readonly<ArrivedForce> {
    this.collect();
    return handedOut(this.forces.forBody(k, this.tickCount), this.compensating);
  }

  async awaitForces(): Promise<void> {
    await this.solver.awaitStats(0);
    this.collect();
  }

  info(): PoolInfo {
    return {
      id: this.id,
      solver: 'gpu',
      particles: this.solver.count,
      simulatedSeconds: this.solver.time,
      subSteps: this.lastSubSteps,
      heldTicks: this.heldTicks,
      sleeping: this.sleep.asleep,
    };
  }

  dispose(): void {
    this.diffuse?.dispose();
    this.solver.dispose();
  }
}
