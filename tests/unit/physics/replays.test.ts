import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseLevel } from '../../../src/game/levels/parseLevel';
import { DriftMeter, ReplayPlayer, parseReplay } from '../../../src/game/replay/replayFormat';
import type { GameSnapshot } from '../../../src/game/simulation/GameSimulation';
import { createHeadlessSimulation } from '../../../src/game/simulation/headless';
import { loadHavokNode } from '../../../src/physics/havokNode';

/** Plays a shipped replay from a fresh scene and Havok world; returns the final state and the events seen. */
async function play(
  id: string,
): Promise<{ end: GameSnapshot; events: string[]; trace: number[]; drift: DriftMeter }> {
  const level = parseLevel(readFileSync(`levels/${id}.json`, 'utf8'), `levels/${id}.json`);
  const replay = parseReplay(readFileSync(`replays/${id}.json`, 'utf8'));
  expect(replay.levelId).toBe(id);
  const { sim, dispose } = await createHeadlessSimulation(level, await loadHavokNode());
  const player = new ReplayPlayer(replay);
  // The recording's own engine: only the states' rounding (0.5 mm per axis) may separate them.
  const drift = new DriftMeter(replay, 1e-3);
  const events: string[] = [];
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

describe('shipped replays', () => {
  for (const id of ['level-1', 'level-2', 'level-3', 'level-4']) {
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
