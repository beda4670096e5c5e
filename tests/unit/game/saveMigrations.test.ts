import { describe, expect, it } from 'vitest';
import {
  DEFAULT_SETTINGS,
  MemoryStorage,
  SAVE_KEYS,
  SAVE_VERSION,
  defaultSaveData,
  loadSave,
  saveAll,
  type SaveData,
} from '../../../src/game/save/saveData';
import { MIGRATIONS } from '../../../src/game/save/saveMigrations';
import { DEFAULT_KEY_BINDINGS } from '../../../src/game/save/keyBindings';

/**
 * Every save layout a release ever wrote (`git log -p --follow src/game/save/saveData.ts`), as
 * its key → stored text, and what it must load as. Version 1 never changed its number while its
 * settings grew, so it has one fixture per shape.
 */
interface Fixture {
  name: string;
  version: number;
  stored: Record<string, unknown>;
  expected: (data: SaveData) => void;
}

const envelope = (version: number, data: unknown) => ({ version, data });
const GHOST = { seconds: 14.5, every: 2, positions: [0, 1000, 0, 0, 1000, 10] };
const REBOUND_KEYS = { ...DEFAULT_KEY_BINDINGS, forward: 'KeyI', restart: 'KeyT' };

const FIXTURES: Fixture[] = [
  {
    name: 'version 1 as first released (56ec967): progress, best times, four settings',
    version: 1,
    stored: {
      'eoe.progress': envelope(1, { unlocked: ['level-1', 'level-2'] }),
      'eoe.bestTimes': envelope(1, { 'level-1': 21.5 }),
      'eoe.settings': envelope(1, {
        restartFromCheckpoint: false,
        musicVolume: 0.2,
        sfxVolume: 0.9,
        invertCameraY: true,
      }),
    },
    expected: (data) => {
      expect(data.progress.unlocked).toEqual(['level-1', 'level-2']);
      expect(data.bestTimes).toEqual({ 'level-1': 21.5 });
      expect(data.settings).toEqual({
        ...DEFAULT_SETTINGS,
        restartFromCheckpoint: false,
        musicVolume: 0.2,
        sfxVolume: 0.9,
        invertCameraY: true,
      });
      expect(data.ghosts).toEqual({});
    },
  },
  {
    name: 'version 1 with water quality (4e93c38)',
    version: 1,
    stored: {
      'eoe.settings': envelope(1, {
        restartFromCheckpoint: true,
        musicVolume: 0.7,
        sfxVolume: 0.8,
        invertCameraY: false,
        waterQuality: 'low',
      }),
    },
    expected: (data) => expect(data.settings).toEqual({ ...DEFAULT_SETTINGS, waterQuality: 'low' }),
  },
  {
    name: 'version 1 with the ghosts part and showGhost (90e8d47)',
    version: 1,
    stored: {
      'eoe.bestTimes': envelope(1, { 'level-1': 14.5 }),
      'eoe.ghosts': envelope(1, { 'level-1': GHOST }),
      'eoe.settings': envelope(1, {
        restartFromCheckpoint: true,
        musicVolume: 0.7,
        sfxVolume: 0.8,
        invertCameraY: false,
        waterQuality: 'high',
        showGhost: false,
      }),
    },
    expected: (data) => {
      expect(data.ghosts).toEqual({ 'level-1': GHOST });
      expect(data.settings).toEqual({ ...DEFAULT_SETTINGS, waterQuality: 'high', showGhost: false });
    },
  },
  {
    name: 'version 1 with every issue-9 setting (129360a, the last version 1)',
    version: 1,
    stored: {
      'eoe.settings': envelope(1, {
        ...DEFAULT_SETTINGS,
        graphicsQuality: 'low',
        shadows: false,
        trees: 'few',
        cameraSensitivity: 2,
        keyBindings: REBOUND_KEYS,
      }),
    },
    expected: (data) => {
      expect(data.settings).toMatchObject({
        graphicsQuality: 'low',
        shadows: false,
        trees: 'few',
        cameraSensitivity: 2,
        keyBindings: REBOUND_KEYS,
      });
      expect(data.settingsChangedAt).toEqual({});
    },
  },
  {
    name: 'version 2: settings with the time each field changed',
    version: 2,
    stored: {
      'eoe.progress': envelope(2, { unlocked: ['level-1', 'level-3'] }),
      'eoe.settings': envelope(2, {
        values: { ...DEFAULT_SETTINGS, musicVolume: 0.1 },
        changedAt: { musicVolume: 1_700_000_000_000 },
      }),
    },
    expected: (data) => {
      expect(data.progress.unlocked).toEqual(['level-1', 'level-3']);
      expect(data.settings.musicVolume).toBe(0.1);
      expect(data.settingsChangedAt).toEqual({ musicVolume: 1_700_000_000_000 });
    },
  },
];

