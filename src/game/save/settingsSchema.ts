import { z } from 'zod';
import { QUALITIES, WATER_QUALITIES } from '../../core/quality';
import { DEFAULT_KEY_BINDINGS, KEY_ACTIONS, RESERVED_KEYS, type KeyBindings } from './keyBindings';
import type { StampedSettings } from './saveMerge';

/** The settings part of the save (saveData.ts): its schema, defaults and field-by-field reading. */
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
  /** Pools' particle spacing (game/water/poolScene QUALITY_SPACING_SCALE, or `auto`); absent in older saves. */
  waterQuality: z.enum(WATER_QUALITIES).default('auto'),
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
export type GameSettings = z.output<typeof settingsSchema>;
/** When each setting was last changed, ms since 1970; a field not named was never changed (0). */
export type SettingsStamps = Partial<Record<keyof GameSettings, number>>;

export const DEFAULT_SETTINGS: Readonly<GameSettings> = Object.freeze(settingsSchema.parse({}));

/** A fresh copy of the defaults (the key bindings are an object of their own). */
export function defaultSettings(): GameSettings {
  return { ...DEFAULT_SETTINGS, keyBindings: { ...DEFAULT_SETTINGS.keyBindings } };
}

interface SettingsRead {
  /** The settings with their invalid fields at the defaults, or null when unreadable. */
  value: StampedSettings | null;
  /** Why the stored settings were not taken as they are, or null. */
  problem: string | null;
}

function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

/**
 * Settings (`{ values, changedAt }`) are read field by field: each invalid or unknown field is
 * dropped, so it takes its default (and loses its stamp), and the valid ones are kept. The
 * problem names the dropped fields (the caller then writes the repaired settings back).
 */
export function readStampedSettings(raw: unknown): SettingsRead {
  const unreadable = (problem: string): SettingsRead => ({ value: null, problem });
  if (!isRecord(raw) || !isRecord(raw.values)) return unreadable('(root): expected an object');
  const values = readSettingsValues(raw.values);
  if (!values) return unreadable('(root): unreadable settings');
  const { settings, dropped, droppedFields } = values;
  const changedAt: SettingsStamps = {};
  if (raw.changedAt !== undefined && !isRecord(raw.changedAt)) dropped.push('changedAt: expected an object');
  for (const [field, stamp] of Object.entries(isRecord(raw.changedAt) ? raw.changedAt : {})) {
    // A field reset to its default keeps no stamp: any tab's own value is newer.
    if (droppedFields.has(field)) continue;
    if (field in settings && typeof stamp === 'number' && Number.isFinite(stamp) && stamp >= 0)
      changedAt[field as keyof GameSettings] = stamp;
    else dropped.push(`changedAt.${field}: expected the time a setting changed`);
  }
  return {
    value: { values: settings, changedAt },
    problem: dropped.length === 0 ? null : `fields reset to their defaults: ${dropped.join('; ')}`,
  };
}

/** The settings with every invalid field dropped (so at its default), and what was dropped. */
function readSettingsValues(
  raw: Record<string, unknown>,
): { settings: GameSettings; dropped: string[]; droppedFields: Set<string> } | null {
  const fields: Record<string, unknown> = { ...raw };
  const dropped: string[] = [];
  const droppedFields = new Set<string>();
  // Each pass drops at least one field, so this ends within the number of fields.
  for (let pass = 0; pass <= Object.keys(raw).length; pass++) {
    const parsed = settingsSchema.safeParse(fields);
    if (parsed.success) return { settings: parsed.data, dropped, droppedFields };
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
        droppedFields.add(key);
        dropped.push(
          `${z.core.toDotPath(issue.path.concat(issue.code === 'unrecognized_keys' ? [key] : []))}: ${issue.message}`,
        );
      }
    }
  }
  return null;
}
