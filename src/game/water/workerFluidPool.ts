import type { ArrivedForce } from './coupling';
import { FluidUnstableError } from '../../fluid/cpuSolver';
import {
  COUPLING_LAG_TICKS,
  FluidPoolError,
  LaggedForces,
  handedOut,
  type CoupledBodyState,
  type BodyDynamics,
  type FluidPool,
  type PoolInfo,
} from './fluidPool';
import type { WorkerReply, WorkerRequest } from './fluidWorker';
import type { PoolScene } from './poolScene';
import type { Vec3 } from '../../core/vec';

/** The error a worker's failure stands for on the page: its instability as it was, or any other failure with its message. */
export function failureFrom(reply: Extract<WorkerReply, { type: 'failed' }>): Error {
  if (reply.unstable) return new FluidUnstableError(reply.unstable.step, reply.unstable.nonFiniteValues);
  return new FluidPoolError(`the fluid worker failed at tick ${reply.tick}: ${reply.message}`);
}

/**
 * A pool on the CPU solver in a Web Worker: the WebGL2 fallback. One tick is in flight at a time;
 * a tick that finds the worker busy holds the water (it slows down, the game does not wait), like
 * a GPU that is behind. Forces come back with their tick number and are applied with the same
 * fixed lag as the GPU's; positions come back in a transferred buffer for drawing.
 */
export class WorkerFluidPool implements FluidPool {
  readonly id: string;
  ballContacts = 0;
  behind = false;
  heldTicks = 0;
  /** The newest particle positions (vec4 per particle), or null before the first answer. */
  positions: Float32Array | null = null;
  /** Worker milliseconds of the newest tick. */
  workerMs = 0;
  get fluidMs(): number | null {
    return this.workerMs > 0 ? this.workerMs : null;
  }
  /** As the worker's pool had them in its newest answer. */
  relaxingResidents: readonly number[] = [];
  private tickCount = 0;
  /** Whether the newest request sent the bodies' dynamics (the worker keeps their in-flight offsets). */
  private compensating = false;
  private inFlight: number | null = null;
  private readonly forces: LaggedForces;
  private latestInfo: PoolInfo;
  private failure: Error | null = null;
  private waiters: (() => void)[] = [];

  private constructor(
    pool: PoolScene,
    private readonly worker: Worker,
    readonly particles: number,
    readonly spacing: number,
    readonly lagTicks: number,
  ) {
    this.id = pool.id;
    this.forces = new LaggedForces(lagTicks);
    this.latestInfo = {
      id: pool.id,
      solver: 'cpu',
      particles,
      simulatedSeconds: 0,
      subSteps: 0,
      heldTicks: 0,
    };
    worker.onmessage = (event: MessageEvent<WorkerReply>) => this.receive(event.data);
  }

  static create(pool: PoolScene, lagTicks = COUPLING_LAG_TICKS): Promise<WorkerFluidPool> {
    const worker = new Worker(new URL('./fluidWorker.ts', import.meta.url), { type: 'module' });
    return new Promise((resolve, reject) => {
      worker.onerror = (e) => reject(new Error(`fluid worker failed to start: ${e.message}`));
      worker.onmessage = (event: MessageEvent<WorkerReply>) => {
        if (event.data.type !== 'ready') return;
        resolve(new WorkerFluidPool(pool, worker, event.data.particles, pool.scene.spacing, lagTicks));
      };
      const init: WorkerRequest = { type: 'init', pool };
      worker.postMessage(init);
    });
  }

  private receive(reply: WorkerReply): void {
    if (reply.type === 'ticked') {
      this.forces.record(reply.tick, reply.forces);
      this.ballContacts = reply.forces[0]?.contacts ?? 0;
      this.positions = reply.positions;
      this.workerMs = reply.ms;
      this.relaxingResidents = reply.relaxingResidents;
      this.latestInfo = { ...reply.info, heldTicks: this.heldTicks };
    } else if (reply.type === 'failed') {
      this.failure = failureFrom(reply);
    }
    this.inFlight = null;
    for (const resolve of this.waiters.splice(0)) resolve();
  }

  tick(bodies: readonly CoupledBodyState[], dynamics?: readonly BodyDynamics[]): void {
    if (this.failure) throw this.failure;
    this.behind = this.inFlight !== null;
    if (this.behind) this.heldTicks++;
    else {
      this.inFlight = this.tickCount;
      this.compensating = dynamics !== undefined;
      const request: WorkerRequest = {
        type: 'tick',
        tick: this.tickCount,
        bodies: bodies.map((b) => ({ ...b })),
        // What this page applies in this tick: the force handed out next (in-flight offsets).
        ...(dynamics
          ? {
              dynamics: dynamics.map((d) => ({ ...d })),
              applied: bodies.map((_, k) => {
                const { force, torque } = this.forces.forBody(k, this.tickCount + 1);
                return { force: [...force] as Vec3, torque: [...torque] as Vec3 };
              }),
            }
          : {}),
      };
      this.worker.postMessage(request);
    }
    this.tickCount++;
  }

  bodyForce(k: number): Readonly<ArrivedForce> {
    return handedOut(this.forces.forBody(k, this.tickCount), this.compensating);
  }

  awaitForces(): Promise<void> {
    if (this.inFlight === null) return Promise.resolve();
    return new Promise((resolve) => this.waiters.push(resolve));
  }

  info(): PoolInfo {
    return { ...this.latestInfo, heldTicks: this.heldTicks };
  }

  dispose(): void {
    this.worker.terminate();
    for (const resolve of this.waiters.splice(0)) resolve();
  }
}
