import { describe, expect, it } from 'vitest';
import {
  DEFAULT_SETTINGS,
  MemoryStorage,
  SAVE_KEYS,
  applyPreset,
  defaultSettings,
  loadSave,
  lookOptions,
  matchesPreset,
  saveAll,
  defaultSaveData,
} from '../../../src/game/save';
import {
  DEFAULT_KEY_BINDINGS,
  KEY_ACTIONS,
  actionFor,
  controlsLine,
  rebind,
} from '../../../src/game/save/keyBindings';
import { KeyboardInput } from '../../../src/input/keyboardInput';

/** The settings of a save written before issue 9 (the six fields version 1 had then). */
const V1_SETTINGS = {
  restartFromCheckpoint: false,
  musicVolume: 0.3,
  sfxVolume: 0.4,
  invertCameraY: true,
  waterQuality: 'high',
  showGhost: false,
};

function storageWith(settings: unknown): MemoryStorage {
  const storage = new MemoryStorage();
  storage.setItem(SAVE_KEYS.settings, JSON.stringify({ version: 1, data: settings }));
  return storage;
}

describe('settings schema', () => {
  it('a v1 save without the new fields loads cleanly: old values kept, new fields at their defaults', () => {
    const { data, problems } = loadSave(storageWith(V1_SETTINGS));
    expect(problems).toEqual([]);
    expect(data.settings).toEqual({ ...DEFAULT_SETTINGS, ...V1_SETTINGS });
    expect(data.settings).toMatchObject({
      graphicsQuality: 'medium',
      shadows: true,
      postProcess: true,
      trees: 'full',
      waterRender: 'surface',
      cameraSensitivity: 1,
      invertCameraX: false,
      reducedMotion: false,
      keyBindings: DEFAULT_KEY_BINDINGS,
    });
  });

  it('one invalid field takes its default, is reported, and every other field is kept', () => {
    const custom = { ...V1_SETTINGS, trees: 'few', cameraSensitivity: 2, reducedMotion: true };
    const storage = storageWith({ ...custom, musicVolume: 7 });
    const { data, problems } = loadSave(storage);
    expect(problems).toHaveLength(1);
    expect(problems[0]).toMatchObject({ part: 'settings', key: SAVE_KEYS.settings });
    expect(problems[0].reason).toMatch(/musicVolume/);
    expect(data.settings).toEqual({
      ...DEFAULT_SETTINGS,
      ...custom,
      musicVolume: DEFAULT_SETTINGS.musicVolume,
    });
    // The repaired settings are written back: the next load is clean and identical.
    expect(loadSave(storage)).toEqual({ data, problems: [], writeFailures: [] });
  });

  it('an unknown field and a bad key binding are dropped alone', () => {
    const keyBindings = { ...DEFAULT_KEY_BINDINGS, forward: 'Escape' };
    const { data, problems } = loadSave(storageWith({ ...V1_SETTINGS, shadow: false, keyBindings }));
    expect(problems).toHaveLength(1);
    expect(problems[0].reason).toMatch(/shadow\b/);
    expect(problems[0].reason).toMatch(/keyBindings/);
    expect(data.settings).toEqual({ ...DEFAULT_SETTINGS, ...V1_SETTINGS });
  });

  it('settings that are not an object are reset whole', () => {
    const { data, problems } = loadSave(storageWith([1, 2]));
    expect(problems.map((p) => p.part)).toEqual(['settings']);
    expect(data.settings).toEqual(DEFAULT_SETTINGS);
  });

  it('every field round-trips', () => {
    const storage = new MemoryStorage();
    const data = defaultSaveData();
    data.settings = {
      ...applyPreset(defaultSettings(), 'low'),
      trees: 'off',
      cameraSensitivity: 0.5,
      invertCameraX: true,
      keyBindings: { ...DEFAULT_KEY_BINDINGS, restart: 'KeyT' },
    };
    saveAll(storage, data);
    expect(loadSave(storage)).toEqual({ data, problems: [], writeFailures: [] });
  });

  it('defaults are a fresh copy each time', () => {
    const a = defaultSettings();
    a.keyBindings.forward = 'KeyZ';
    expect(defaultSettings().keyBindings.forward).toBe('KeyW');
  });
});

