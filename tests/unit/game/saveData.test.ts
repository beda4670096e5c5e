import { describe, expect, it } from 'vitest';
import {
  DEFAULT_SETTINGS,
  MemoryStorage,
  SAVE_KEYS,
  SAVE_VERSION,
  defaultSaveData,
  loadSave,
  recordCompletion,
  saveAll,
} from '../../../src/game/save/saveData';

function stored(part: keyof typeof SAVE_KEYS, data: unknown, version = SAVE_VERSION): [string, string] {
  return [SAVE_KEYS[part], JSON.stringify({ version, data })];
}

describe('save data', () => {
  it('an empty storage gives defaults with no problems', () => {
    const { data, problems } = loadSave(new MemoryStorage());
    expect(problems).toEqual([]);
    expect(data).toEqual(defaultSaveData());
    expect(data.progress.unlocked).toEqual(['level-1']);
    expect(data.settings.restartFromCheckpoint).toBe(true);
  });

  it('round-trips through storage', () => {
    const storage = new MemoryStorage();
    const data = defaultSaveData();
    recordCompletion(data, 'level-1', 15.5, 'level-2');
    data.settings.restartFromCheckpoint = false;
    saveAll(storage, data);
    expect(loadSave(storage)).toEqual({ data, problems: [], writeFailures: [] });
  });

  const corruptions: { name: string; entry: [string, string]; reason: RegExp }[] = [
    { name: 'not JSON', entry: [SAVE_KEYS.bestTimes, '{oops'], reason: /invalid JSON/ },
    { name: 'no envelope', entry: [SAVE_KEYS.bestTimes, '[1,2]'], reason: /version, data/ },
    { name: 'a version that never was', entry: stored('bestTimes', {}, 0), reason: /unsupported version 0/ },
    { name: 'a negative time', entry: stored('bestTimes', { 'level-1': -3 }), reason: /level-1/ },
  ];
  for (const c of corruptions) {
    it(`a corrupt part (${c.name}) is reported and reset while valid parts are kept`, () => {
      const storage = new MemoryStorage();
      storage.setItem(...stored('progress', { unlocked: ['level-1', 'level-2', 'level-3'] }));
      storage.setItem(
        ...stored('settings', {
          values: { ...DEFAULT_SETTINGS, restartFromCheckpoint: false, musicVolume: 0.2 },
          changedAt: { musicVolume: 1000 },
        }),
      );
      storage.setItem(...c.entry);
      const { data, problems } = loadSave(storage);
      expect(problems).toHaveLength(1);
      expect(problems[0]).toMatchObject({ part: 'bestTimes', key: SAVE_KEYS.bestTimes });
      expect(problems[0].reason).toMatch(c.reason);
      expect(data.bestTimes).toEqual({});
      expect(data.progress.unlocked).toEqual(['level-1', 'level-2', 'level-3']);
      expect(data.settings).toMatchObject({ restartFromCheckpoint: false, musicVolume: 0.2 });
      expect(data.settingsChangedAt).toEqual({ musicVolume: 1000 });
      // The reset is written back, so the next load is clean.
      expect(loadSave(storage).problems).toEqual([]);
    });
  }

  it('corrupt settings reset to defaults, keeping progress and best times', () => {
    const storage = new MemoryStorage();
    storage.setItem(...stored('bestTimes', { 'level-2': 31.25 }));
    storage.setItem(...stored('settings', { values: [true], changedAt: {} }));
    const { data, problems } = loadSave(storage);
    expect(problems.map((p) => p.part)).toEqual(['settings']);
    expect(data.settings).toEqual(DEFAULT_SETTINGS);
    expect(data.bestTimes).toEqual({ 'level-2': 31.25 });
  });

  it('a storage that throws never makes loading throw', () => {
    const broken = {
      getItem: () => {
        throw new Error('SecurityError');
      },
      setItem: () => {
        throw new Error('QuotaExceeded');
      },
      removeItem: () => undefined,
    };
    const { data, problems } = loadSave(broken);
    expect(data).toEqual(defaultSaveData());
    expect(problems).toHaveLength(Object.keys(SAVE_KEYS).length);
    expect(() => saveAll(broken, data)).not.toThrow();
  });

  it('keeps the best time and unlocks the next level', () => {
    const data = defaultSaveData();
    expect(recordCompletion(data, 'level-1', 20, 'level-2')).toBe(true);
    expect(recordCompletion(data, 'level-1', 25, 'level-2')).toBe(false);
    expect(recordCompletion(data, 'level-1', 18)).toBe(true);
    expect(data.bestTimes['level-1']).toBe(18);
    expect(data.progress.unlocked).toEqual(['level-1', 'level-2']);
  });
});
