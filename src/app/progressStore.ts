import {
  loadSave,
  MemoryStorage,
  recordCompletion,
  saveAll,
  type GameSettings,
  type SaveData,
  type SaveProblem,
  type StorageLike,
} from '../game/save';
import type { GhostTrack } from '../game/replay';

/** window.localStorage, or memory when the browser blocks it (private modes, sandboxed frames). */
function browserStorage(): StorageLike {
  try {
    const storage = window.localStorage;
    storage.getItem('eoe.probe');
    return storage;
  } catch {
    return new MemoryStorage();
  }
}

/**
 * The page's handle on the save module: loads once, writes on every change.
 * Problems found while loading (a corrupt part reset to defaults) are kept so
 * the title screen can say what happened instead of failing.
 */
export class ProgressStore {
  readonly data: SaveData;
  readonly problems: SaveProblem[];

  constructor(
    firstLevelId: string,
    private readonly storage: StorageLike = browserStorage(),
  ) {
    const loaded = loadSave(storage, firstLevelId);
    this.data = loaded.data;
    this.problems = loaded.problems;
    for (const problem of loaded.problems) console.warn(`save: ${problem.key} was reset: ${problem.reason}`);
  }

  get settings(): GameSettings {
    return this.data.settings;
  }

  isUnlocked(levelId: string): boolean {
    return this.data.progress.unlocked.includes(levelId);
  }

  bestTime(levelId: string): number | undefined {
    return this.data.bestTimes[levelId];
  }

  /** The ghost of the level's best run, if one was kept. */
  ghost(levelId: string): GhostTrack | undefined {
    return this.data.ghosts[levelId];
  }

  /** Returns whether the time is a new best (its ghost, if given, is kept then). */
  complete(levelId: string, seconds: number, nextLevelId?: string, ghost?: GhostTrack | null): boolean {
    const best = recordCompletion(this.data, levelId, seconds, nextLevelId, ghost);
    saveAll(this.storage, this.data);
    return best;
  }

  updateSettings(change: Partial<GameSettings>): void {
    Object.assign(this.data.settings, change);
    saveAll(this.storage, this.data);
  }
}
