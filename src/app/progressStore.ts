import {
  loadSave,
  mergeStoredPart,
  recordCompletion,
  saveParts,
  type GameSettings,
  type SaveData,
  type SavePart,
  type SaveProblem,
  type StorageLike,
  type WriteFailure,
} from '../game/save';
import type { GhostTrack } from '../game/replay';

/**
 * A storage that holds nothing and refuses every write with the reason it is missing, standing in
 * for window.localStorage where the browser blocks it (private modes, sandboxed frames, storage
 * switched off): the game then plays from memory, and the first save tells the player.
 */
class UnavailableStorage implements StorageLike {
  constructor(private readonly error: unknown) {}
  getItem(): string | null {
    return null;
  }
  setItem(): void {
    throw this.error;
  }
  removeItem(): void {}
}

/** window.localStorage, or a stand-in that refuses writes when the browser blocks it. */
function browserStorage(): StorageLike {
  try {
    const storage = window.localStorage;
    storage.getItem('eoe.probe');
    return storage;
  } catch (error) {
    return new UnavailableStorage(error);
  }
}

/**
 * The page's handle on the save module: loads once, writes the parts a change touches. Every
 * write first merges what another tab stored meanwhile (game/save/saveMerge.ts), and another
 * tab's writes are taken in as they happen (`listenToOtherTabs`). Problems found while loading
 * (a corrupt part reset to defaults) are kept so the title screen can say what happened; a write
 * that fails leaves the game running on what is in memory and is reported once (`onSaveFailure`).
 */
export class ProgressStore {
  readonly data: SaveData;
  readonly problems: SaveProblem[];
  private firstFailure: WriteFailure | undefined;
  private failureReported = false;
  private failureListener: ((failure: WriteFailure) => void) | undefined;
  private readonly changeListeners: ((part: SavePart) => void)[] = [];

  constructor(
    firstLevelId: string,
    private readonly storage: StorageLike = browserStorage(),
    /** The clock that stamps each settings change (ms since 1970). */
    private readonly now: () => number = Date.now,
  ) {
    const loaded = loadSave(storage, firstLevelId);
    this.data = loaded.data;
    this.problems = loaded.problems;
    for (const problem of loaded.problems) console.warn(`save: ${problem.key} was reset: ${problem.reason}`);
    this.noteFailures(loaded.writeFailures);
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

  /**
   * Returns whether the time is a new best (its ghost, if given, is kept then). A faster time
   * another tab saved meanwhile still stands: the best time shown afterwards is the merged one.
   */
  complete(levelId: string, seconds: number, nextLevelId?: string, ghost?: GhostTrack | null): boolean {
    const best = recordCompletion(this.data, levelId, seconds, nextLevelId, ghost);
    this.noteFailures(saveParts(this.storage, this.data, ['progress', 'bestTimes', 'ghosts']));
    return best && this.data.bestTimes[levelId] === seconds;
  }

  /** Sets the fields of `change`, each stamped now, so that a merge with another tab keeps it. */
  updateSettings(change: Partial<GameSettings>): void {
    const now = this.now();
    for (const field of Object.keys(change) as (keyof GameSettings)[]) {
      // Never older than the field's last stamp, even if the clock went back.
      this.data.settingsChangedAt[field] = Math.max(now, (this.data.settingsChangedAt[field] ?? 0) + 1);
    }
    Object.assign(this.data.settings, change);
    this.noteFailures(saveParts(this.storage, this.data, ['settings']));
  }

  /**
   * Another tab wrote `key` (a `storage` event's key and new value): merges it into memory and
   * tells the change listeners which part changed.
   */
  receive(key: string | null, newValue: string | null): void {
    const part = mergeStoredPart(this.data, key, newValue);
    if (part) for (const listener of this.changeListeners) listener(part);
  }

  /** Takes in the other tabs' writes to this store's storage as they happen. */
  listenToOtherTabs(target: Window): void {
    target.addEventListener('storage', (event) => {
      if (event.storageArea === this.storage) this.receive(event.key, event.newValue);
    });
  }

  /** Called with each part another tab changed, once merged into memory. */
  onExternalChange(listener: (part: SavePart) => void): void {
    this.changeListeners.push(listener);
  }

  /** Called once, on the first write that fails (at once if one already has). */
  onSaveFailure(listener: (failure: WriteFailure) => void): void {
    this.failureListener = listener;
    this.reportFailure();
  }

  private noteFailures(failures: WriteFailure[]): void {
    if (failures.length === 0 || this.firstFailure) return;
    this.firstFailure = failures[0];
    console.warn(`save: ${failures.map((f) => `${f.key} not written: ${f.reason}`).join('; ')}`);
    this.reportFailure();
  }

  private reportFailure(): void {
    if (!this.firstFailure || !this.failureListener || this.failureReported) return;
    this.failureReported = true;
    this.failureListener(this.firstFailure);
  }
}
