import { afterEach, describe, expect, it, vi } from 'vitest';
import { ProgressStore } from '../../../src/app/progressStore';
import { MemoryStorage, SAVE_KEYS, loadSave, type StorageLike } from '../../../src/game/save';

/** Two tabs of one origin: two stores on one storage, each with its own clock. */
function twoTabs(storage: StorageLike = new MemoryStorage()) {
  let clock = 1_000;
  const now = () => clock;
  return {
    storage,
    a: new ProgressStore('level-1', storage, now),
    b: new ProgressStore('level-1', storage, now),
    tick: (ms = 10) => (clock += ms),
  };
}

/** What a `storage` event carries, fired at a stand-in window. */
function storageEvent(target: EventTarget, storageArea: StorageLike, key: string, newValue: string | null) {
  target.dispatchEvent(Object.assign(new Event('storage'), { storageArea, key, newValue }));
}

describe('ProgressStore with two tabs', () => {
  it('each tab’s best time survives the other’s write; a level both finished keeps the faster', () => {
    const { storage, a, b } = twoTabs();
    expect(a.complete('level-1', 40, 'level-2')).toBe(true);
    expect(b.complete('level-2', 50, 'level-3')).toBe(true);
    expect(b.complete('level-1', 35)).toBe(true); // faster than A's, which B never took in
    expect(a.complete('level-1', 38)).toBe(false); // slower than B's 35 s: not a new best after all
    expect(a.bestTime('level-1')).toBe(35);
    const saved = loadSave(storage).data;
    expect(saved.bestTimes).toEqual({ 'level-1': 35, 'level-2': 50 });
    expect(new Set(saved.progress.unlocked)).toEqual(new Set(['level-1', 'level-2', 'level-3']));
  });

  it('a settings change is stamped per field; the other tab’s own later change of another field keeps both', () => {
    const { storage, a, b, tick } = twoTabs();
    a.updateSettings({ musicVolume: 0.1 });
    tick();
    b.updateSettings({ trees: 'off' }); // B still holds the old music volume in memory
    expect(loadSave(storage).data.settings).toMatchObject({ musicVolume: 0.1, trees: 'off' });
    expect(b.settings.musicVolume).toBe(0.1); // merged into B's memory on its write
    tick();
    b.updateSettings({ musicVolume: 0.5 });
    a.updateSettings({ shadows: false });
    expect(loadSave(storage).data.settings).toMatchObject({ musicVolume: 0.5, trees: 'off', shadows: false });
  });

  it('the storage event brings the other tab’s write into memory and names the part', () => {
    const { storage, a, b } = twoTabs();
    const window = new EventTarget();
    const changed: string[] = [];
    b.listenToOtherTabs(window as unknown as Window);
    b.onExternalChange((part) => changed.push(part));
    a.complete('level-1', 22, 'level-2');
    a.updateSettings({ reducedMotion: true });
    for (const key of [SAVE_KEYS.progress, SAVE_KEYS.bestTimes, SAVE_KEYS.settings])
      storageEvent(window, storage, key, storage.getItem(key));
    // Another storage area (sessionStorage) and another key are not ours.
    storageEvent(window, new MemoryStorage(), SAVE_KEYS.bestTimes, '{"version":2,"data":{"x":1}}');
    storageEvent(window, storage, 'other.key', 'x');
    expect(changed).toEqual(['progress', 'bestTimes', 'settings']);
    expect(b.bestTime('level-1')).toBe(22);
    expect(b.isUnlocked('level-2')).toBe(true);
    expect(b.settings.reducedMotion).toBe(true);
    expect(b.bestTime('x')).toBeUndefined();
  });
});

describe('ProgressStore on a storage that refuses writes', () => {
  const quotaError = Object.assign(new Error('The quota has been exceeded.'), { name: 'QuotaExceededError' });
  const full: StorageLike = {
    getItem: () => null,
    setItem: () => {
      throw quotaError;
    },
    removeItem: () => undefined,
  };

  it('keeps playing from memory and reports the failure once, however many writes fail', () => {
    const store = new ProgressStore('level-1', full);
    const reported: string[] = [];
    store.onSaveFailure((failure) => reported.push(failure.reason));
    expect(store.complete('level-1', 30, 'level-2')).toBe(true);
    store.updateSettings({ musicVolume: 0.3 });
    expect(store.complete('level-2', 45)).toBe(true);
    expect(reported).toHaveLength(1);
    expect(reported[0]).toMatch(/QuotaExceededError/);
    expect(store.bestTime('level-1')).toBe(30);
    expect(store.isUnlocked('level-2')).toBe(true);
    expect(store.settings.musicVolume).toBe(0.3);
  });

  it('a failure before anyone listened is told when the listener comes', () => {
    const store = new ProgressStore('level-1', full);
    store.complete('level-1', 30);
    const reported: string[] = [];
    store.onSaveFailure((failure) => reported.push(failure.key));
    store.complete('level-1', 20);
    expect(reported).toEqual([SAVE_KEYS.progress]);
  });

  afterEach(() => vi.unstubAllGlobals());

  it('a browser that blocks localStorage (SecurityError) plays from memory and says so at the first save', () => {
    vi.stubGlobal('window', {
      get localStorage(): Storage {
        throw Object.assign(new Error('The operation is insecure.'), { name: 'SecurityError' });
      },
    });
    const store = new ProgressStore('level-1');
    expect(store.problems).toEqual([]);
    const reported: string[] = [];
    store.onSaveFailure((failure) => reported.push(failure.reason));
    expect(reported).toEqual([]); // nothing written yet
    store.updateSettings({ trees: 'few' });
    store.complete('level-1', 12, 'level-2');
    expect(reported).toEqual(['the browser blocks storage for this site (SecurityError)']);
    expect(store.settings.trees).toBe('few');
    expect(store.bestTime('level-1')).toBe(12);
  });
});
