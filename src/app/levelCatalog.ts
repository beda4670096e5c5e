import { LevelError, parseLevel, type LevelData } from '../game/levels';

/** One level file as the menus see it: parsed, or the reason it is broken. */
export interface LevelEntry {
  /** The level's id, or the file's base name when the file is broken. */
  id: string;
  fileName: string;
  name: string;
  level?: LevelData;
  error?: LevelError;
}

// Raw text, not JSON imports: a malformed file must become an error screen, not a build error.
const LEVEL_FILES = import.meta.glob('/levels/*.json', {
  query: '?raw',
  import: 'default',
  eager: true,
}) as Record<string, string>;

/** Turns any thrown value into a LevelError naming the file. */
export function toLevelError(error: unknown, fileName: string): LevelError {
  if (error instanceof LevelError) return error;
  return new LevelError(fileName, '(root)', (error as Error)?.message ?? String(error));
}

export function parseEntry(text: string, fileName: string): LevelEntry {
  const baseName = fileName.replace(/^.*\//, '').replace(/\.json$/, '');
  try {
    const level = parseLevel(text, fileName);
    return { id: level.id, fileName, name: level.name, level };
  } catch (error) {
    return { id: baseName, fileName, name: baseName, error: toLevelError(error, fileName) };
  }
}

/**
 * Every file in levels/, in file-name order (level-1, level-2, …): that order
 * is the order levels unlock in. Bundled at build time, so no fetch is needed.
 */
export class LevelCatalog {
  readonly entries: LevelEntry[];

  constructor(files: Record<string, string> = LEVEL_FILES) {
    this.entries = Object.keys(files)
      .sort((a, b) => a.localeCompare(b, 'en', { numeric: true }))
      .map((path) => parseEntry(files[path], path.replace(/^\//, '')));
  }

  find(id: string): LevelEntry | undefined {
    return this.entries.find((e) => e.id === id);
  }

  /** The level after `id` in unlock order, if any. */
  next(id: string): LevelEntry | undefined {
    const index = this.entries.findIndex((e) => e.id === id);
    return index >= 0 ? this.entries[index + 1] : undefined;
  }
}
