import type { Quality } from '../../core/quality';
import type { GameSettings } from './saveData';

/**
 * The quality preset and the plain option objects the rest of the game reads settings through.
 * Renderers, audio and the camera take these objects in their constructors (with their own
 * defaults when none is given), so no module but the settings code knows the save format.
 */
/** The fields one preset sets at once; each can still be changed on its own afterwards. */
export type PresetFields = Pick<
  GameSettings,
  'waterQuality' | 'waterRender' | 'shadows' | 'trees' | 'postProcess'
>;

export const QUALITY_PRESETS: Readonly<Record<Quality, Readonly<PresetFields>>> = {
  low: { waterQuality: 'low', waterRender: 'surface', shadows: false, trees: 'few', postProcess: false },
  medium: { waterQuality: 'auto', waterRender: 'surface', shadows: true, trees: 'full', postProcess: true },
  high: { waterQuality: 'high', waterRender: 'surface', shadows: true, trees: 'full', postProcess: true },
};

/** The settings with a preset chosen: its name and every field it sets. */
export function applyPreset(settings: GameSettings, preset: Quality): GameSettings {
  return { ...settings, graphicsQuality: preset, ...QUALITY_PRESETS[preset] };
}

/** Whether the fields still equal the chosen preset's (the menu says "custom" otherwise). */
export function matchesPreset(settings: GameSettings): boolean {
  const preset = QUALITY_PRESETS[settings.graphicsQuality];
  return (Object.keys(preset) as (keyof PresetFields)[]).every((key) => settings[key] === preset[key]);
}

/** What the look of a level reads: light, nature, water drawing, post-process. */
export interface LookOptions {
  graphicsQuality: Quality;
  shadows: boolean;
  postProcess: boolean;
  trees: GameSettings['trees'];
  waterRender: GameSettings['waterRender'];
  waterQuality: GameSettings['waterQuality'];
  reducedMotion: boolean;
}

export function lookOptions(settings: GameSettings): LookOptions {
  const { graphicsQuality, shadows, postProcess, trees, waterRender, waterQuality, reducedMotion } = settings;
  return { graphicsQuality, shadows, postProcess, trees, waterRender, waterQuality, reducedMotion };
}

/** How the view answers the player: turn and rise speed, inverted directions, reduced motion. */
export interface CameraOptions {
  sensitivity: number;
  invertX: boolean;
  invertY: boolean;
  reducedMotion: boolean;
}

export function cameraOptions(settings: GameSettings): CameraOptions {
  return {
    sensitivity: settings.cameraSensitivity,
    invertX: settings.invertCameraX,
    invertY: settings.invertCameraY,
    reducedMotion: settings.reducedMotion,
  };
}
