import { LevelError, parseLevel } from '../../game/levels';
import type { DraftLevel } from './levelDraft';
import { MAX_LEVEL_BYTES } from './shareLink';

export type ImportOutcome = { ok: true; draft: DraftLevel } | { ok: false; message: string };

/** `<id>.json`, or `level.json` while the draft has no usable id. */
export function exportFileName(draft: DraftLevel): string {
  const id = typeof draft.id === 'string' && /^[a-z0-9][a-z0-9-]*$/.test(draft.id) ? draft.id : 'level';
  return `${id}.json`;
}

/** The draft as a level file: the JSON the game's levels/ folder holds. */
export function exportText(draft: DraftLevel): string {
  return `${JSON.stringify(draft, null, 2)}\n`;
}

/**
 * A level file (or a link's level) taken in through the game's own parseLevel, after the size
 * check: over MAX_LEVEL_BYTES it is refused unread. The draft is the level as parseLevel returns
 * it (migrated, defaults filled in). A problem comes back as `file: path: reason`.
 */
export function importLevelText(text: string, byteLength: number, fileName: string): ImportOutcome {
  if (byteLength > MAX_LEVEL_BYTES)
    return {
      ok: false,
      message: `${fileName}: ${byteLength} bytes is over the limit of ${MAX_LEVEL_BYTES} bytes (1 MB)`,
    };
  try {
    return { ok: true, draft: parseLevel(text, fileName) as unknown as DraftLevel };
  } catch (error) {
    if (error instanceof LevelError) return { ok: false, message: error.message };
    return { ok: false, message: `${fileName}: ${(error as Error)?.message ?? String(error)}` };
  }
}
