import { cameraOptions } from '../game/save/settingsPresets';
import { settingsScreen } from '../ui/settingsScreen';
import { controlsLine } from '../game/save/keyBindings';
import type { GameContext } from './gameContext';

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

/** Shows the settings screen: each change is saved and applied at once; `back` leaves it. */
export function showSettings(ctx: GameContext, back: () => void): void {
  ctx.overlay.show(
    settingsScreen(ctx.progress.settings, {
      change: (next) => {
        ctx.progress.updateSettings(next);
        applySettings(ctx);
      },
      back,
    }),
  );
}
