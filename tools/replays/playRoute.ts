import { ReplayRecorder, type Replay } from '../../src/game/replay/replayFormat';
import type { LevelData } from '../../src/game/levels/levelSchema';
import { createHeadlessSimulation } from '../../src/game/simulation/headless';
import { Autopilot, type RouteStep } from './autopilot';

/** Drives the autopilot through a level in Node and records every tick's input. */
export async function recordRoute(
  level: LevelData,
  route: RouteStep[],
  havok: unknown,
  maxTicks = 120 * 180,
  log?: (line: string) => void,
): Promise<Replay> {
  const { sim, dispose } = await createHeadlessSimulation(level, havok);
  const pilot = new Autopilot(route);
  const recorder = new ReplayRecorder();
  const ghostEvery = 6;
  const ghost: [number, number, number][] = [];
  try {
    for (let t = 0; t < maxTicks; t++) {
      const state = sim.snapshot();
      if (state.status === 'complete') break;
      const input = pilot.next(state);
      recorder.record(input);
      sim.tick(input);
      if (t % ghostEvery === 0)
        ghost.push(state.ball.position.map((v) => Math.round(v * 1000) / 1000) as [number, number, number]);
      for (const event of sim.drainEvents())
        if (log && event.type !== 'viewRotated') log(JSON.stringify(event));
      if (log && t % 240 === 0)
        log(
          `t=${t} pos=${state.ball.position.map((v) => v.toFixed(2)).join(',')} ${state.ball.material} ${state.status}`,
        );
    }
    const end = sim.snapshot();
    return recorder.finish(level.id, {
      ghostEvery,
      ghost,
      result: { status: end.status, elapsedSeconds: end.elapsedSeconds, finalPosition: end.ball.position },
    });
  } finally {
    dispose();
  }
}
