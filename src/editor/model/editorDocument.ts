import type { LevelData } from '../../game/levels';
import type { Vec3 } from '../../core/vec';
import {
  changeOne,
  changeTargets,
  EditHistory,
  insertElements,
  removeElements,
  replaceLevel,
  type EditCommand,
  type TargetChange,
} from './editHistory';
import {
  getAtPath,
  getTarget,
  kindOf,
  LEVEL_EDITOR_SCHEMA,
  newElement,
  newLevelDraft,
  pasteCopies,
  setAtPath,
  setTarget,
  targetFields,
  withSpawnAbove,
  type DraftLevel,
  type EditorSchema,
  type TargetId,
} from './levelDraft';
import { restOn } from './proxyShapes';
import type { FieldEntry } from './schemaForm';
import {
  DEFAULT_GRID,
  nudgeStep,
  rotationStep,
  snappedDragDelta,
  snapPoint,
  type GridSettings,
} from './snapping';
import { moveValue, resizeValue, rotateValue, type Draft } from './transforms';
import { checkDraft, type DraftCheck } from './validation';

/** The name drafts are checked under (LevelError names it). */
const DRAFT_FILE = 'editor';

/** A drag under way: what moves, from what values, and where the grab began. */
interface Drag {
  grabbed: TargetId;
  start: { id: TargetId; value: Draft }[];
  from: Vec3;
  anchor: Vec3;
  moved: boolean;
}

/**
 * What the editor edits, with no screen: the draft and its undo history, the selection, the
 * clipboard, the grid, a drag's live preview and the status message. Every edit is one command
 * (undoable); the draft is checked by parseLevel (through `check`) whenever it is read after a
 * change. Pure: tested in Node.
 */
export class EditorDocument {
  readonly history: EditHistory;
  selection: TargetId[] = [];
  grid: GridSettings = { ...DEFAULT_GRID };
  /** The kind the next click places (`spawn`, `goal` or an element type), if any. */
  placing: string | null = null;
  message: { text: string; error: boolean } | null = null;
  private clipboard: Draft[] = [];
  private preview: DraftLevel | null = null;
  private drag: Drag | null = null;
  private savedJson: string | null = null;
  /** The store key this level was last saved as or opened from (null: never). */
  savedKey: string | null = null;
  private checked: { draft: DraftLevel; result: DraftCheck } | null = null;

  constructor(
    readonly schema: EditorSchema = LEVEL_EDITOR_SCHEMA,
    draft: DraftLevel = newLevelDraft(),
  ) {
    this.history = new EditHistory(draft);
  }

  /** The draft as shown: a drag's preview while one is under way. */
  get draft(): DraftLevel {
    return this.preview ?? this.history.draft;
  }

  /** parseLevel's verdict on the draft as shown (computed once per draft). */
  get check(): DraftCheck {
    const draft = this.draft;
    if (this.checked?.draft !== draft) this.checked = { draft, result: checkDraft(draft, DRAFT_FILE) };
    return this.checked.result;
  }

  /** Whether the draft differs from what was last saved or opened from the store. */
  get dirty(): boolean {
    return JSON.stringify(this.history.draft) !== this.savedJson;
  }

  markSaved(draft: DraftLevel = this.history.draft, key: string | null = this.savedKey): void {
    this.savedJson = JSON.stringify(draft);
    this.savedKey = key;
  }

  /**
   * Whether saving under `key` is safe: a key nothing holds, or the one this level came from.
   * Another saved level under the same id is never replaced unasked.
   */
  maySaveAs(key: string, taken: boolean): boolean {
    return !taken || this.savedKey === key;
  }

  fieldsOf(id: TargetId): FieldEntry[] {
    return targetFields(this.schema, this.draft, id);
  }

  say(text: string, error = false): void {
    this.message = text ? { text, error } : null;
  }

  /** The selection's targets that exist now, the level itself left out. */
  selectedTargets(): TargetId[] {
    return this.selection.filter((id) => id !== 'level' && getTarget(this.draft, id) !== undefined);
  }

  select(id: TargetId, additive: boolean): void {
    if (!additive) this.selection = [id];
    else if (this.selection.includes(id)) this.selection = this.selection.filter((s) => s !== id);
    else this.selection = [...this.selection, id];
  }

