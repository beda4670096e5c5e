import { describe, expect, it } from 'vitest';
import { GHOST_EVERY, GhostRecorder, ghostPosition } from '../../../src/game/replay/ghost';
import {
  MemoryStorage,
  SAVE_KEYS,
  defaultSaveData,
  loadSave,
  recordCompletion,
  saveAll,
} from '../../../src/game/save';

describe('the ghost of the best run', () => {
  const run = (speed: number) => {
    const recorder = new GhostRecorder();
    for (let t = 0; t <= 240; t++) recorder.record(t, [0, 0.5, (speed * t) / 120]);
    return recorder.finish(240 / 120)!;
  };

  it('samples the ball every GHOST_EVERY ticks in millimetres and plays it back interpolated by level time', () => {
    const track = run(3);
    expect(track.every).toBe(GHOST_EVERY);
    expect(track.positions.length).toBe(3 * (240 / GHOST_EVERY + 1));
    // Tick 101 lies between two samples: linear in between, to the millimetre.
    expect(ghostPosition(track, 101)![2]).toBeCloseTo((3 * 101) / 120, 3);
    expect(ghostPosition(track, -1)).toBeNull();
    expect(ghostPosition(track, 300)).toBeNull();
  });

  it('a level restart starts the run over; ticks already seen are ignored', () => {
    const recorder = new GhostRecorder();
    recorder.record(0, [9, 9, 9]);
    recorder.reset();
    recorder.record(0, [1, 2, 3]);
    recorder.record(0, [7, 7, 7]);
    expect(recorder.finish(1)!.positions).toEqual([1000, 2000, 3000]);
  });

  it('is kept with the best time only, and a corrupt ghost part is reset while the other parts load', () => {
    const data = defaultSaveData();
    expect(recordCompletion(data, 'level-1', 20, 'level-2', run(2))).toBe(true);
    expect(recordCompletion(data, 'level-1', 25, 'level-2', run(1))).toBe(false);
    expect(data.ghosts['level-1'].seconds).toBe(2);
    expect(ghostPosition(data.ghosts['level-1'], 120)![2]).toBeCloseTo(2, 3);
    const storage = new MemoryStorage();
    saveAll(storage, data);
    expect(loadSave(storage)).toEqual({ data, problems: [], writeFailures: [] });
    storage.setItem(
      SAVE_KEYS.ghosts,
      JSON.stringify({ version: 1, data: { 'level-1': { seconds: 2, every: 2, positions: [1, 2] } } }),
    );
    const loaded = loadSave(storage);
    expect(loaded.problems.map((p) => p.part)).toEqual(['ghosts']);
    expect(loaded.data.ghosts).toEqual({});
    expect(loaded.data.bestTimes).toEqual({ 'level-1': 20 });
  });
});
