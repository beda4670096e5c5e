import { NullEngine } from '@babylonjs/core/Engines/nullEngine';
import { Scene } from '@babylonjs/core/scene';
import { describe, expect, it } from 'vitest';
import { FluidUnstableError } from '../../../src/fluid/cpuSolver';
import { NEUTRAL_INPUT } from '../../../src/core/input';
import type { GameEvent } from '../../../src/game/rules/events';
import { GameSimulation } from '../../../src/game/simulation/GameSimulation';
import type { PoolFactory } from '../../../src/game/water/levelWater';
import { CpuFluidPool, FluidPoolError, type CoupledBodyState } from '../../../src/game/water/fluidPool';
import { failureFrom } from '../../../src/game/water/workerFluidPool';
import { loadHavokNode } from '../../../src/physics/havokNode';
import { poolLevel } from './pools';

/** A CPU pool that fails at its fifth tick: unstable, as a GPU pool's non-finite values would be, or as a worker that threw. */
class FailingPool extends CpuFluidPool {
  private ticks = 0;
  static failure: () => Error = () => new FluidUnstableError(5, 1);
  override tick(bodies: readonly CoupledBodyState[], ...rest: unknown[]): void {
    if (++this.ticks === 5) throw FailingPool.failure();
    super.tick(bodies, ...(rest as []));
  }
}

/** A water mode whose first pool works and goes unstable; every rebuild is refused, like a lost GPU. */
const refusesRebuilds = (): PoolFactory => {
  let made = 0;
  return (scene) =>
    made++ === 0 ? Promise.resolve(new FailingPool(scene)) : Promise.reject(new Error('GPU device lost'));
};

async function play(fallbackWater?: PoolFactory) {
  const engine = new NullEngine();
  const scene = new Scene(engine);
  // The ball floats in a small, coarse pool (wood, set 5 cm into the water).
  const level = poolLevel('wood', -0.5, { spacing: 0.2 });
  const sim = await GameSimulation.create({
    scene,
    havok: await loadHavokNode(),
    level,
    water: refusesRebuilds(),
    waterQuality: 'low',
    fallbackWater,
  });
  const events: GameEvent[] = [];
  // Bounded: 240 ticks (2 s) is twice what the rebuild and the ball's float take.
  for (let t = 0; t < 240; t++) {
    sim.tick(NEUTRAL_INPUT);
    events.push(...sim.drainEvents());
    await Promise.resolve();
  }
  const result = {
    events,
    info: sim.snapshot().water,
    ball: sim.snapshot().ball,
    status: sim.snapshot().status,
  };
  sim.dispose();
  scene.dispose();
  engine.dispose();
  return result;
}

describe('a worker’s failure on the page', () => {
  it('is the solver’s instability as it was, or a pool error that keeps the worker’s message', () => {
    const unstable = failureFrom({
      type: 'failed',
      tick: 40,
      unstable: { step: 812, nonFiniteValues: 96 },
      message: 'x',
    });
    expect(unstable).toBeInstanceOf(FluidUnstableError);
    expect(unstable).toMatchObject({ step: 812, nonFiniteValues: 96 });
    const other = failureFrom({ type: 'failed', tick: 40, unstable: null, message: 'out of memory' });
    expect(other).toBeInstanceOf(FluidPoolError);
    expect(other.message).toBe('the fluid worker failed at tick 40: out of memory');
  });

  it('rebuilds the pool and says why, as instability does', async () => {
    FailingPool.failure = () => new FluidPoolError('the fluid worker failed at tick 4: out of memory');
    try {
      const { events, info, status } = await play();
      expect(events.find((e) => e.type === 'waterReset')).toMatchObject({
        reason: 'the fluid worker failed at tick 4: out of memory',
      });
      expect(info[0].simulatedSeconds).toBeGreaterThan(1);
      expect(status).toBe('playing');
    } finally {
      FailingPool.failure = () => new FluidUnstableError(5, 1);
    }
  });
});

describe('a pool whose rebuild fails', () => {
  it('goes on in the fallback, and the player is told why', async () => {
    const { events, info, ball, status } = await play();
    const failed = events.filter((e) => e.type === 'waterFailed');
    expect(events.some((e) => e.type === 'waterReset')).toBe(true);
    expect(failed).toHaveLength(1);
    expect(failed[0]).toMatchObject({ fallback: 'cpu', reason: 'GPU device lost' });
    // The fallback's water runs and holds the ball up: the level is still being played.
    expect(info[0].solver).toBe('cpu');
    expect(info[0].particles).toBeGreaterThan(0);
    expect(info[0].simulatedSeconds).toBeGreaterThan(1);
    expect(info[0].failure).toBeUndefined();
    expect(status).toBe('playing');
    expect(ball.position[1]).toBeGreaterThan(-1.0);
  });

  it('sits out when the fallback fails too, says so in the overlay, and the level goes on', async () => {
    const { events, info, status } = await play(() => Promise.reject(new Error('no worker here')));
    const failed = events.filter((e) => e.type === 'waterFailed');
    expect(failed.map((e) => (e as { fallback: string }).fallback)).toEqual(['cpu', 'none']);
    expect(info[0].failure).toBe('no worker here');
    expect(info[0].particles).toBe(0);
    expect(status).toBe('playing');
  });
});
