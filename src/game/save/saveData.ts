import { z } from 'zod';
import { ghostTrackSchema, type GhostTrack } from '../replay/ghost';
import {
  defaultSettings,
  readStampedSettings,
  type GameSettings,
  type SettingsStamps,
} from './settingsSchema';
import { migratePart, SAVE_VERSION } from './saveMigrations';
import { mergeBestTimes, mergeGhosts, mergeProgress, mergeSettings, type StampedSettings } from './saveMerge';

/**
 * Progress, best times and settings, persisted over a Storage-like interface
 * (localStorage in the browser, a Map in tests). Each part lives under its
 * own versioned key (saveMigrations.ts brings an older version up to date), so
 * a corrupt part is reported and reset to its defaults while the other parts
 * load untouched; loading never throws. Settings go one step further: an
 * invalid or unknown field is reported and only that field takes its default,
 * and a field missing from an older save takes its default. A write first reads
 * the stored part again and merges it (saveMerge.ts), so another tab's progress
 * survives; a write that fails is returned, never thrown.
 */
export { SAVE_VERSION };
export { DEFAULT_SETTINGS, defaultSettings, type GameSettings, type SettingsStamps } from './settingsSchema';
export const SAVE_KEYS = {
  progress: 'eoe.progress',
  bestTimes: 'eoe.bestTimes',
  settings: 'eoe.settings',
  ghosts: 'eoe.ghosts',
} as const;
export type SavePart = keyof typeof SAVE_KEYS;
/** In this order: the ghosts, the largest part, last, so a full storage takes the small parts first. */
const PARTS = Object.keys(SAVE_KEYS) as SavePart[];

/** The subset of the Web Storage API this module uses. */
export interface StorageLike {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
  removeItem(key: string): void;
}

const progressSchema = z.strictObject({ unlocked: z.array(z.string().min(1)) });
const bestTimesSchema = z.record(z.string().min(1), z.number().finite().positive());
/** The ghost of each level's best run, by level id. */
const ghostsSchema = z.record(z.string().min(1), ghostTrackSchema);

export type Progress = z.output<typeof progressSchema>;
/** Seconds by level id. */
export type BestTimes = z.output<typeof bestTimesSchema>;
export type Ghosts = z.output<typeof ghostsSchema>;

export interface SaveData {
  progress: Progress;
  bestTimes: BestTimes;
  settings: GameSettings;
  settingsChangedAt: SettingsStamps;
  ghosts: Ghosts;
}

export function defaultSaveData(firstLevelId = 'level-1'): SaveData {
  return {
    progress: { unlocked: [firstLevelId] },
    bestTimes: {},
    settings: defaultSettings(),
    settingsChangedAt: {},
    ghosts: {},
  };
}

/** What each part's key holds (its data at SAVE_VERSION). */
interface PartValues {
  progress: Progress;
  bestTimes: BestTimes;
  settings: StampedSettings;
  ghosts: Ghosts;
}

function partOf<P extends SavePart>(data: SaveData, part: P): PartValues[P] {
  const values: PartValues = {
    progress: data.progress,
    bestTimes: data.bestTimes,
    settings: { values: data.settings, changedAt: data.settingsChangedAt },
    ghosts: data.ghosts,
  };
  return values[part];
}

function setPart<P extends SavePart>(data: SaveData, part: P, value: PartValues[P]): void {
  if (part === 'settings') {
    const settings = value as StampedSettings;
    // In place: the game holds on to the settings object (ProgressStore.settings).
    Object.assign(data.settings, settings.values);
    data.settingsChangedAt = settings.changedAt;
  } else (data as unknown as Record<SavePart, unknown>)[part] = value;
}

function mergePart<P extends SavePart>(part: P, ours: PartValues[P], theirs: PartValues[P]): PartValues[P] {
  const merge: { [Q in SavePart]: (a: PartValues[Q], b: PartValues[Q]) => PartValues[Q] } = {
    progress: mergeProgress,
    bestTimes: mergeBestTimes,
    settings: mergeSettings,
    ghosts: mergeGhosts,
  };
  return (merge[part] as (a: PartValues[P], b: PartValues[P]) => PartValues[P])(ours, theirs);
}

const schemas = {
  progress: progressSchema,
  bestTimes: bestTimesSchema,
  ghosts: ghostsSchema,
};

export interface SaveProblem {
  part: SavePart;
  key: string;
  reason: string;
}

/** A write that did not reach the storage: the data stays in memory, the game goes on. */
export interface WriteFailure {
  part: SavePart;
  key: string;
  reason: string;
}

export interface LoadedSave {
  data: SaveData;
  /** One entry per part that was unreadable and has been reset to its defaults (or, for settings, whose invalid fields were). */
  problems: SaveProblem[];
  /** Repairs that could not be written back. */
  writeFailures: WriteFailure[];
}

function describe(error: z.ZodError): string {
  const issue = error.issues[0];
  return `${z.core.toDotPath(issue.path) || '(root)'}: ${issue.message}`;
}

/** Loads every part; a missing part silently takes its default, a corrupt one is reported and reset. */
export function loadSave(storage: StorageLike, firstLevelId = 'level-1'): LoadedSave {
  const data = defaultSaveData(firstLevelId);
  const problems: SaveProblem[] = [];
  const writeFailures: WriteFailure[] = [];
  for (const part of PARTS) {
    const key = SAVE_KEYS[part];
    let raw: string | null;
    try {
      raw = storage.getItem(key);
    } catch (error) {
      problems.push({ part, key, reason: `storage unavailable: ${(error as Error).message}` });
      continue;
    }
    if (raw === null) continue;
    const read = readPart(part, raw);
    if (read.value) setPart(data, part, read.value);
    if (read.problem === null) continue;
    problems.push({ part, key, reason: read.problem });
    // Repaired or reset: written back so the next load is clean; a newer game's part is left alone.
    if (read.newer) continue;
    const failure = writePart(storage, part, partOf(data, part));
    if (failure) writeFailures.push(failure);
  }
  return { data, problems, writeFailures };
}

