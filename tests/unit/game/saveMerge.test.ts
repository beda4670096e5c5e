import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  MemoryStorage,
  SAVE_KEYS,
  SAVE_VERSION,
  defaultSaveData,
  defaultSettings,
  describeStorageError,
  loadSave,
  mergeStoredPart,
  recordCompletion,
  saveAll,
  saveParts,
  type BestTimes,
  type StorageLike,
} from '../../../src/game/save/saveData';
import { mergeBestTimes, mergeGhosts, mergeProgress, mergeSettings } from '../../../src/game/save/saveMerge';

const levelId = fc.constantFrom('level-1', 'level-2', 'level-3', 'level-4', 'bonus');
const bestTimes = fc.dictionary(levelId, fc.double({ min: 0.01, max: 600, noNaN: true }));

describe('merging two tabs’ saves', () => {
  it('best times: every level of either, each at the faster time; order and repetition do not matter', () => {
    fc.assert(
      fc.property(bestTimes, bestTimes, (a, b) => {
        const merged = mergeBestTimes(a, b);
        expect(new Set(Object.keys(merged))).toEqual(new Set([...Object.keys(a), ...Object.keys(b)]));
        for (const [id, seconds] of Object.entries(merged))
          expect(seconds).toBe(Math.min(a[id] ?? Infinity, b[id] ?? Infinity));
        expect(mergeBestTimes(b, a)).toEqual(merged);
        expect(mergeBestTimes(merged, b)).toEqual(merged);
      }),
    );
  });

  it('progress: every level unlocked in either, once, ours first', () => {
    fc.assert(
      fc.property(fc.uniqueArray(levelId), fc.uniqueArray(levelId), (a, b) => {
        const merged = mergeProgress({ unlocked: a }, { unlocked: b }).unlocked;
        expect(new Set(merged)).toEqual(new Set([...a, ...b]));
        expect(merged).toHaveLength(new Set([...a, ...b]).size);
        expect(merged.slice(0, a.length)).toEqual(a);
      }),
    );
  });

  it('ghosts: the faster run’s of each level', () => {
    const ghost = (seconds: number) => ({ seconds, every: 2, positions: [seconds, 0, 0] });
    expect(
      mergeGhosts(
        { 'level-1': ghost(20), 'level-2': ghost(9) },
        { 'level-1': ghost(18), 'level-3': ghost(30) },
      ),
    ).toEqual({ 'level-1': ghost(18), 'level-2': ghost(9), 'level-3': ghost(30) });
  });

  it('settings: field by field, the value changed last (a field never changed loses to any change)', () => {
    const ours = { values: { ...defaultSettings(), musicVolume: 0.1, trees: 'off' as const }, changedAt: {} };
    ours.changedAt = { musicVolume: 100, trees: 300 };
    const theirs = {
      values: {
        ...defaultSettings(),
        musicVolume: 0.9,
        trees: 'few' as const,
        shadows: false,
        keyBindings: { ...defaultSettings().keyBindings, forward: 'KeyI' },
      },
      changedAt: { musicVolume: 200, trees: 250, shadows: 50, keyBindings: 60 },
    };
    const merged = mergeSettings(ours, theirs);
    expect(merged.values).toEqual({
      ...defaultSettings(),
      musicVolume: 0.9, // theirs is newer
      trees: 'off', // ours is newer
      shadows: false, // only theirs changed it
      keyBindings: { ...defaultSettings().keyBindings, forward: 'KeyI' },
    });
    expect(merged.changedAt).toEqual({ musicVolume: 200, trees: 300, shadows: 50, keyBindings: 60 });
    // The result does not share the key bindings object with either side.
    expect(merged.values.keyBindings).not.toBe(theirs.values.keyBindings);
    // The same values whichever side is ours.
    expect(mergeSettings(theirs, ours).values).toEqual(merged.values);
  });
});

