import { h, menu } from './dom';
import { Overlay } from './overlay';

export interface SettingsView {
  restartFromCheckpoint: boolean;
  sfxVolume: number;
}

/** Settings that matter in this build: the R key, and the sound volume. Changes apply at once. */
export function settingsScreen(
  current: SettingsView,
  actions: { change: (next: Partial<SettingsView>) => void; back: () => void },
): HTMLElement {
  const restart = h('input', { id: 'setting-restart', attrs: { type: 'checkbox' } });
  restart.checked = current.restartFromCheckpoint;
  restart.addEventListener('change', () => actions.change({ restartFromCheckpoint: restart.checked }));

  const volume = h('input', {
    id: 'setting-volume',
    attrs: { type: 'range', min: '0', max: '1', step: '0.1' },
  });
  volume.value = String(current.sfxVolume);
  volume.addEventListener('input', () => actions.change({ sfxVolume: Number(volume.value) }));

  const rows = h('div', { class: 'settings' }, [
    h('label', {}, [restart, ' R restarts from the last checkpoint']),
    h('label', {}, ['Sound volume ', volume]),
  ]);
  const screen = Overlay.panel('settings', 'Settings', [
    rows,
    menu([{ id: 'back', label: 'Back', action: actions.back }]),
  ]);
  return screen;
}
