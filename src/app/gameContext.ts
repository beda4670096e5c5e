import type { LevelData } from '../game/levels';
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
import type { CustomLevelStore } from '../editor/model/levelStore';

/**
 * Where the level being played came from, and so what its screens offer: a shipped level records
 * its best time under its id and leads to the next; a level of the player's own records under
 * `custom:<id>`; an editor play-test records nothing and goes back to the editor.
 */
export interface PlayOrigin {
  /** The key of the best time and ghost; null: none is recorded (a play-test). */
  progressId: string | null;
  /** The level unlocked and offered after the goal (shipped levels). */
  nextLevelId?: string;
  /** "Restart level" and "Play again". */
  restart(): void;
  /** Where "quit" goes from the pause menu and the result screens, and what its button says (absent: "level select"). */
  quitLabel?: string;
  quit(): void;
}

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
  /** Where the session's level came from (set with the session). */
  play: PlayOrigin;
  /** The player's own levels, in IndexedDB. */
  readonly customLevels: CustomLevelStore;
  /** Loads a level into a new session and switches to playing, or to the error screen. */
  startLevel(id: string): Promise<void>;
  /** Leaves any level for the title or the level list. */
  showMenu(name: 'title' | 'levelSelect'): void;
  /** Loads a level of the player's own (not in levels/) and plays it. */
  startCustomLevel(level: LevelData, origin: PlayOrigin): Promise<void>;
  /** The level editor, where it was left. */
  openEditor(): void;
  /** Asks the render loop to draw the next frame (in test mode it draws only when asked). */
  requestDraw(): void;
  /** Disposes the session, if any. */
  endSession(): void;
}
