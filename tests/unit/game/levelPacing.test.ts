import { existsSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { elementsOfType, type LevelData } from '../../../src/game/levels/levelSchema';
import { parseLevel } from '../../../src/game/levels/parseLevel';
import { parseReplay, recordedState, type Replay } from '../../../src/game/replay/replayFormat';
import { TICK_RATE } from '../../../src/core/constants';
import { shippedLevelIds } from '../../../testing/shippedLevels';

/**
 * The pacing that issue 20 asks of levels 5 to 12, read from each level's shipped replay (the
 * autopilot's clean run, its ball after every tick): the run takes 60–180 s, and no stretch of it
 * goes 30 s without touching a checkpoint (start to first, between them, last to the goal). A level
 * with water also ships its route on the SPH water, and CI's full suite plays it (tests/suites.json).
 */
const FIRST_PACED_LEVEL = 5;
const MIN_RUN_SECONDS = 60;
const MAX_RUN_SECONDS = 180;
const MAX_CHECKPOINT_GAP_SECONDS = 30;

function load(id: string): { level: LevelData; replay: Replay } {
  const level = parseLevel(readFileSync(`levels/${id}.json`, 'utf8'), `levels/${id}.json`);
  const replay = parseReplay(readFileSync(`replays/${id}.json`, 'utf8'));
  return { level, replay };
}

/** Seconds into the replay at which the ball first touches each checkpoint (sphere against sphere), sorted; null for one never touched. */
function checkpointTimes(level: LevelData, replay: Replay): (number | null)[] {
  return elementsOfType(level, 'checkpoint').map((cp) => {
    for (let tick = 0; tick < replay.ticks; tick++) {
      const p = recordedState(replay, tick)!.position;
      const d = Math.hypot(p[0] - cp.position[0], p[1] - cp.position[1], p[2] - cp.position[2]);
      // The ball's radius is 0.5 m for every material.
      if (d < cp.radius + 0.5) return (tick + 1) / TICK_RATE;
    }
    return null;
  });
}

const paced = shippedLevelIds().filter((id) => Number(id.replace('level-', '')) >= FIRST_PACED_LEVEL);

describe('level pacing (levels 5 on)', () => {
  it('there are levels to check', () => {
    expect(paced.length).toBeGreaterThan(0);
  });
  for (const id of paced) {
    it(`${id}: the clean run takes 60–180 s, with a checkpoint at least every 30 s`, () => {
      const { level, replay } = load(id);
      const seconds = replay.ticks / TICK_RATE;
      expect(replay.result?.status).toBe('complete');
      expect(seconds).toBeGreaterThanOrEqual(MIN_RUN_SECONDS);
      expect(seconds).toBeLessThanOrEqual(MAX_RUN_SECONDS);
      const times = checkpointTimes(level, replay);
      expect(times, 'every checkpoint is on the route').not.toContain(null);
      const marks = [0, ...(times as number[]).sort((a, b) => a - b), seconds];
      const gaps = marks.slice(1).map((t, i) => t - marks[i]);
      expect(Math.max(...gaps), `gaps ${gaps.map((g) => g.toFixed(1)).join(', ')} s`).toBeLessThanOrEqual(
        MAX_CHECKPOINT_GAP_SECONDS,
      );
    });

    it(`${id}: with water, its SPH route is shipped and in CI's full suite`, () => {
      const { level } = load(id);
      const hasWater = elementsOfType(level, 'water').length > 0;
      const suites = JSON.parse(readFileSync('tests/suites.json', 'utf8')) as {
        routes: Record<string, { seconds: number }>;
      };
      expect(existsSync(`replays/sph/${id}.json`)).toBe(hasWater);
      expect(id in suites.routes).toBe(hasWater);
    });
  }
});
