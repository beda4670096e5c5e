import { NullEngine } from '@babylonjs/core/Engines/nullEngine';
import { Scene } from '@babylonjs/core/scene';
import { describe, expect, it } from 'vitest';
import { FluidUnstableError } from '../../../src/fluid/cpuSolver';
import type { GameEvent } from '../../../src/game/rules/events';
import { GameSimulation, type PoolFactory } from '../../../src/game/simulation/GameSimulation';
import { CpuFluidPool, type BallState } from '../../../src/game/water/fluidPool';
import { loadHavokNode } from '../../../src/physics/havokNode';
import { poolLevel } from './pools';

const NEUTRAL = { moveX: 0, moveY: 0, rotateView: 0, raiseView: false, restart: false } as const;

/** A CPU pool that goes unstable at its `failAt`-th tick, as a GPU pool's non-finite values would. */
class FailingPool extends CpuFluidPool {
  private ticks = 0;
  failAt = 5;
  override tick(bodies: readonly BallState[], ...rest: unknown[]): void {
    if (++this.ticks === this.failAt) throw new FluidUnstableError(this.ticks, 1);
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
    sim.tick(NEUTRAL);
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
