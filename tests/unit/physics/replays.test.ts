import { existsSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseLevel } from '../../../src/game/levels/parseLevel';
import { parseReplay } from '../../../src/game/replay/replayFormat';
import { loadHavokNode } from '../../../src/physics/havokNode';
import { playReplay } from '../../../tools/replays/playRoute';
import { shippedLevelIds } from '../../../testing/shippedLevels';

/** Plays a shipped replay from a fresh scene and Havok world. */
async function play(id: string) {
  const level = parseLevel(readFileSync(`levels/${id}.json`, 'utf8'), `levels/${id}.json`);
  const replay = parseReplay(readFileSync(`replays/${id}.json`, 'utf8'));
  expect(replay.levelId).toBe(id);
  // The recording's own engine: only the states' rounding (0.5 mm per axis) may separate them.
  return playReplay(level, replay, await loadHavokNode(), 1e-3);
}

describe('shipped replays', () => {
  it('every shipped level has a replay', () => {
    expect(shippedLevelIds().filter((id) => !existsSync(`replays/${id}.json`))).toEqual([]);
  });
  for (const id of shippedLevelIds()) {
    it(`${id}: the replay reaches the goal, identically on a second run, on the recorded ball states`, async () => {
      const first = await play(id);
      expect(first.drift.firstTickOver).toBeNull();
      expect(first.drift.maxError).toBeLessThan(1e-3);
      expect(first.end.status).toBe('complete');
      expect(first.events).toContain('levelComplete');
      expect(first.events).not.toContain('lifeLost');
      const second = await play(id);
      // Bit for bit: the same inputs on the same engine give the same floats.
      expect(second.end).toStrictEqual(first.end);
      expect(second.trace).toStrictEqual(first.trace);
      const recorded = parseReplay(readFileSync(`replays/${id}.json`, 'utf8')).result;
      expect(first.end.elapsedSeconds).toBe(recorded?.elapsedSeconds);
      expect(first.end.ball.position).toStrictEqual(recorded?.finalPosition);
    });
  }
});
