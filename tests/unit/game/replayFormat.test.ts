import { describe, expect, it } from 'vitest';
import {
  ReplayPlayer,
  ReplayRecorder,
  parseReplay,
  quantizeAxis,
  type ReplayInput,
} from '../../../src/game/replay/replayFormat';

describe('replay format', () => {
  it('run-length encodes per-tick inputs keyed by tick and plays them back exactly', () => {
    const inputs: ReplayInput[] = [];
    for (let t = 0; t < 500; t++) {
      inputs.push({
        moveX: quantizeAxis(Math.sin(t / 40)),
        moveY: t < 250 ? 1 : 0,
        rotateView: t === 100 ? 1 : t === 300 ? -1 : 0,
        raiseView: t > 400,
        restart: t === 450,
      });
    }
    const recorder = new ReplayRecorder();
    inputs.forEach((i) => recorder.record(i));
    const replay = parseReplay(JSON.stringify(recorder.finish('level-1')));
    expect(replay).toMatchObject({
      format: 'eoe-replay',
      version: 1,
      levelId: 'level-1',
      tickRate: 120,
      ticks: 500,
    });
    expect(replay.segments[0][0]).toBe(0);
    expect(replay.segments.length).toBeLessThan(500);
    const player = new ReplayPlayer(replay);
    const out: ReplayInput[] = [];
    while (!player.done) out.push(player.next());
    expect(out).toEqual(inputs);
  });

  it('a constant input is one segment', () => {
    const recorder = new ReplayRecorder();
    for (let t = 0; t < 100; t++)
      recorder.record({ moveX: 0, moveY: 1, rotateView: 0, raiseView: false, restart: false });
    expect(recorder.finish('x').segments).toEqual([[0, 0, 1, 0, 0, 0]]);
  });

  it('rejects a replay of another version, naming the field', () => {
    expect(() => parseReplay({ format: 'eoe-replay', version: 2 })).toThrow(/version/);
  });
});
