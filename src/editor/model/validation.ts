import { LevelError, parseLevel, type LevelData } from '../../game/levels';
import type { TargetId } from './levelDraft';

/** The first problem of a draft, on what it concerns: an element's field, the spawn, the level. */
export interface DraftProblem {
  target: TargetId;
  /** The field's path inside the target (`['size', 1]`); empty for the target as a whole. */
  field: (string | number)[];
  /** The path as parseLevel wrote it (`elements[3].size[1]`). */
  path: string;
  reason: string;
}

export type DraftCheck = { ok: true; level: LevelData } | { ok: false; problem: DraftProblem };

/** One step of a path as zod's toDotPath writes it: `.key`, `[3]` or `["odd key"]`. */
const PATH_STEP = /^(?:\.?([A-Za-z_$][\w$]*)|\[(\d+)\]|\[("(?:[^"\\]|\\.)*")\])/;

/** `elements[3].size[1]` → `['elements', 3, 'size', 1]`; null when the text is not such a path. */
export function parsePath(text: string): (string | number)[] | null {
  if (text === '' || text === '(root)') return [];
  const steps: (string | number)[] = [];
  let rest = text;
  while (rest.length > 0) {
    const match = PATH_STEP.exec(rest);
    if (!match) return null;
    if (match[1] !== undefined) steps.push(match[1]);
    else if (match[2] !== undefined) steps.push(Number(match[2]));
    else steps.push(JSON.parse(match[3]) as string);
    rest = rest.slice(match[0].length);
  }
  return steps;
}

/**
 * Where a LevelError's path points: `elements[3].size[1]` → element 3, field `size[1]`;
 * `spawn.position[1]` → the spawn; `elements` alone, `medals` or the root → the level.
 */
export function problemTarget(path: string): { target: TargetId; field: (string | number)[] } {
  const steps = parsePath(path) ?? [];
  const [head, second, ...rest] = steps;
  if (head === 'elements' && typeof second === 'number') return { target: second, field: rest };
  if (head === 'spawn' || head === 'goal') return { target: head, field: steps.slice(1) };
  return { target: 'level', field: steps };
}

/** Checks a draft with the game's own parseLevel: the level it loads as, or its first problem. */
export function checkDraft(draft: unknown, fileName: string): DraftCheck {
  try {
    return { ok: true, level: parseLevel(draft, fileName) };
  } catch (error) {
    if (!(error instanceof LevelError)) throw error;
    return { ok: false, problem: { ...problemTarget(error.path), path: error.path, reason: error.reason } };
  }
}
