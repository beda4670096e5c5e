/// <reference lib="webworker" />
import { CpuFluidPool, type CoupledBodyState, type BodyDynamics, type PoolInfo } from './fluidPool';
import type { BodyForce } from '../../fluid/bodies';
import { FluidUnstableError } from '../../fluid/cpuSolver';
import type { PoolScene } from './poolScene';

/**
 * One pool on the CPU reference solver in a Web Worker (the WebGL2 fallback). The page posts each
 * tick's body states; the worker advances one tick and answers with that tick's forces (no lag
 * here: the page applies its own, and sends what it applies so the pool keeps the bodies'
 * in-flight offsets) and the particle positions in a transferred buffer.
 */
export type WorkerRequest =
  | { type: 'init'; pool: PoolScene }
  | {
      type: 'tick';
      tick: number;
      bodies: CoupledBodyState[];
      /** The bodies' dynamics and the forces the page applies in this tick: the in-flight offsets (coupling.ts). */
      dynamics?: BodyDynamics[];
      applied?: Pick<BodyForce, 'force' | 'torque'>[];
    };

export type WorkerReply =
  | { type: 'ready'; particles: number }
  | {
      type: 'ticked';
      tick: number;
      forces: BodyForce[];
      info: PoolInfo;
      positions: Float32Array;
      ms: number;
      relaxingResidents: number[];
    }
  /** `unstable`: the solver's FluidUnstableError, field by field (an Error does not survive postMessage). */
  | {
      type: 'failed';
      tick: number;
      unstable: { step: number; nonFiniteValues: number } | null;
      message: string;
    };

let pool: CpuFluidPool | null = null;

self.onmessage = (event: MessageEvent<WorkerRequest>) => {
  const request = event.data;
  if (request.type === 'init') {
    pool = new CpuFluidPool(request.pool, 0);
    post({ type: 'ready', particles: pool.solver.count });
    return;
  }
  if (!pool) return;
  const started = performance.now();
  try {
    pool.tick(request.bodies, request.dynamics, request.applied);
  } catch (error) {
    post({
      type: 'failed',
      tick: request.tick,
      unstable:
        error instanceof FluidUnstableError
          ? { step: error.step, nonFiniteValues: error.nonFiniteValues }
          : null,
      message: error instanceof Error ? error.message : String(error),
    });
    return;
  }
  const forces = request.bodies.map((_, k): BodyForce => {
    const { force, torque, contacts } = pool!.bodyForce(k);
    return { force, torque, contacts };
  });
  const positions = pool.solver.positions.slice();
  post(
    {
      type: 'ticked',
      tick: request.tick,
      forces,
      info: pool.info(),
      positions,
      ms: performance.now() - started,
      relaxingResidents: [...pool.relaxingResidents],
    },
    [positions.buffer],
  );
};

function post(reply: WorkerReply, transfer: Transferable[] = []): void {
  (self as unknown as DedicatedWorkerGlobalScope).postMessage(reply, transfer);
}