  apply(command: EditCommand | null): void {
    if (!command) return;
    this.preview = null;
    this.drag = null;
    this.history.execute(command);
    this.selection = [...command.selectAfter];
    this.message = null;
  }

  undo(): void {
    this.cancelDrag();
    const command = this.history.undo();
    if (command) this.selection = [...command.selectBefore];
  }

  redo(): void {
    this.cancelDrag();
    const command = this.history.redo();
    if (command) this.selection = [...command.selectAfter];
  }

  /** Another level (New, Open, Import, a link): one undoable step. `savedKey`: the store holds it so. */
  load(draft: DraftLevel, message: string, savedKey: string | null = null): void {
    this.apply(replaceLevel('Open', this.history.draft, draft));
    this.selection = [];
    if (savedKey !== null) this.markSaved(draft, savedKey);
    else this.savedKey = null;
    this.say(message);
  }

  /** A value typed into the panel, for the one selected target (none selected: the level's fields). */
  edit(path: (string | number)[], value: unknown): void {
    const id = this.selection.length === 1 ? this.selection[0] : this.selection.length === 0 ? 'level' : null;
    if (id === null) return;
    const before = getTarget(this.history.draft, id);
    if (!before || JSON.stringify(getAtPath(before, path)) === JSON.stringify(value)) return;
    const command = changeOne(
      `Edit ${path.join('.')}`,
      this.history.draft,
      id,
      setAtPath(before, path, value) as Draft,
    );
    const selection = this.selection;
    this.apply(command && { ...command, selectAfter: selection, selectBefore: selection });
  }

  /** Places `kind` where the click met the level (snapped): a new element, or the start or goal moved there. */
  place(kind: string, ground: Vec3): void {
    const point = snapPoint(ground, this.grid);
    const draft = this.history.draft;
    if (kind === 'spawn' || kind === 'goal') {
      const before = getTarget(draft, kind) as Draft;
      const fields = this.fieldsOf(kind);
      const position = (before.position as Vec3 | undefined) ?? point;
      const delta: Vec3 = [point[0] - position[0], point[1] - position[1], point[2] - position[2]];
      this.apply(
        changeOne(`Place ${kind}`, draft, kind, restOn(moveValue(before, fields, delta), fields, point[1])),
      );
      return;
    }
    const elementKind = kindOf(this.schema, kind);
    if (!elementKind) return;
    const element = restOn(newElement(this.schema, elementKind, point, draft), elementKind.fields, point[1]);
    this.apply(
      insertElements(`Place ${kind}`, [{ index: draft.elements.length, value: element }], this.selection),
    );
  }

  private transform(label: string, f: (value: Draft, fields: FieldEntry[]) => Draft): void {
    const changes: TargetChange[] = [];
    for (const id of this.selectedTargets()) {
      const before = getTarget(this.history.draft, id) as Draft;
      const after = f(before, this.fieldsOf(id));
      if (JSON.stringify(after) !== JSON.stringify(before)) changes.push({ target: id, before, after });
    }
    if (changes.length > 0) this.apply(changeTargets(label, changes, this.selection));
    else if (this.selectedTargets().length > 0) this.say(`${label}: nothing in the selection can do that`);
  }

  /** Moves the selection by grid steps (0.1 m each with the grid off). */
  nudge(steps: Vec3): void {
    const s = nudgeStep(this.grid);
    this.transform('Move', (v, fields) => moveValue(v, fields, [steps[0] * s, steps[1] * s, steps[2] * s]));
  }

  /** Turns the selection by rotation steps (quarter turns with the grid on, 15° off). */
  rotate(steps: number): void {
    this.transform('Rotate', (v, fields) => rotateValue(v, fields, steps * rotationStep(this.grid)));
  }

  resize(axis: 'horizontal' | 'vertical', steps: number): void {
    this.transform('Resize', (v, fields) => resizeValue(v, fields, axis, steps * nudgeStep(this.grid)));
  }

  deleteSelection(): void {
    const indices = this.selectedTargets().filter((id): id is number => typeof id === 'number');
    if (indices.length > 0) this.apply(removeElements('Delete', this.history.draft, indices));
    else if (this.selection.length > 0) this.say('The start and the goal stay: every level has one of each');
  }

