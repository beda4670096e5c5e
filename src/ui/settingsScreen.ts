import { menu } from './dom';
import { Overlay } from './overlay';

export type WaterQualityName = 'low' | 'medium' | 'high';

export interface SettingsView {
  restartFromCheckpoint: boolean;
  sfxVolume: number;
  waterQuality: WaterQualityName;
  showGhost: boolean;
}

const QUALITIES: readonly WaterQualityName[] = ['low', 'medium', 'high'];

const VOLUME_STEP = 0.2;

const restartLabel = (on: boolean) => `R restarts from the last checkpoint: ${on ? 'on' : 'off'}`;
const volumeLabel = (volume: number) => `Sound volume: ${Math.round(volume * 100)}%`;
const qualityLabel = (q: WaterQualityName) => `Water quality: ${q} (from the next level start)`;
const ghostLabel = (on: boolean) =>
  `Ghost of the best run: ${on ? 'shown' : 'hidden'} (from the next level start)`;

/**
 * Settings that matter in this build: the R key, the sound volume and the water quality. Each
 * is a menu button (so keyboard and gamepad reach it like any other item);
 * pressing it changes the value at once and saves it.
 */
export function settingsScreen(
  current: SettingsView,
  actions: { change: (next: Partial<SettingsView>) => void; back: () => void },
): HTMLElement {
  const state = { ...current };
  const list = menu([
    {
      id: 'toggle-restart',
      label: restartLabel(state.restartFromCheckpoint),
      action: () => {
        state.restartFromCheckpoint = !state.restartFromCheckpoint;
        relabel('toggle-restart', restartLabel(state.restartFromCheckpoint));
        actions.change({ restartFromCheckpoint: state.restartFromCheckpoint });
      },
    },
    {
      id: 'cycle-volume',
      label: volumeLabel(state.sfxVolume),
      action: () => {
        // 0 → 20 → … → 100 % → 0: one button, no slider to aim at.
        const next = state.sfxVolume >= 1 - 1e-6 ? 0 : Math.min(1, state.sfxVolume + VOLUME_STEP);
        state.sfxVolume = Math.round(next * 10) / 10;
        relabel('cycle-volume', volumeLabel(state.sfxVolume));
        actions.change({ sfxVolume: state.sfxVolume });
      },
    },
    {
      id: 'cycle-water-quality',
      label: qualityLabel(state.waterQuality),
      action: () => {
        state.waterQuality = QUALITIES[(QUALITIES.indexOf(state.waterQuality) + 1) % QUALITIES.length];
        relabel('cycle-water-quality', qualityLabel(state.waterQuality));
        actions.change({ waterQuality: state.waterQuality });
      },
    },
    {
      id: 'toggle-ghost',
      label: ghostLabel(state.showGhost),
      action: () => {
        state.showGhost = !state.showGhost;
        relabel('toggle-ghost', ghostLabel(state.showGhost));
        actions.change({ showGhost: state.showGhost });
      },
    },
    { id: 'back', label: 'Back', action: actions.back },
  ]);
  const relabel = (id: string, text: string) => {
    const button = list.querySelector<HTMLButtonElement>(`[data-id="${id}"]`);
    if (button) button.textContent = text;
  };
  return Overlay.panel('settings', 'Settings', [list]);
}
