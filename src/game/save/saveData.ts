import { z } from 'zod';
import { QUALITIES } from '../../core/quality';
import { ghostTrackSchema, type GhostTrack } from '../replay/ghost';
import { DEFAULT_KEY_BINDINGS, KEY_ACTIONS, RESERVED_KEYS, type KeyBindings } from './keyBindings';

/**
 * Progress, best times and settings, persisted over a Storage-like interface
 * (localStorage in the browser, a Map in tests). Each part lives under its
 * own versioned key, so a corrupt part is reported and reset to its defaults
 * while the other parts load untouched; loading never throws. Settings go one
 * step further: an invalid or unknown field is reported and only that field
 * takes its default, and a field missing from an older save takes its default.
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

const quality = z.enum(QUALITIES);
const volume = z.number().min(0).max(1);
const keyCode = z
  .string()
  .regex(/^[A-Za-z0-9]{1,24}$/)
  .refine((code) => !RESERVED_KEYS.has(code), 'reserved key');
const keyBindingsSchema = z
  .strictObject(
    Object.fromEntries(KEY_ACTIONS.map((a) => [a, keyCode.default(DEFAULT_KEY_BINDINGS[a])])) as Record<
      keyof KeyBindings,
      z.ZodDefault<typeof keyCode>
    >,
  )
  .refine((b) => new Set(Object.values(b)).size === KEY_ACTIONS.length, 'two actions share one key');

/**
 * Every field has a default, so a save written before a field existed still loads
 * (DEFAULT_SETTINGS is this schema applied to `{}`). The quality preset's fields are
 * described in settingsPresets.ts.
 */
const settingsSchema = z.strictObject({
  /** Whether R (the restart input) respawns at the last checkpoint. */
  restartFromCheckpoint: z.boolean().default(true),
  /** Every level open in the level select, finished or not (progress is still kept as it is). */
  unlockAllLevels: z.boolean().default(false),
  musicVolume: volume.default(0.7),
  sfxVolume: volume.default(0.8),
  invertCameraY: z.boolean().default(false),
  /** Pools' particle spacing (game/water/poolScene QUALITY_SPACING_SCALE); absent in older saves. */
  waterQuality: quality.default('medium'),
  /** Show the translucent ghost of the best run on each level. */
  showGhost: z.boolean().default(true),
  /** The last quality preset chosen; the fields below may differ from it when changed one by one. */
  graphicsQuality: quality.default('medium'),
  shadows: z.boolean().default(true),
  postProcess: z.boolean().default(true),
  trees: z.enum(['off', 'few', 'full']).default('full'),
  /** A screen-space water surface, or the particles as dots. */
  waterRender: z.enum(['surface', 'particles']).default('surface'),
  /** Multiplies how fast the camera turns and rises. */
  cameraSensitivity: z.number().min(0.25).max(4).default(1),
  /** Swaps the view turn directions. */
  invertCameraX: z.boolean().default(false),
  /** Fewer moving effects: no camera sway, shorter fades. */
  reducedMotion: z.boolean().default(false),
  keyBindings: keyBindingsSchema.default({ ...DEFAULT_KEY_BINDINGS }),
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

export const DEFAULT_SETTINGS: Readonly<GameSettings> = Object.freeze(settingsSchema.parse({}));

/** A fresh copy of the defaults (the key bindings are an object of their own). */
export function defaultSettings(): GameSettings {
  return { ...DEFAULT_SETTINGS, keyBindings: { ...DEFAULT_SETTINGS.keyBindings } };
}

export function defaultSaveData(firstLevelId = 'level-1'): SaveData {
  return {
    progress: { unlocked: [firstLevelId] },
    bestTimes: {},
    settings: defaultSettings(),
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
  /** One entry per part that was unreadable and has been reset to its defaults (or, for settings, whose invalid fields were). */
  problems: SaveProblem[];
}

function describe(error: z.ZodError): string {
  const issue = error.issues[0];
  return `${z.core.toDotPath(issue.path) || '(root)'}: ${issue.message}`;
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
    const problem = readPart(part, raw, data);
    if (problem !== null) {
      problems.push({ part, key, reason: problem.reason });
      // Settings repaired field by field are already in `data`; any other part is reset whole.
      if (!problem.repaired) (data as unknown as Record<SavePart, unknown>)[part] = defaults[part];
      writePart(storage, part, data[part]);
    }
  }
  return { data, problems };
}

interface PartProblem {
  reason: string;
  /** The part was read into `data` with its invalid fields at their defaults. */
  repaired: boolean;
}

/** Returns null when the part was read into `data`, else why not. */
function readPart(part: SavePart, raw: string, data: SaveData): PartProblem | null {
  const reason = (text: string): PartProblem => ({ reason: text, repaired: false });
  let envelope: unknown;
  try {
    envelope = JSON.parse(raw);
  } catch (error) {
    return reason(`invalid JSON: ${(error as Error).message}`);
  }
  if (
    typeof envelope !== 'object' ||
    envelope === null ||
    !('version' in envelope) ||
    !('data' in envelope)
  ) {
    return reason('expected { version, data }');
  }
  if (envelope.version !== SAVE_VERSION) return reason(`unsupported version ${String(envelope.version)}`);
  if (part === 'settings') return readSettings(envelope.data, data);
  const parsed = schemas[part].safeParse(envelope.data);
  if (!parsed.success) return reason(describe(parsed.error));
  (data as unknown as Record<SavePart, unknown>)[part] = parsed.data;
  return null;
}

/**
 * Settings are read field by field: each invalid or unknown field is dropped, so it takes its
 * default, and the valid ones are kept. Returns null when every field was valid, else a reason
 * naming the dropped fields (the caller then writes the repaired settings back).
 */
function readSettings(raw: unknown, data: SaveData): PartProblem | null {
  if (typeof raw !== 'object' || raw === null || Array.isArray(raw))
    return { reason: '(root): expected an object', repaired: false };
  const fields: Record<string, unknown> = { ...raw };
  const dropped: string[] = [];
  // Each pass drops at least one field, so this ends within the number of fields.
  for (let pass = 0; pass <= Object.keys(raw).length; pass++) {
    const parsed = settingsSchema.safeParse(fields);
    if (parsed.success) {
      data.settings = parsed.data;
      return dropped.length === 0
        ? null
        : { reason: `fields reset to their defaults: ${dropped.join('; ')}`, repaired: true };
    }
    for (const issue of parsed.error.issues) {
      const keys =
        issue.code === 'unrecognized_keys'
          ? issue.keys
          : issue.path.length > 0
            ? [String(issue.path[0])]
            : [];
      for (const key of keys) {
        if (!(key in fields)) continue;
        delete fields[key];
        dropped.push(
          `${z.core.toDotPath(issue.path.concat(issue.code === 'unrecognized_keys' ? [key] : []))}: ${issue.message}`,
        );
      }
    }
  }
  return { reason: '(root): unreadable settings', repaired: false };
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
