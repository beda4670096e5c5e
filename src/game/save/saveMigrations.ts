import type { SavePart } from './saveData';

/**
 * The save format written now; every older one is migrated on reading.
 *
 * - Version 1 (the first release until issue 21): each part's data as it is. Its settings grew
 *   over time (4 fields, then waterQuality, showGhost, then the issue-9 fields) without a version
 *   change: the settings schema gives each missing field its default, so every shape loads.
 * - Version 2: the settings are `{ values, changedAt }`, with when each field was last changed
 *   (ms since 1970), so the changes of two tabs merge field by field (saveMerge.ts). The other
 *   parts are as in version 1.
 */
export const SAVE_VERSION = 2;

type Migration = Partial<Record<SavePart, (data: unknown) => unknown>>;

/** MIGRATIONS[v - 1] turns a part's data from version v into v + 1; a part it does not name is unchanged. */
export const MIGRATIONS: readonly Migration[] = [
  // 1 → 2: nothing is known about when a version-1 setting changed (0: older than any stamp).
  { settings: (data) => ({ values: data, changedAt: {} }) },
];

export type MigrationResult =
  | { ok: true; data: unknown }
  /** `newer`: written by a later version of the game, which this one must not overwrite. */
  | { ok: false; reason: string; newer: boolean };

/** A part's stored data at `version`, brought to SAVE_VERSION. */
export function migratePart(part: SavePart, version: unknown, data: unknown): MigrationResult {
  if (typeof version !== 'number' || !Number.isInteger(version) || version < 1)
    return { ok: false, reason: `unsupported version ${String(version)}`, newer: false };
  if (version > SAVE_VERSION)
    return {
      ok: false,
      reason: `unsupported version ${version} (a newer game's; this one reads up to ${SAVE_VERSION})`,
      newer: true,
    };
  let current = data;
  for (let v = version; v < SAVE_VERSION; v++) current = MIGRATIONS[v - 1][part]?.(current) ?? current;
  return { ok: true, data: current };
}
