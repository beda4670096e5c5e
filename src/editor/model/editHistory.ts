import { getTarget, setTarget, type DraftLevel, type TargetId } from './levelDraft';
import type { Draft } from './transforms';

/**
 * Edits as commands with `apply` and `revert` (Babylon Inspector, Godot): each takes a draft and
 * returns a new one, so undo never depends on what the draft object was, only on its content.
 * Each command also says what should be selected after it is applied or reverted.
 */
export interface EditCommand {
  readonly label: string;
  apply(draft: DraftLevel): DraftLevel;
  revert(draft: DraftLevel): DraftLevel;
  /** The selection once applied (what the edit made or changed). */
  readonly selectAfter: TargetId[];
  /** The selection once reverted. */
  readonly selectBefore: TargetId[];
}

export interface TargetChange {
  target: TargetId;
  before: Draft;
  after: Draft;
}

/** Replaces targets' values (a move, a turn, a field typed in the panel). */
export function changeTargets(label: string, changes: TargetChange[], selection?: TargetId[]): EditCommand {
  const targets = changes.map((c) => c.target);
  return {
    label,
    apply: (draft) => changes.reduce((d, c) => setTarget(d, c.target, c.after), draft),
    revert: (draft) => changes.reduceRight((d, c) => setTarget(d, c.target, c.before), draft),
    selectAfter: selection ?? targets,
    selectBefore: selection ?? targets,
  };
}

/** New elements, each at its index in the draft after the insert (ascending). */
export function insertElements(
  label: string,
  items: { index: number; value: Draft }[],
  selectBefore: TargetId[],
): EditCommand {
  const sorted = [...items].sort((a, b) => a.index - b.index);
  return {
    label,
    apply: (draft) => {
      const elements = draft.elements.slice();
      for (const item of sorted) elements.splice(item.index, 0, item.value);
      return { ...draft, elements };
    },
    revert: (draft) => {
      const elements = draft.elements.slice();
      for (const item of [...sorted].reverse()) elements.splice(item.index, 1);
      return { ...draft, elements };
    },
    selectAfter: sorted.map((i) => i.index),
    selectBefore,
  };
}

/** Removes elements (indices in the draft before the removal). */
export function removeElements(label: string, draft: DraftLevel, indices: number[]): EditCommand {
  const items = [...new Set(indices)]
    .filter((i) => i >= 0 && i < draft.elements.length)
    .sort((a, b) => a - b)
    .map((index) => ({ index, value: draft.elements[index] }));
  const insert = insertElements(label, items, []);
  return {
    label,
    apply: insert.revert,
    revert: insert.apply,
    selectAfter: [],
    selectBefore: items.map((i) => i.index),
  };
}

/** The whole level replaced (New, Open, Import): undo brings the one before back. */
export function replaceLevel(label: string, before: DraftLevel, after: DraftLevel): EditCommand {
  return { label, apply: () => after, revert: () => before, selectAfter: [], selectBefore: [] };
}

/** A change of one target from `draft` to `after` (null when nothing would change). */
export function changeOne(
  label: string,
  draft: DraftLevel,
  target: TargetId,
  after: Draft,
): EditCommand | null {
  const before = getTarget(draft, target);
  if (!before || JSON.stringify(before) === JSON.stringify(after)) return null;
  return changeTargets(label, [{ target, before, after }], [target]);
}

/** The undo and redo stacks over one draft. At most `limit` edits are kept. */
export class EditHistory {
  private readonly past: EditCommand[] = [];
  private readonly future: EditCommand[] = [];

  constructor(
    private current: DraftLevel,
    private readonly limit = 500,
  ) {}

  get draft(): DraftLevel {
    return this.current;
  }

  get canUndo(): boolean {
    return this.past.length > 0;
  }

  get canRedo(): boolean {
    return this.future.length > 0;
  }

  /** The label of the edit undo would take back. */
  get undoLabel(): string | undefined {
    return this.past.at(-1)?.label;
  }

  /** Applies an edit; redo's stack is dropped (a new branch). */
  execute(command: EditCommand): DraftLevel {
    this.current = command.apply(this.current);
    this.past.push(command);
    if (this.past.length > this.limit) this.past.shift();
    this.future.length = 0;
    return this.current;
  }

  undo(): EditCommand | undefined {
    const command = this.past.pop();
    if (!command) return undefined;
    this.current = command.revert(this.current);
    this.future.push(command);
    return command;
  }

  redo(): EditCommand | undefined {
    const command = this.future.pop();
    if (!command) return undefined;
    this.current = command.apply(this.current);
    this.past.push(command);
    return command;
  }

  /** Starts over on another level (opened, imported, new): nothing to undo. */
  reset(draft: DraftLevel): void {
    this.current = draft;
    this.past.length = 0;
    this.future.length = 0;
  }
}