describe('quality presets', () => {
  it('a preset sets particle budget, water mode, shadows, trees and post-process at once', () => {
    const low = applyPreset(defaultSettings(), 'low');
    expect(lookOptions(low)).toMatchObject({
      graphicsQuality: 'low',
      waterQuality: 'low',
      // Low draws the cheaper surface (half resolution, one smoothing pass), not loose particles.
      waterRender: 'surface',
      shadows: false,
      trees: 'few',
      postProcess: false,
    });
    expect(matchesPreset(low)).toBe(true);
    expect(matchesPreset({ ...low, shadows: true })).toBe(false);
    // The defaults are the medium preset.
    expect(matchesPreset(defaultSettings())).toBe(true);
    expect(applyPreset(low, 'medium')).toEqual(defaultSettings());
  });
});

describe('key bindings', () => {
  it('binding a key that another action has swaps the two', () => {
    const result = rebind({ ...DEFAULT_KEY_BINDINGS }, 'forward', 'KeyS');
    expect(result).toMatchObject({ ok: true, swappedWith: 'back' });
    if (!result.ok) return;
    expect(result.bindings.forward).toBe('KeyS');
    expect(result.bindings.back).toBe('KeyW');
    expect(new Set(KEY_ACTIONS.map((a) => result.bindings[a])).size).toBe(KEY_ACTIONS.length);
    expect(actionFor(result.bindings, 'KeyW')).toBe('back');
  });

  it('reserved keys are refused', () => {
    expect(rebind({ ...DEFAULT_KEY_BINDINGS }, 'restart', 'Escape')).toMatchObject({ ok: false });
    expect(rebind({ ...DEFAULT_KEY_BINDINGS }, 'restart', 'ArrowUp')).toMatchObject({ ok: false });
  });
});

describe('keyboard input with rebound keys', () => {
  /** A window stand-in: KeyboardInput only adds and removes listeners and reads `code`, `repeat`, `shiftKey`. */
  function keyboard(): { input: KeyboardInput; press: (code: string, down?: boolean) => void } {
    const target = new EventTarget();
    const input = new KeyboardInput(target as unknown as Window);
    const press = (code: string, down = true) =>
      target.dispatchEvent(
        Object.assign(new Event(down ? 'keydown' : 'keyup'), { code, repeat: false, shiftKey: false }),
      );
    return { input, press };
  }

  it('rolls, turns, restarts and pauses on the bound keys; the arrows and Esc keep working', () => {
    const { input, press } = keyboard();
    input.setBindings({
      ...DEFAULT_KEY_BINDINGS,
      forward: 'KeyI',
      turnLeft: 'KeyU',
      restart: 'KeyT',
      pause: 'KeyO',
    });
    press('KeyW');
    expect(input.move()).toEqual({ x: 0, y: 0 }); // W is no longer bound
    press('KeyI');
    expect(input.move()).toEqual({ x: 0, y: 1 });
    press('KeyI', false);
    press('ArrowLeft');
    expect(input.move()).toEqual({ x: -1, y: 0 });
    press('KeyQ');
    expect(input.takeTurn()).toBe(0);
    press('KeyU');
    expect(input.takeTurn()).toBe(-1);
    press('KeyR');
    expect(input.takeRestart()).toBe(false);
    press('KeyT');
    expect(input.takeRestart()).toBe(true);
    press('KeyO');
    expect(input.takePause()).toBe(true);
    press('Escape');
    expect(input.takePause()).toBe(true);
    input.dispose();
  });
});

describe("the HUD's controls line", () => {
  it('names the default keys, and a rebound key in place of the old one', () => {
    expect(controlsLine(DEFAULT_KEY_BINDINGS)).toBe(
      'WASD roll · Q/E turn · Space look · R checkpoint · Esc pause',
    );
    const rebound = rebind({ ...DEFAULT_KEY_BINDINGS }, 'forward', 'KeyI');
    expect(rebound.ok).toBe(true);
    if (rebound.ok)
      expect(controlsLine(rebound.bindings)).toBe(
        'IASD roll · Q/E turn · Space look · R checkpoint · Esc pause',
      );
  });
});