describe('writing a save that another tab also writes', () => {
  it('neither tab loses the other’s best time; the same level keeps the faster; unlocks add up', () => {
    const storage = new MemoryStorage();
    const tabA = loadSave(storage).data;
    const tabB = loadSave(storage).data; // both loaded before either wrote
    recordCompletion(tabA, 'level-1', 30, 'level-2');
    recordCompletion(tabA, 'level-3', 12);
    expect(saveAll(storage, tabA)).toEqual([]);
    recordCompletion(tabB, 'level-2', 45, 'level-3');
    recordCompletion(tabB, 'level-3', 15); // slower than A's 12 s, and B never saw A's
    expect(saveAll(storage, tabB)).toEqual([]);
    const saved = loadSave(storage).data;
    expect(saved.bestTimes).toEqual({ 'level-1': 30, 'level-2': 45, 'level-3': 12 });
    expect(new Set(saved.progress.unlocked)).toEqual(new Set(['level-1', 'level-2', 'level-3']));
    // B's memory took in what it merged: it shows A's times now.
    expect(tabB.bestTimes['level-3']).toBe(12);
  });

  it('settings changed in two tabs keep each tab’s own change', () => {
    const storage = new MemoryStorage();
    const tabA = loadSave(storage).data;
    const tabB = loadSave(storage).data;
    tabA.settings.musicVolume = 0.2;
    tabA.settingsChangedAt.musicVolume = 1_000;
    saveParts(storage, tabA, ['settings']);
    tabB.settings.shadows = false;
    tabB.settingsChangedAt.shadows = 2_000;
    saveParts(storage, tabB, ['settings']);
    const saved = loadSave(storage).data;
    expect(saved.settings).toEqual({ ...defaultSettings(), musicVolume: 0.2, shadows: false });
    // A later change of the same field in A wins over B's older one.
    tabA.settings.shadows = true;
    tabA.settingsChangedAt.shadows = 3_000;
    saveParts(storage, tabA, ['settings']);
    expect(loadSave(storage).data.settings.shadows).toBe(true);
  });

  it('saveParts writes only the parts named', () => {
    const storage = new MemoryStorage();
    const data = defaultSaveData();
    saveParts(storage, data, ['bestTimes']);
    expect(storage.getItem(SAVE_KEYS.bestTimes)).not.toBeNull();
    expect(storage.getItem(SAVE_KEYS.settings)).toBeNull();
  });

  it('another tab’s write (the storage event) is merged into memory; a removal or junk changes nothing', () => {
    const data = defaultSaveData();
    recordCompletion(data, 'level-1', 20, 'level-2');
    const theirs: BestTimes = { 'level-1': 25, 'level-4': 50 };
    const raw = JSON.stringify({ version: SAVE_VERSION, data: theirs });
    expect(mergeStoredPart(data, SAVE_KEYS.bestTimes, raw)).toBe('bestTimes');
    expect(data.bestTimes).toEqual({ 'level-1': 20, 'level-4': 50 });
    expect(mergeStoredPart(data, SAVE_KEYS.bestTimes, null)).toBeNull();
    expect(mergeStoredPart(data, SAVE_KEYS.bestTimes, '{junk')).toBeNull();
    expect(mergeStoredPart(data, 'someone.else', raw)).toBeNull();
    expect(data.bestTimes).toEqual({ 'level-1': 20, 'level-4': 50 });
  });
});

describe('a storage that refuses writes', () => {
  const refusing = (name: string): StorageLike & { writes: number } => {
    const backing = new MemoryStorage();
    return {
      writes: 0,
      getItem: (key) => backing.getItem(key),
      setItem() {
        this.writes++;
        throw Object.assign(new Error('refused'), { name });
      },
      removeItem: (key) => backing.removeItem(key),
    };
  };

  it('every part that could not be written is returned with the reason; memory keeps the data', () => {
    const storage = refusing('QuotaExceededError');
    const data = defaultSaveData();
    recordCompletion(data, 'level-1', 20, 'level-2');
    const failures = saveAll(storage, data);
    expect(failures.map((f) => f.part)).toEqual(['progress', 'bestTimes', 'settings', 'ghosts']);
    expect(failures[0].reason).toMatch(/full \(QuotaExceededError\)/);
    expect(storage.writes).toBe(4);
    expect(data.bestTimes).toEqual({ 'level-1': 20 });
  });

  it('names the common refusals', () => {
    expect(describeStorageError({ name: 'SecurityError', message: 'denied' })).toMatch(/blocks storage/);
    expect(describeStorageError({ name: 'QuotaExceededError' })).toMatch(/full/);
    expect(describeStorageError(new TypeError('odd'))).toBe('TypeError: odd');
  });

  it('stamps that are not a setting’s time are dropped and reported; the values stay', () => {
    const storage = new MemoryStorage();
    storage.setItem(
      SAVE_KEYS.settings,
      JSON.stringify({
        version: SAVE_VERSION,
        data: {
          values: { ...defaultSettings(), musicVolume: 0.4 },
          changedAt: { musicVolume: 10, shadow: 5, trees: -1 },
        },
      }),
    );
    const loaded = loadSave(storage);
    expect(loaded.problems).toHaveLength(1);
    expect(loaded.problems[0].reason).toMatch(/changedAt\.shadow/);
    expect(loaded.problems[0].reason).toMatch(/changedAt\.trees/);
    expect(loaded.data.settings.musicVolume).toBe(0.4);
    expect(loaded.data.settingsChangedAt).toEqual({ musicVolume: 10 });
  });
});
