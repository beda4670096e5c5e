import type { BestTimes, Ghosts, Progress } from './saveData';
import type { GameSettings, SettingsStamps } from './settingsSchema';

/**
 * Two tabs of the game share one storage, and each holds its own copy in memory. Before a write
 * the stored part is read again and merged with the tab's own, so a write never loses what the
 * other tab wrote; the same merge takes in the other tab's writes as they happen (the `storage`
 * event). Each merge keeps the better of the two, so it keeps the same things whichever tab is
 * `ours` (a tie between two settings stamps keeps ours).
 */

/** Every level unlocked in either. */
export function mergeProgress(ours: Progress, theirs: Progress): Progress {
  const unlocked = [...ours.unlocked];
  for (const id of theirs.unlocked) if (!unlocked.includes(id)) unlocked.push(id);
  return { unlocked };
}

/** The faster time of each level (a medal follows from the time, so the better medal is kept too). */
export function mergeBestTimes(ours: BestTimes, theirs: BestTimes): BestTimes {
  const merged: BestTimes = { ...ours };
  for (const [id, seconds] of Object.entries(theirs))
    if (merged[id] === undefined || seconds < merged[id]) merged[id] = seconds;
  return merged;
}

/** The ghost of the faster run of each level (a ghost carries its run's time). */
export function mergeGhosts(ours: Ghosts, theirs: Ghosts): Ghosts {
  const merged: Ghosts = { ...ours };
  for (const [id, ghost] of Object.entries(theirs))
    if (merged[id] === undefined || ghost.seconds < merged[id].seconds) merged[id] = ghost;
  return merged;
}

export interface StampedSettings {
  values: GameSettings;
  changedAt: SettingsStamps;
}

/** Field by field, the value changed last; a field never changed has stamp 0. */
export function mergeSettings(ours: StampedSettings, theirs: StampedSettings): StampedSettings {
  const values = { ...ours.values, keyBindings: { ...ours.values.keyBindings } };
  const changedAt: SettingsStamps = { ...ours.changedAt };
  for (const field of Object.keys(values) as (keyof GameSettings)[]) {
    const theirStamp = theirs.changedAt[field] ?? 0;
    if (theirStamp <= (changedAt[field] ?? 0)) continue;
    (values as Record<string, unknown>)[field] =
      field === 'keyBindings' ? { ...theirs.values.keyBindings } : theirs.values[field];
    changedAt[field] = theirStamp;
  }
  return { values, changedAt };
}