  /** Copies the selected elements; returns how many. */
  copy(): number {
    const elements = this.selectedTargets()
      .filter((id): id is number => typeof id === 'number')
      .map((i) => structuredClone(this.draft.elements[i]));
    if (elements.length > 0) this.clipboard = elements;
    this.say(`${elements.length} element(s) copied`);
    return elements.length;
  }

  cut(): void {
    if (this.copy() > 0) this.deleteSelection();
  }

  /** Pastes the clipboard two steps away in x and z, with fresh ids; the next paste goes further. */
  paste(): void {
    if (this.clipboard.length === 0) return this.say('Nothing copied yet');
    const draft = this.history.draft;
    const step = 2 * nudgeStep(this.grid);
    const copies = pasteCopies(this.schema, draft, this.clipboard, [step, 0, step]);
    this.clipboard = copies.map((c) => structuredClone(c));
    const at = draft.elements.length;
    this.apply(
      insertElements(
        'Paste',
        copies.map((value, i) => ({ index: at + i, value })),
        this.selection,
      ),
    );
  }

  duplicate(): void {
    if (this.copy() > 0) this.paste();
  }

  /**
   * A press on `grabbed` at `from` (where the pointer's ray met it): the selection (with it) will
   * move together. Shift adds to or takes from the selection instead, and starts no drag.
   */
  beginDrag(grabbed: TargetId, from: Vec3, additive: boolean): void {
    if (additive) return this.select(grabbed, true);
    if (!this.selection.includes(grabbed)) this.selection = [grabbed];
    const start = this.selectedTargets().map((id) => ({
      id,
      value: getTarget(this.history.draft, id) as Draft,
    }));
    const grabbedValue = getTarget(this.history.draft, grabbed) as Draft;
    const anchor = (grabbedValue.position ?? grabbedValue.from ?? from) as Vec3;
    this.drag = { grabbed, start, from, anchor, moved: false };
  }

  /** The drag's pointer now meets the grab's plane at `at`: the preview moves, snapped (x and z). */
  dragTo(at: Vec3): void {
    const drag = this.drag;
    if (!drag) return;
    const delta = snappedDragDelta(drag.anchor, [at[0] - drag.from[0], 0, at[2] - drag.from[2]], this.grid);
    if (!drag.moved && delta[0] === 0 && delta[2] === 0) return;
    drag.moved = true;
    let preview = this.history.draft;
    for (const { id, value } of drag.start)
      preview = setTarget(preview, id, moveValue(value, this.fieldsOf(id), delta));
    this.preview = preview;
  }

  /** Ends a drag: one undoable move, or (it never moved) a click that selects the grabbed alone. */
  endDrag(): void {
    const drag = this.drag;
    const preview = this.preview;
    this.cancelDrag();
    if (!drag) return;
    if (!drag.moved || !preview) {
      this.selection = [drag.grabbed];
      return;
    }
    const changes = drag.start
      .map(({ id, value }) => ({ target: id, before: value, after: getTarget(preview, id) as Draft }))
      .filter((c) => JSON.stringify(c.before) !== JSON.stringify(c.after));
    if (changes.length > 0) this.apply(changeTargets('Move', changes, this.selection));
  }

  get dragging(): boolean {
    return this.drag !== null;
  }

  cancelDrag(): void {
    this.drag = null;
    this.preview = null;
  }

  /**
   * The level a play-test runs: the draft (its start moved above the selection `fromSelection`),
   * or why it cannot run (its problem's target is selected then).
   */
  playable(fromSelection: boolean): { ok: true; level: LevelData } | { ok: false; message: string } {
    let draft = this.history.draft;
    if (fromSelection) {
      const id = this.selectedTargets()[0];
      if (id === undefined) return { ok: false, message: 'Select where to start first' };
      const moved = withSpawnAbove(this.schema, draft, id);
      if (!moved) return { ok: false, message: 'The selection has no place to start on' };
      draft = moved;
    }
    const check = checkDraft(draft, DRAFT_FILE);
    if (check.ok) return { ok: true, level: check.level };
    this.selection = [check.problem.target];
    return { ok: false, message: `Cannot play: ${check.problem.path}: ${check.problem.reason}` };
  }
}