interface PartRead<P extends SavePart> {
  /** The part's data (settings with their invalid fields at the defaults), or null when unreadable. */
  value: PartValues[P] | null;
  /** Why the stored text was not taken as it is, or null. */
  problem: string | null;
  /** Written by a newer version of the game: never overwritten. */
  newer: boolean;
}

/** Reads one part's stored text (any version), never throwing. */
function readPart<P extends SavePart>(part: P, raw: string): PartRead<P> {
  const unreadable = (problem: string, newer = false): PartRead<P> => ({ value: null, problem, newer });
  let envelope: unknown;
  try {
    envelope = JSON.parse(raw);
  } catch (error) {
    return unreadable(`invalid JSON: ${(error as Error).message}`);
  }
  if (
    typeof envelope !== 'object' ||
    envelope === null ||
    !('version' in envelope) ||
    !('data' in envelope)
  ) {
    return unreadable('expected { version, data }');
  }
  const migrated = migratePart(part, envelope.version, envelope.data);
  if (!migrated.ok) return unreadable(migrated.reason, migrated.newer);
  if (part === 'settings') {
    const settings = readStampedSettings(migrated.data);
    return { value: settings.value as PartValues[P] | null, problem: settings.problem, newer: false };
  }
  const parsed = schemas[part as Exclude<SavePart, 'settings'>].safeParse(migrated.data);
  if (!parsed.success) return unreadable(describe(parsed.error));
  return { value: parsed.data as PartValues[P], problem: null, newer: false };
}

/** Why a storage refused a write, in words (a DOMException's name says which case it is). */
export function describeStorageError(error: unknown): string {
  const name = (error as { name?: unknown } | null)?.name;
  const message = (error as { message?: unknown } | null)?.message;
  if (name === 'QuotaExceededError')
    return "the browser's storage for this site is full (QuotaExceededError)";
  if (name === 'SecurityError') return 'the browser blocks storage for this site (SecurityError)';
  return `${typeof name === 'string' ? name : 'Error'}: ${typeof message === 'string' ? message : String(error)}`;
}

function writePart(storage: StorageLike, part: SavePart, value: unknown): WriteFailure | null {
  try {
    storage.setItem(SAVE_KEYS[part], JSON.stringify({ version: SAVE_VERSION, data: value }));
    return null;
  } catch (error) {
    // Storage full or disabled: the game still runs with what is in memory.
    return { part, key: SAVE_KEYS[part], reason: describeStorageError(error) };
  }
}

/**
 * Writes `parts` of `data`. Each is first read again from the storage and merged with ours (in
 * `data` too): another tab may have written since this one loaded. A part a newer version of the
 * game wrote is left as it is. Returns the parts that could not be written.
 */
export function saveParts(
  storage: StorageLike,
  data: SaveData,
  parts: readonly SavePart[] = PARTS,
): WriteFailure[] {
  const failures: WriteFailure[] = [];
  for (const part of PARTS.filter((p) => parts.includes(p))) {
    let raw: string | null = null;
    try {
      raw = storage.getItem(SAVE_KEYS[part]);
    } catch {
      // Unreadable now: nothing to merge; the write below says whether the storage works.
    }
    const stored = raw === null ? null : readPart(part, raw);
    if (stored?.newer) {
      failures.push({
        part,
        key: SAVE_KEYS[part],
        reason: `kept as a newer version of the game saved it: ${stored.problem}`,
      });
      continue;
    }
    if (stored?.value) setPart(data, part, mergePart(part, partOf(data, part), stored.value));
    const failure = writePart(storage, part, partOf(data, part));
    if (failure) failures.push(failure);
  }
  return failures;
}

export function saveAll(storage: StorageLike, data: SaveData): WriteFailure[] {
  return saveParts(storage, data);
}

/**
 * Takes in what another tab wrote under `key` (the `storage` event's key and new value): merged
 * into `data` as a write would. Returns the part that was merged, or null (not ours, removed, unreadable).
 */
export function mergeStoredPart(data: SaveData, key: string | null, raw: string | null): SavePart | null {
  const part = PARTS.find((p) => SAVE_KEYS[p] === key);
  if (!part || raw === null) return null;
  const stored = readPart(part, raw);
  if (!stored.value) return null;
  setPart(data, part, mergePart(part, partOf(data, part), stored.value));
  return part;
}

/**
 * Records a finished level: keeps the faster time, unlocks the next level.
 * Returns whether the time is a new best.
 */
export function recordCompletion(
  data: SaveData,
  levelId: string,
  seconds: number,
  nextLevelId?: string,
  ghost?: GhostTrack | null,
): boolean {
  const previous = data.bestTimes[levelId];
  const isBest = previous === undefined || seconds < previous;
  if (isBest) data.bestTimes[levelId] = seconds;
  if (isBest && ghost) data.ghosts[levelId] = ghost;
  if (nextLevelId && !data.progress.unlocked.includes(nextLevelId)) data.progress.unlocked.push(nextLevelId);
  return isBest;
}

/** A Map-backed StorageLike, for Node tests. */
export class MemoryStorage implements StorageLike {
  private readonly map = new Map<string, string>();
  getItem(key: string): string | null {
    return this.map.get(key) ?? null;
  }
  setItem(key: string, value: string): void {
    this.map.set(key, value);
  }
  removeItem(key: string): void {
    this.map.delete(key);
  }
}
