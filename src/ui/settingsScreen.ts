import type { GameSettings } from '../game/save';
import { applyPreset, matchesPreset } from '../game/save/settingsPresets';
import {
  ACTION_LABELS,
  DEFAULT_KEY_BINDINGS,
  KEY_ACTIONS,
  keyLabel,
  type KeyAction,
} from '../game/save/keyBindings';
import { h, menu, type MenuItem } from './dom';
import { captureKey } from './keyCapture';
import { Overlay } from './overlay';
import { QUALITIES, WATER_QUALITIES } from '../core/quality';

/** One value row: its label for the current settings, and the settings one step on (dir ±1). */
interface SettingRow {
  id: string;
  label: (s: GameSettings) => string;
  step: (s: GameSettings, dir: 1 | -1) => GameSettings;
}

/** The value after `value` in `values`, wrapping around. */
function cycle<T>(values: readonly T[], value: T, dir: 1 | -1): T {
  return values[(values.indexOf(value) + dir + values.length) % values.length];
}

const VOLUMES = [0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1];
const SENSITIVITIES = [0.25, 0.5, 0.75, 1, 1.5, 2, 3, 4];
const NEXT_LEVEL = ' (from the next level start)';

/** The nearest entry of `values` to `value` (a saved 0.65 still steps along the list). */
function nearest(values: readonly number[], value: number): number {
  return values.reduce((best, v) => (Math.abs(v - value) < Math.abs(best - value) ? v : best));
}

const onOff = (on: boolean) => (on ? 'on' : 'off');
const percent = (v: number) => `${Math.round(v * 100)}%`;
const toggle =
  (
    key:
      | 'restartFromCheckpoint'
      | 'shadows'
      | 'postProcess'
      | 'invertCameraX'
      | 'invertCameraY'
      | 'reducedMotion'
      | 'showGhost'
      | 'unlockAllLevels',
  ) =>
  (s: GameSettings): GameSettings => ({ ...s, [key]: !s[key] });

const ROWS: SettingRow[] = [
  {
    id: 'toggle-restart',
    label: (s) => `R restarts from the last checkpoint: ${onOff(s.restartFromCheckpoint)}`,
    step: toggle('restartFromCheckpoint'),
  },
  {
    id: 'toggle-unlock-all',
    label: (s) => `Unlock all levels: ${onOff(s.unlockAllLevels)}`,
    step: toggle('unlockAllLevels'),
  },
  {
    id: 'cycle-preset',
    label: (s) => `Quality preset: ${s.graphicsQuality}${matchesPreset(s) ? '' : ' (changed below)'}`,
    step: (s, dir) => applyPreset(s, cycle(QUALITIES, s.graphicsQuality, dir)),
  },
  {
    id: 'cycle-water-quality',
    label: (s) => `Water particles: ${s.waterQuality}${NEXT_LEVEL}`,
    step: (s, dir) => ({ ...s, waterQuality: cycle(WATER_QUALITIES, s.waterQuality, dir) }),
  },
  {
    id: 'cycle-water-render',
    label: (s) =>
      `Water drawn as: ${s.waterRender === 'particles' ? 'particles (debug view)' : 'surface'}${NEXT_LEVEL}`,
    step: (s, dir) => ({ ...s, waterRender: cycle(['surface', 'particles'] as const, s.waterRender, dir) }),
  },
  {
    id: 'toggle-shadows',
    label: (s) => `Shadows: ${onOff(s.shadows)}${NEXT_LEVEL}`,
    step: toggle('shadows'),
  },
  {
    id: 'cycle-trees',
    label: (s) => `Trees: ${s.trees}${NEXT_LEVEL}`,
    step: (s, dir) => ({ ...s, trees: cycle(['off', 'few', 'full'] as const, s.trees, dir) }),
  },
  {
    id: 'toggle-post',
    label: (s) => `Post-processing (bloom, haze): ${onOff(s.postProcess)}${NEXT_LEVEL}`,
    step: toggle('postProcess'),
  },
  {
    id: 'cycle-music-volume',
    label: (s) => `Music volume: ${percent(s.musicVolume)}`,
    step: (s, dir) => ({ ...s, musicVolume: cycle(VOLUMES, nearest(VOLUMES, s.musicVolume), dir) }),
  },
  {
    id: 'cycle-volume',
    label: (s) => `Effects volume: ${percent(s.sfxVolume)}`,
    step: (s, dir) => ({ ...s, sfxVolume: cycle(VOLUMES, nearest(VOLUMES, s.sfxVolume), dir) }),
  },
  {
    id: 'cycle-sensitivity',
    label: (s) => `Camera sensitivity: ${s.cameraSensitivity}×`,
    step: (s, dir) => ({
      ...s,
      cameraSensitivity: cycle(SENSITIVITIES, nearest(SENSITIVITIES, s.cameraSensitivity), dir),
    }),
  },
  {
    id: 'toggle-invert-x',
    label: (s) => `Invert camera turn (X): ${onOff(s.invertCameraX)}`,
    step: toggle('invertCameraX'),
  },
  {
    id: 'toggle-invert-y',
    label: (s) => `Invert camera raise (Y, right stick): ${onOff(s.invertCameraY)}`,
    step: toggle('invertCameraY'),
  },
  {
    id: 'toggle-reduced-motion',
    label: (s) => `Reduced motion: ${onOff(s.reducedMotion)}`,
    step: toggle('reducedMotion'),
  },
  {
    id: 'toggle-ghost',
    label: (s) => `Ghost of the best run: ${s.showGhost ? 'shown' : 'hidden'}${NEXT_LEVEL}`,
    step: toggle('showGhost'),
  },
];

