import { z } from 'zod';
import { ghostTrackSchema, type GhostTrack } from '../replay/ghost';

/**
 * Progress, best times and settings, persisted over a Storage-like interface
 * (localStorage in the browser, a Map in tests). Each part lives under its
 * own versioned key, so a corrupt part is reported and reset to its defaults
 * while the other parts load untouched; loading never throws.
 */
export const SAVE_VERSION = 1;
export const SAVE_KEYS = {
  progress: 'eoe.progress',
  bestTimes: 'eoe.bestTimes',
  settings: 'eoe.settings',
  ghosts: 'eoe.ghosts',
} as const;
export type SavePart = keyof typeof SAVE_KEYS;

/** The subset of the Web Storage API this module uses. */
export interface StorageLike {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
  removeItem(key: string): void;
}

const settingsSchema = z.strictObject({
  /** Whether R (the restart input) respawns at the last checkpoint. */
  restartFromCheckpoint: z.boolean(),
  musicVolume: z.number().min(0).max(1),
  sfxVolume: z.number().min(0).max(1),
  invertCameraY: z.boolean(),
  /** Pools' particle spacing (game/water/poolScene QUALITY_SPACING_SCALE); absent in older saves. */
  waterQuality: z.enum(['low', 'medium', 'high']).default('medium'),
  /** Show the translucent ghost of the best run on each level. */
  showGhost: z.boolean().default(true),
});
const progressSchema = z.strictObject({ unlocked: z.array(z.string().min(1)) });
const bestTimesSchema = z.record(z.string().min(1), z.number().finite().positive());
/** The ghost of each level's best run, by level id. */
const ghostsSchema = z.record(z.string().min(1), ghostTrackSchema);

export type GameSettings = z.output<typeof settingsSchema>;
export type Progress = z.output<typeof progressSchema>;
/** Seconds by level id. */
export type BestTimes = z.output<typeof bestTimesSchema>;
export type Ghosts = z.output<typeof ghostsSchema>;

export interface SaveData {
  progress: Progress;
  bestTimes: BestTimes;
  settings: GameSettings;
  ghosts: Ghosts;
}

export const DEFAULT_SETTINGS: GameSettings = {
  restartFromCheckpoint: true,
  musicVolume: 0.7,
  sfxVolume: 0.8,
  invertCameraY: false,
  waterQuality: 'medium',
  showGhost: true,
};

export function defaultSaveData(firstLevelId = 'level-1'): SaveData {
  return {
    progress: { unlocked: [firstLevelId] },
    bestTimes: {},
    settings: { ...DEFAULT_SETTINGS },
    ghosts: {},
  };
}

const schemas = {
  progress: progressSchema,
  bestTimes: bestTimesSchema,
  settings: settingsSchema,
  ghosts: ghostsSchema,
};

export interface SaveProblem {
  part: SavePart;
  key: string;
  reason: string;
}

export interface LoadedSave {
  data: SaveData;
  /** One entry per part that was unreadable and has been reset to its defaults. */
  problems: SaveProblem[];
}

function describe(error: z.ZodError): string {
  const issue = error.issues[0];
  return `${issue.path.join('.') || '(root)'}: ${issue.message}`;
}

/** Loads every part; a missing part silently takes its default, a corrupt one is reported and reset. */
export function loadSave(storage: StorageLike, firstLevelId = 'level-1'): LoadedSave {
  const defaults = defaultSaveData(firstLevelId);
  const data = defaultSaveData(firstLevelId);
  const problems: SaveProblem[] = [];
  for (const part of Object.keys(SAVE_KEYS) as SavePart[]) {
    const key = SAVE_KEYS[part];
    let raw: string | null;
    try {
      raw = storage.getItem(key);
    } catch (error) {
      problems.push({ part, key, reason: `storage unavailable: ${(error as Error).message}` });
      continue;
    }
    if (raw === null) continue;
    const reason = readPart(part, raw, data);
    if (reason !== null) {
      problems.push({ part, key, reason });
      (data as unknown as Record<SavePart, unknown>)[part] = defaults[part];
      writePart(storage, part, defaults[part]);
    }
  }
  return { data, problems };
}

/** Returns null when the part was read into `data`, else why not. */
function readPart(part: SavePart, raw: string, data: SaveData): string | null {
  let envelope: unknown;
  try {
    envelope = JSON.parse(raw);
  } catch (error) {
    return `invalid JSON: ${(error as Error).message}`;
  }
  if (
    typeof envelope !== 'object' ||
    envelope === null ||
    !('version' in envelope) ||
    !('data' in envelope)
  ) {
    return 'expected { version, data }';
  }
  if (envelope.version !== SAVE_VERSION) return `unsupported version ${String(envelope.version)}`;
  const parsed = schemas[part].safeParse(envelope.data);
  if (!parsed.success) return describe(parsed.error);
  (data as unknown as Record<SavePart, unknown>)[part] = parsed.data;
  return null;
}

function writePart(storage: StorageLike, part: SavePart, value: unknown): void {
  try {
    storage.setItem(SAVE_KEYS[part], JSON.stringify({ version: SAVE_VERSION, data: value }));
  } catch {
    // Storage full or disabled: the game still runs with what is in memory.
  }
}

export function saveAll(storage: StorageLike, data: SaveData): void {
  for (const part of Object.keys(SAVE_KEYS) as SavePart[]) writePart(storage, part, data[part]);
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

/** A Map-backed StorageLike, for Node and for browsers where localStorage is blocked. */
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
