import type { AbstractEngine } from '@babylonjs/core/Engines/abstractEngine';
import type { Scene } from '@babylonjs/core/scene';
import type { SoundEffects } from '../audio/soundEffects';
import type { MusicDirector } from '../audio/music/musicDirector';
import type { PlayerInput } from '../input/playerInput';
import type { Hud } from '../ui/hud';
import type { Overlay } from '../ui/overlay';
import type { StateSwitcher } from './states/gameState';
import type { LevelCatalog } from './levelCatalog';
import type { LevelSession } from './levelSession';
import type { ProgressStore } from './progressStore';
import type { WaterChoice } from './waterSetup';

/**
 * Everything a state may use, handed to it instead of reached through
 * statics (SpacePirates' weakness): the engine, the overlay, input, sound,
 * saved progress, the level list, and the level being played, if any.
 */
export interface GameContext {
  readonly engine: AbstractEngine;
  readonly canvas: HTMLCanvasElement;
  readonly overlay: Overlay;
  readonly hud: Hud;
  readonly input: PlayerInput;
  readonly sounds: SoundEffects;
  /** The soundtrack: starts on the first gesture; volume from settings, mood from the level's hour. */
  readonly music: MusicDirector;
  readonly progress: ProgressStore;
  readonly levels: LevelCatalog;
  readonly states: StateSwitcher;
  /** `?test`: the wall clock never advances the simulation; the test API's `step` does. */
  readonly testMode: boolean;
  /** Which solver runs the pools (waterSetup.ts). */
  readonly water: WaterChoice;
  /** Drawn behind the title and level select. */
  readonly backdrop: Scene;
  /** The level being played (also while paused or on a result screen). */
  session: LevelSession | undefined;
  /** Loads a level into a new session and switches to playing, or to the error screen. */
  startLevel(id: string): Promise<void>;
  /** Leaves any level for the title or the level list. */
  showMenu(name: 'title' | 'levelSelect'): void;
  /** Disposes the session, if any. */
  endSession(): void;
}
