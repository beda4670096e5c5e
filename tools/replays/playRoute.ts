import { DriftMeter, ReplayPlayer, ReplayRecorder, type Replay } from '../../src/game/replay/replayFormat';
import type { GameEvent } from '../../src/game/rules/events';
import type { GameSnapshot } from '../../src/game/simulation/GameSimulation';
import type { LevelData } from '../../src/game/levels/levelSchema';
import { createHeadlessSimulation } from '../../src/game/simulation/headless';
import { TICK_RATE } from '../../src/core/constants';
import { Autopilot, type RouteStep } from './autopilot';
import type { Quality } from '../../src/core/quality';

/** Drives the autopilot through a level in Node and records every tick's input. */
export async function recordRoute(
  level: LevelData,
  route: RouteStep[],
  havok: unknown,
  maxTicks = TICK_RATE * 180,
  log?: (line: string) => void,
  /**
   * The pools' water: the labelled analytic fallback (default), or the CPU SPH solver at a quality,
   * with at most `budget` particles a pool where given (the worker's budget: WORKER_POOL_BUDGET).
   */
  water: { mode: 'analytic' } | { mode: 'cpu'; quality: Quality; budget?: number } = { mode: 'analytic' },
): Promise<Replay> {
  const { sim, dispose } = await createHeadlessSimulation(
    level,
    havok,
    undefined,
    water.mode === 'cpu' ? { water: 'cpu', waterQuality: water.quality, waterBudget: water.budget } : undefined,
  );
  const pilot = new Autopilot(route);
  const recorder = new ReplayRecorder();
  const ghostEvery = 6;
  const ghost: [number, number, number][] = [];
  // Push boxes are logged too: a route that pushes one needs to see where it went.
  const boxIds = new Set(level.elements.flatMap((e) => (e.type === 'pushBox' ? [e.id] : [])));
  const boxes = sim.levelRoot.getChildMeshes().filter((m) => boxIds.has(m.name));
  try {
    for (let t = 0; t < maxTicks; t++) {
      const state = sim.snapshot();
      if (state.status === 'complete') break;
      const input = pilot.next(state, new Map(boxes.map((b) => [b.name, [b.position.x, b.position.z]])));
      recorder.record(input);
      sim.tick(input);
      recorder.recordState(sim.ballState());
      if (t % ghostEvery === 0)
        ghost.push(state.ball.position.map((v) => Math.round(v * 1000) / 1000) as [number, number, number]);
      for (const event of sim.drainEvents())
        if (log && event.type !== 'viewRotated') log(JSON.stringify(event));
      if (log && t % 240 === 0)
        log(
          `t=${t} pos=${state.ball.position.map((v) => v.toFixed(2)).join(',')} ${state.ball.material} ${state.status}` +
            boxes.map((b) => ` ${b.name}=${b.position.x.toFixed(2)},${b.position.z.toFixed(2)}`).join(''),
        );
    }
    const end = sim.snapshot();
    return recorder.finish(level.id, {
      water: water.mode,
      ...(water.mode === 'cpu' ? { waterQuality: water.quality } : {}),
      ...(water.mode === 'cpu' && water.budget !== undefined ? { waterBudget: water.budget } : {}),
      ghostEvery,
      ghost,
      result: { status: end.status, elapsedSeconds: end.elapsedSeconds, finalPosition: end.ball.position },
    });
  } finally {
    dispose();
  }
}

/** What a replay's playback reached. */
export interface Playback {
  end: GameSnapshot;
  events: GameEvent['type'][];
  /** The ball's position every 60 ticks, flattened (to compare two runs bit for bit). */
  trace: number[];
  drift: DriftMeter;
}

/**
 * Plays a replay's inputs from a fresh scene and Havok world on the water it was recorded on
 * (the analytic fallback, or the CPU SPH solver at its quality), measuring how far the ball
 * strays from the recorded states (`tolerance`, m).
 */
export async function playReplay(
  level: LevelData,
  replay: Replay,
  havok: unknown,
  tolerance = 1e-3,
): Promise<Playback> {
  if (replay.water === 'gpu' || replay.water === 'worker')
    throw new Error(`replay of ${replay.levelId}: recorded on the ${replay.water} water, which Node does not run`);
  const { sim, dispose } = await createHeadlessSimulation(
    level,
    havok,
    undefined,
    replay.water === 'cpu'
      ? { water: 'cpu', waterQuality: replay.waterQuality ?? 'low', waterBudget: replay.waterBudget }
      : undefined,
  );
  const player = new ReplayPlayer(replay);
  const drift = new DriftMeter(replay, tolerance);
  const events: GameEvent['type'][] = [];
  const trace: number[] = [];
  try {
    while (!player.done) {
      sim.tick(player.next());
      drift.observe(sim.ballState().position);
      for (const e of sim.drainEvents()) events.push(e.type);
      if (sim.snapshot().tick % 60 === 0) trace.push(...sim.snapshot().ball.position);
    }
    return { end: sim.snapshot(), events, trace, drift };
  } finally {
    dispose();
  }
}