/** Headings, each put before the row it names. */
const SECTIONS: [string, string][] = [
  ['cycle-preset', 'Graphics'],
  ['cycle-music-volume', 'Sound'],
  ['cycle-sensitivity', 'Camera and motion'],
  ['bind-forward', 'Keys'],
];

const bindLabel = (action: KeyAction, s: GameSettings) =>
  `${ACTION_LABELS[action]}: ${keyLabel(s.keyBindings[action])}`;

/**
 * Every setting, one menu button each (so keyboard and gamepad reach it like any other item).
 * Enter (or the pad's A) steps a value forward, ← and → step it either way; each change is
 * handed to `change` at once, which saves and applies it. A key-binding row waits for the next
 * key: Esc cancels, a key another action has is swapped with it, reserved keys are refused.
 */
export function settingsScreen(
  current: GameSettings,
  actions: { change: (next: GameSettings) => void; back: () => void },
): HTMLElement {
  let state: GameSettings = { ...current, keyBindings: { ...current.keyBindings } };
  let stopCapture: (() => void) | undefined;
  const note = h('p', { class: 'settings-note', id: 'settings-note', attrs: { 'aria-live': 'polite' } });
  const update = (next: GameSettings, message = '') => {
    state = next;
    relabel();
    note.textContent = message;
    actions.change(state);
  };
  const rowItems: MenuItem[] = ROWS.map((row) => ({
    id: row.id,
    label: row.label(state),
    action: () => update(row.step(state, 1)),
  }));
  const keyItems: MenuItem[] = KEY_ACTIONS.map((action) => ({
    id: `bind-${action}`,
    label: bindLabel(action, state),
    action: () => startCapture(action),
  }));
  const list = menu([
    ...rowItems,
    ...keyItems,
    {
      id: 'reset-keys',
      label: 'Reset keys to their defaults',
      action: () => update({ ...state, keyBindings: { ...DEFAULT_KEY_BINDINGS } }, 'Keys reset.'),
    },
    { id: 'back', label: 'Back', action: actions.back },
  ]);
  const button = (id: string) => list.querySelector<HTMLButtonElement>(`[data-id="${id}"]`);
  // Group headings between the rows (focus moves over buttons only, so they are skipped).
  for (const [before, title] of SECTIONS)
    list.insertBefore(h('h2', { class: 'settings-section', text: title }), button(before));
  function relabel(): void {
    for (const row of ROWS) button(row.id)!.textContent = row.label(state);
    for (const action of KEY_ACTIONS) button(`bind-${action}`)!.textContent = bindLabel(action, state);
  }
  function startCapture(action: KeyAction): void {
    stopCapture?.();
    const target = button(`bind-${action}`)!;
    target.textContent = `${ACTION_LABELS[action]}: press a key (Esc cancels)`;
    target.classList.add('capturing');
    stopCapture = captureKey(list, state.keyBindings, action, (result) => {
      stopCapture = undefined;
      target.classList.remove('capturing');
      if (result.kind === 'cancelled') {
        relabel();
        note.textContent = 'Unchanged.';
      } else if (result.kind === 'refused') {
        relabel();
        note.textContent = result.reason;
      } else {
        const swapped = result.swappedWith
          ? ` ${ACTION_LABELS[result.swappedWith]} takes ${keyLabel(state.keyBindings[action])}.`
          : '';
        update(
          { ...state, keyBindings: result.bindings },
          `${ACTION_LABELS[action]}: ${keyLabel(result.code)}.${swapped}`,
        );
      }
    });
  }
  // ← and → step the focused value either way.
  list.addEventListener('keydown', (e) => {
    if (e.code !== 'ArrowLeft' && e.code !== 'ArrowRight') return;
    const row = ROWS.find((r) => r.id === (document.activeElement as HTMLElement | null)?.dataset.id);
    if (!row) return;
    e.preventDefault();
    update(row.step(state, e.code === 'ArrowRight' ? 1 : -1));
  });
  const hint = h('p', { class: 'keys', text: '↑ ↓ choose · Enter or → next value · ← previous value' });
  return Overlay.panel('settings', 'Settings', [hint, list, note], 'settings-screen');
}
