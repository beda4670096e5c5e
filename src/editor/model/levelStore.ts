import { createStore, del, get, set, values, type UseStore } from 'idb-keyval';
import { z } from 'zod';
import type { DraftLevel } from './levelDraft';

/** One level kept in the browser (IndexedDB), under its id. */
export interface SavedLevel {
  key: string;
  name: string;
  /** ms since 1970. */
  savedAt: number;
  draft: DraftLevel;
}

export type SaveOutcome = { ok: true; key: string } | { ok: false; reason: string };

/** What the store needs of IndexedDB (idb-keyval's calls), so tests can put a failing one in. */
export interface KeyValueBackend {
  get(key: string): Promise<unknown>;
  set(key: string, value: unknown): Promise<void>;
  del(key: string): Promise<void>;
  values(): Promise<unknown[]>;
}

/** idb-keyval over the database `eoe-levels`, object store `levels`. */
export function indexedDbBackend(): KeyValueBackend {
  let store: UseStore | undefined;
  const use = () => (store ??= createStore('eoe-levels', 'levels'));
  return {
    get: (key) => get(key, use()),
    set: (key, value) => set(key, value, use()),
    del: (key) => del(key, use()),
    values: () => values(use()),
  };
}

const savedLevelSchema = z.object({
  key: z.string().min(1),
  name: z.string(),
  savedAt: z.number(),
  draft: z.looseObject({ elements: z.array(z.record(z.string(), z.unknown())) }),
});

/** The key a draft is kept under: its id, or `untitled` while it has none. */
export function storeKey(draft: DraftLevel): string {
  return typeof draft.id === 'string' && draft.id.length > 0 ? draft.id : 'untitled';
}

/**
 * The player's own levels. A write either lands whole or not at all (one IndexedDB transaction),
 * so a failed save leaves what was saved before as it was; `save` reports the failure instead of
 * throwing. A record that does not read back as a level is skipped by `list`, not deleted.
 */
export class CustomLevelStore {
  constructor(private readonly backend: KeyValueBackend = indexedDbBackend()) {}

  async save(draft: DraftLevel, now = Date.now()): Promise<SaveOutcome> {
    const key = storeKey(draft);
    const record: SavedLevel = {
      key,
      name: typeof draft.name === 'string' && draft.name ? draft.name : key,
      savedAt: now,
      draft: structuredClone(draft),
    };
    try {
      await this.backend.set(key, record);
      return { ok: true, key };
    } catch (error) {
      return { ok: false, reason: (error as Error)?.message || String(error) };
    }
  }

  /** Every readable record, by name. Throws when IndexedDB itself cannot be opened. */
  async list(): Promise<SavedLevel[]> {
    const records = await this.backend.values();
    return records
      .map((r) => savedLevelSchema.safeParse(r))
      .filter((r) => r.success)
      .map((r) => r.data as SavedLevel)
      .sort((a, b) => a.name.localeCompare(b.name) || a.key.localeCompare(b.key));
  }

  async load(key: string): Promise<SavedLevel | undefined> {
    const parsed = savedLevelSchema.safeParse(await this.backend.get(key));
    return parsed.success ? (parsed.data as SavedLevel) : undefined;
  }

  remove(key: string): Promise<void> {
    return this.backend.del(key);
  }
}

/** The key of a custom level's best time and ghost in the save data (apart from the shipped levels'). */
export function customProgressId(levelId: string): string {
  return `custom:${levelId}`;
}
