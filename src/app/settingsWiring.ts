import { cameraOptions } from '../game/save/settingsPresets';
import { settingsScreen } from '../ui/settingsScreen';
import { controlsLine } from '../game/save/keyBindings';
import type { GameContext } from './gameContext';
import type { GameSettings } from '../game/save';

/**
 * Applies the saved settings to what runs now: the effects and music volumes, the key bindings and camera
 * inversion (input), and the camera sensitivity of the level being played. The water's drawing
 * mode switches at once; what only a new level reads (water quality, shadows, trees, post-process,
 * ghost) is passed at the next level start.
 */
export function applySettings(ctx: GameContext): void {
  const settings = ctx.progress.settings;
  ctx.sounds.volume = settings.sfxVolume;
  ctx.music.setVolume(settings.musicVolume);
  const camera = cameraOptions(settings);
  ctx.input.configure({
    keyBindings: settings.keyBindings,
    invertX: camera.invertX,
    invertY: camera.invertY,
  });
  ctx.input.restartEnabled = settings.restartFromCheckpoint;
  ctx.hud.setHelp(controlsLine(settings.keyBindings));
  if (ctx.session) {
    ctx.session.camera.sensitivity = camera.sensitivity;
    ctx.session.setWaterRender(settings.waterRender); // a no-op unless it changed
  }
}

/**
 * Shows the settings screen: each change is saved and applied at once; `back` leaves it. Only the
 * fields the player changed are saved as changed (stamped), so a field another tab changed
 * meanwhile keeps that tab's value.
 */
export function showSettings(ctx: GameContext, back: () => void): void {
  // A copy: the store's own object takes in other tabs' changes while the screen is open.
  let shown: GameSettings = {
    ...ctx.progress.settings,
    keyBindings: { ...ctx.progress.settings.keyBindings },
  };
  ctx.overlay.show(
    settingsScreen(shown, {
      change: (next) => {
        const changed = (Object.keys(next) as (keyof GameSettings)[]).filter(
          (field) => JSON.stringify(next[field]) !== JSON.stringify(shown[field]),
        );
        shown = next;
        ctx.progress.updateSettings(Object.fromEntries(changed.map((field) => [field, next[field]])));
        applySettings(ctx);
      },
      back,
    }),
  );
}