function storageWith(stored: Record<string, unknown>): MemoryStorage {
  const storage = new MemoryStorage();
  for (const [key, value] of Object.entries(stored)) storage.setItem(key, JSON.stringify(value));
  return storage;
}

describe('save migrations', () => {
  it('one migration per version step, and a fixture for every version up to the current one', () => {
    expect(MIGRATIONS).toHaveLength(SAVE_VERSION - 1);
    const versions = new Set(FIXTURES.map((f) => f.version));
    for (let v = 1; v <= SAVE_VERSION; v++) expect(versions.has(v), `a fixture of version ${v}`).toBe(true);
  });

  for (const fixture of FIXTURES) {
    it(`${fixture.name} loads with no problem, and is written back at version ${SAVE_VERSION}`, () => {
      const storage = storageWith(fixture.stored);
      const loaded = loadSave(storage);
      expect(loaded.problems).toEqual([]);
      fixture.expected(loaded.data);
      // Written again, every part carries the current version and reads back the same.
      expect(saveAll(storage, loaded.data)).toEqual([]);
      for (const key of Object.values(SAVE_KEYS))
        expect(JSON.parse(storage.getItem(key)!).version).toBe(SAVE_VERSION);
      const again = loadSave(storage);
      expect(again.problems).toEqual([]);
      expect(again.data).toEqual(loaded.data);
      fixture.expected(again.data);
    });
  }

  it('migrating version-1 settings gives them no stamp: a version-2 tab’s change wins the merge', () => {
    const storage = storageWith({ 'eoe.settings': envelope(1, { musicVolume: 0.3 }) });
    const tab = defaultSaveData();
    tab.settings.musicVolume = 0.9;
    tab.settingsChangedAt.musicVolume = 5;
    saveAll(storage, tab);
    expect(loadSave(storage).data.settings.musicVolume).toBe(0.9);
  });

  it('a part from a newer version is reported, loads as defaults, and is never overwritten', () => {
    const newer = JSON.stringify(envelope(SAVE_VERSION + 1, { 'level-1': 3, format: 'unknown' }));
    const storage = storageWith({
      'eoe.progress': envelope(SAVE_VERSION, { unlocked: ['level-1', 'level-2'] }),
    });
    storage.setItem(SAVE_KEYS.bestTimes, newer);
    const loaded = loadSave(storage);
    expect(loaded.problems).toHaveLength(1);
    expect(loaded.problems[0]).toMatchObject({ part: 'bestTimes' });
    expect(loaded.problems[0].reason).toMatch(
      new RegExp(`unsupported version ${SAVE_VERSION + 1} \\(a newer`),
    );
    expect(loaded.data.bestTimes).toEqual({});
    expect(loaded.data.progress.unlocked).toEqual(['level-1', 'level-2']);
    expect(storage.getItem(SAVE_KEYS.bestTimes)).toBe(newer);
    // A later write keeps it too, says so, and still writes the other parts.
    loaded.data.bestTimes['level-2'] = 40;
    loaded.data.progress.unlocked.push('level-3');
    const failures = saveAll(storage, loaded.data);
    expect(failures.map((f) => f.part)).toEqual(['bestTimes']);
    expect(failures[0].reason).toMatch(/newer version/);
    expect(storage.getItem(SAVE_KEYS.bestTimes)).toBe(newer);
    expect(loadSave(storage).data.progress.unlocked).toEqual(['level-1', 'level-2', 'level-3']);
  });

  it('a version that never existed (0, text) is reported and reset', () => {
    for (const version of [0, 'two', 1.5]) {
      const storage = storageWith({ 'eoe.bestTimes': envelope(version as number, { 'level-1': 3 }) });
      const loaded = loadSave(storage);
      expect(loaded.problems[0].reason).toBe(`unsupported version ${String(version)}`);
      expect(JSON.parse(storage.getItem(SAVE_KEYS.bestTimes)!)).toEqual(envelope(SAVE_VERSION, {}));
    }
  });
});
