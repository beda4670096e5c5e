import type { AbstractEngine } from '@babylonjs/core/Engines/abstractEngine';
import type { LevelData } from '../game/levels';
import type { Vec3 } from '../core/vec';
import {
  changeOne,
  changeTargets,
  EditHistory,
  insertElements,
  removeElements,
  replaceLevel,
  type EditCommand,
  type TargetChange,
} from './model/editHistory';
import { editorAction, type EditorAction } from './model/editorKeys';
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
  type TargetId,
} from './model/levelDraft';
import { exportFileName, exportText, importLevelText } from './model/levelFile';
import type { CustomLevelStore } from './model/levelStore';
import { panelFields } from './model/panelModel';
import { proxyOf, restOn } from './model/proxyShapes';
import { encodeShareFragment, MAX_LEVEL_BYTES } from './model/shareLink';
import {
  DEFAULT_GRID,
  nudgeStep,
  rotationStep,
  snappedDragDelta,
  snapPoint,
  type GridSettings,
} from './model/snapping';
import { moveValue, resizeValue, rotateValue, type Draft } from './model/transforms';
import { checkDraft, type DraftCheck, type DraftProblem } from './model/validation';
import { EditorScreen, type EditorScreenModel, type ToolbarAction } from './editorScreen';
import { DEFAULT_CAMERA, EditorView, type CameraPose } from './editorView';

/** What the editor needs of the game around it (app/states/editorState.ts gives it). */
export interface EditorHost {
  readonly engine: AbstractEngine;
  readonly canvas: HTMLCanvasElement;
  readonly store: CustomLevelStore;
  /** Shows the editor's screen in the overlay. */
  show(screen: HTMLElement): void;
  /** Plays the level as it is now (the editor is closed meanwhile and opened again after). */
  playTest(level: LevelData): void;
  /** Back to the title. */
  exit(): void;
  /** The shipped levels, to open a copy of one. */
  shippedLevels(): { id: string; name: string; level: LevelData }[];
  /** Asks the render loop for a frame (test mode draws only when asked). */
  requestDraw(): void;
}

/** What tests read of the editor (window.eoe.editor(), docs/test-api.md). */
export interface EditorProbe {
  draft: DraftLevel;
  selection: TargetId[];
  problem: { path: string; reason: string; target: TargetId } | null;
  grid: GridSettings;
  camera: CameraPose;
  placing: string | null;
  dirty: boolean;
  message: string | null;
  canUndo: boolean;
  canRedo: boolean;
}

/** The name files and links are checked under (LevelError names it). */
const DRAFT_FILE = 'editor';

interface Drag {
  pointerId: number;
  /** What was clicked: a click that does not move selects it alone. */
  grabbed: TargetId;
  /** Targets being moved and their values when the drag began. */
  start: { id: TargetId; value: Draft }[];
  /** Where the grab began on the plane of the grab. */
  from: Vec3;
  /** The first target's handle when the drag began. */
  anchor: Vec3;
  height: number;
  moved: boolean;
}

interface CameraDrag {
  pointerId: number;
  x: number;
  y: number;
  orbit: boolean;
}

/**
 * The level editor: the draft and its undo history, the selection, the clipboard, the grid and
 * the camera live here and outlast the screen (a play-test closes it and opens it again where it
 * was). Every change goes through `commit`, which runs parseLevel on the result (the game's one
 * validator) and redraws what changed.
 */
export class LevelEditor {
  private readonly history = new EditHistory(newLevelDraft());
  /** A drag's live result, shown before it becomes one undoable move. */
  private preview: DraftLevel | null = null;
  private selection: TargetId[] = [];
  private clipboard: Draft[] = [];
  private grid: GridSettings = { ...DEFAULT_GRID };
  private pose: CameraPose = structuredClone(DEFAULT_CAMERA);
  private placing: string | null = null;
  private message: { text: string; error: boolean } | null = null;
  private savedJson: string | null = null;
  private check: DraftCheck;
  private shareLink: string | null = null;
  private openList: { source: string; label: string }[] | null = null;

  private host: EditorHost | null = null;
  private view: EditorView | null = null;
  private screen: EditorScreen | null = null;
  private drag: Drag | null = null;
  private cameraDrag: CameraDrag | null = null;
  private readonly detach: (() => void)[] = [];

  constructor() {
    this.check = checkDraft(this.history.draft, DRAFT_FILE);
  }

  get draft(): DraftLevel {
    return this.preview ?? this.history.draft;
  }

  /** Shows the editor on the host's canvas and overlay. */
  open(host: EditorHost): void {
    this.close();
    this.host = host;
    this.view = new EditorView(host.engine, this.pose);
    this.screen = new EditorScreen({
      toolbar: (action) => this.toolbar(action),
      setGridStep: (step) => {
        this.grid = { ...this.grid, step };
        this.refresh();
      },
      place: (kind) => {
        this.placing = this.placing === kind ? null : kind;
        this.refresh();
      },
      select: (id, additive) => this.select(id, additive),
      edit: (path, value) => this.editField(path, value),
      importFile: (file) => void this.importFile(file),
      openLevel: (source) => void this.openLevel(source),
    });
    this.screen.onProblemClick = () => {
      if (!this.check.ok) this.setSelection([this.check.problem.target]);
    };
    host.show(this.screen.root);
    // The keys are the editor's shortcuts, not a press of the first toolbar button.
    (document.activeElement as HTMLElement | null)?.blur?.();
    const canvas = host.canvas;
    const listen = <K extends keyof HTMLElementEventMap>(
      target: HTMLElement | Window,
      type: K,
      handler: (event: HTMLElementEventMap[K]) => void,
      options?: AddEventListenerOptions,
    ) => {
      target.addEventListener(type, handler as EventListener, options);
      this.detach.push(() => target.removeEventListener(type, handler as EventListener, options));
    };
    listen(canvas, 'pointerdown', (e) => this.pointerDown(e));
    listen(canvas, 'pointermove', (e) => this.pointerMove(e));
    listen(canvas, 'pointerup', (e) => this.pointerUp(e));
    listen(canvas, 'pointercancel', (e) => this.pointerUp(e));
    listen(canvas, 'wheel', (e) => this.wheel(e), { passive: false });
    listen(canvas, 'contextmenu', (e) => e.preventDefault());
    listen(window, 'keydown', (e) => this.keyDown(e));
    this.refresh();
  }

  /** Takes the screen and the scene down; the draft, history and selection stay. */
  close(): void {
    for (const off of this.detach.splice(0)) off();
    this.cancelDrag();
    this.view?.dispose();
    this.view = null;
    this.screen = null;
    this.host = null;
  }

  render(): void {
    this.view?.render();
  }

  /** A level to edit (a shared link, a file): replaces the draft as one undoable step. */
  load(draft: DraftLevel, message: string, saved = false): void {
    this.apply(replaceLevel('Open', this.history.draft, draft));
    this.selection = [];
    if (saved) this.savedJson = JSON.stringify(draft);
    this.say(message);
  }

  probe(): EditorProbe {
    const problem = this.check.ok ? null : this.check.problem;
    return {
      draft: structuredClone(this.draft),
      selection: [...this.selection],
      problem: problem && { path: problem.path, reason: problem.reason, target: problem.target },
      grid: { ...this.grid },
      camera: structuredClone(this.pose),
      placing: this.placing,
      dirty: this.dirty,
      message: this.message?.text ?? null,
      canUndo: this.history.canUndo,
      canRedo: this.history.canRedo,
    };
  }

  /** A world point on the canvas, CSS pixels from the page's top left (null while closed). */
  screenPoint(point: Vec3): { x: number; y: number } | null {
    if (!this.view || !this.host) return null;
    const rect = this.host.canvas.getBoundingClientRect();
    const p = this.view.screenPoint(point);
    return { x: rect.left + p.x, y: rect.top + p.y };
  }

  private get dirty(): boolean {
    return JSON.stringify(this.history.draft) !== this.savedJson;
  }

  // ---- edits ---------------------------------------------------------------------------------

  private apply(command: EditCommand | null): void {
    if (!command) return;
    this.preview = null;
    this.history.execute(command);
    this.selection = [...command.selectAfter];
    this.message = null;
    this.shareLink = null;
    this.refresh();
  }

  private fieldsOf(id: TargetId): ReturnType<typeof targetFields> {
    return targetFields(LEVEL_EDITOR_SCHEMA, this.draft, id);
  }

  /** The selection's targets that still exist, the level itself left out. */
  private selectedTargets(): TargetId[] {
    return this.selection.filter((id) => id !== 'level' && getTarget(this.draft, id) !== undefined);
  }

  private transformSelection(label: string, f: (value: Draft, id: TargetId) => Draft): void {
    const changes: TargetChange[] = [];
    for (const id of this.selectedTargets()) {
      const before = getTarget(this.history.draft, id) as Draft;
      const after = f(before, id);
      if (JSON.stringify(after) !== JSON.stringify(before)) changes.push({ target: id, before, after });
    }
    if (changes.length === 0) {
      if (this.selectedTargets().length > 0) this.say(`${label}: nothing in the selection can do that`);
      return;
    }
    this.apply(changeTargets(label, changes, this.selection));
  }

  private editField(path: (string | number)[], value: unknown): void {
    const id = this.selection.length === 1 ? this.selection[0] : this.selection.length === 0 ? 'level' : null;
    if (id === null) return;
    const before = getTarget(this.history.draft, id);
    if (!before) return;
    if (JSON.stringify(getAtPath(before, path)) === JSON.stringify(value)) return;
    const after = setAtPath(before, path, value) as Draft;
    const command = changeOne(`Edit ${path.join('.')}`, this.history.draft, id, after);
    this.apply(command && { ...command, selectAfter: this.selection, selectBefore: this.selection });
  }

  private placeAt(kind: string, ground: Vec3): void {
    const point = snapPoint(ground, this.grid);
    const draft = this.history.draft;
    if (kind === 'spawn' || kind === 'goal') {
      const before = getTarget(draft, kind) as Draft;
      const fields = this.fieldsOf(kind);
      const position = (before.position as Vec3 | undefined) ?? point;
      const delta: Vec3 = [point[0] - position[0], point[1] - position[1], point[2] - position[2]];
      const at = restOn(moveValue(before, fields, delta), fields, point[1]);
      this.apply(changeOne(`Place ${kind}`, draft, kind, at));
      return;
    }
    const elementKind = kindOf(LEVEL_EDITOR_SCHEMA, kind);
    if (!elementKind) return;
    const element = restOn(
      newElement(LEVEL_EDITOR_SCHEMA, elementKind, point, draft),
      elementKind.fields,
      point[1],
    );
    this.apply(
      insertElements(`Place ${kind}`, [{ index: draft.elements.length, value: element }], this.selection),
    );
  }

  private deleteSelection(): void {
    const indices = this.selectedTargets().filter((id): id is number => typeof id === 'number');
    if (indices.length === 0) {
      if (this.selection.length > 0)
        this.say('The start and the goal cannot be deleted: every level has one of each');
      return;
    }
    this.apply(removeElements('Delete', this.history.draft, indices));
  }

  private copySelection(): number {
    const elements = this.selectedTargets()
      .filter((id): id is number => typeof id === 'number')
      .map((i) => structuredClone(this.draft.elements[i]));
    if (elements.length > 0) this.clipboard = elements;
    return elements.length;
  }

  private paste(): void {
    if (this.clipboard.length === 0) return this.say('Nothing copied yet');
    const draft = this.history.draft;
    const step = nudgeStep(this.grid);
    const copies = pasteCopies(LEVEL_EDITOR_SCHEMA, draft, this.clipboard, [step * 2, 0, step * 2]);
    // The next paste lands one further step away.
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

  private select(id: TargetId, additive: boolean): void {
    if (!additive) return this.setSelection([id]);
    const has = this.selection.includes(id);
    this.setSelection(has ? this.selection.filter((s) => s !== id) : [...this.selection, id]);
  }

  private setSelection(selection: TargetId[]): void {
    this.selection = selection;
    this.refresh();
  }

  private run(action: EditorAction): void {
    const step = nudgeStep(this.grid);
    switch (action.kind) {
      case 'undo': {
        const command = this.history.undo();
        if (command) this.selection = [...command.selectBefore];
        this.preview = null;
        return this.refresh();
      }
      case 'redo': {
        const command = this.history.redo();
        if (command) this.selection = [...command.selectAfter];
        this.preview = null;
        return this.refresh();
      }
      case 'copy':
        return this.say(`${this.copySelection()} element(s) copied`);
      case 'cut':
        if (this.copySelection() > 0) this.deleteSelection();
        return;
      case 'paste':
        return this.paste();
      case 'duplicate':
        if (this.copySelection() > 0) this.paste();
        return;
      case 'delete':
        return this.deleteSelection();
      case 'selectAll':
        return this.setSelection(this.draft.elements.map((_, i) => i));
      case 'deselect':
        this.placing = null;
        this.openList = null;
        return this.setSelection([]);
      case 'save':
        return void this.save();
      case 'toggleGrid':
        this.grid = { ...this.grid, enabled: !this.grid.enabled };
        return this.refresh();
      case 'toggleCamera':
        this.pose = { ...this.pose, mode: this.pose.mode === 'top' ? 'free' : 'top' };
        this.view?.setPose(this.pose);
        return this.refresh();
      case 'focus':
        return this.focusSelection();
      case 'play':
        return this.playTest(action.fromSelection);
      case 'nudge':
        return this.transformSelection('Move', (v, id) =>
          moveValue(v, this.fieldsOf(id), [
            action.steps[0] * step,
            action.steps[1] * step,
            action.steps[2] * step,
          ]),
        );
      case 'rotate':
        return this.transformSelection('Rotate', (v, id) =>
          rotateValue(v, this.fieldsOf(id), action.steps * rotationStep(this.grid)),
        );
      case 'resize':
        return this.transformSelection('Resize', (v, id) =>
          resizeValue(v, this.fieldsOf(id), action.axis, action.steps * step),
        );
    }
  }

  private toolbar(action: ToolbarAction): void {
    switch (action) {
      case 'title':
        return this.host?.exit();
      case 'new':
        return this.load(newLevelDraft(), 'A new level (Undo brings the last one back)');
      case 'open':
        return void this.showOpenList();
      case 'save':
        return void this.save();
      case 'import':
        return this.screen?.chooseFile();
      case 'export':
        return this.exportFile();
      case 'share':
        return void this.makeShareLink();
      case 'undo':
      case 'redo':
        return this.run({ kind: action });
      case 'grid':
        return this.run({ kind: 'toggleGrid' });
      case 'camera':
        return this.run({ kind: 'toggleCamera' });
      case 'play':
        return this.playTest(false);
      case 'playHere':
        return this.playTest(true);
    }
  }

  // ---- play, keep, share ----------------------------------------------------------------------

  private playTest(fromSelection: boolean): void {
    let draft = this.history.draft;
    if (fromSelection) {
      const id = this.selectedTargets()[0];
      if (id === undefined) return this.say('Select where to start first');
      const moved = withSpawnAbove(LEVEL_EDITOR_SCHEMA, draft, id);
      if (!moved) return this.say('The selection has no place to start on');
      draft = moved;
    }
    const check = checkDraft(draft, DRAFT_FILE);
    if (!check.ok) {
      this.selection = [check.problem.target];
      this.say(`Cannot play: ${check.problem.path}: ${check.problem.reason}`, true);
      return;
    }
    this.host?.playTest(check.level);
  }

  private async save(): Promise<void> {
    const host = this.host;
    if (!host) return;
    const draft = this.history.draft;
    this.say('Saving…');
    const outcome = await host.store.save(draft);
    if (outcome.ok) {
      this.savedJson = JSON.stringify(draft);
      this.say(`Saved as "${outcome.key}" in this browser`);
    } else {
      this.say(`Not saved: ${outcome.reason}. What was saved before is unchanged.`, true);
    }
  }

  private exportFile(): void {
    const draft = this.history.draft;
    const blob = new Blob([exportText(draft)], { type: 'application/json' });
    const url = URL.createObjectURL(blob);
    const link = document.createElement('a');
    link.href = url;
    link.download = exportFileName(draft);
    document.body.append(link);
    link.click();
    link.remove();
    setTimeout(() => URL.revokeObjectURL(url), 10_000);
    this.say(`Exported ${link.download}`);
  }

  private async importFile(file: File): Promise<void> {
    // Over the limit the file is refused unread (importLevelText says why).
    const text = file.size > MAX_LEVEL_BYTES ? '' : await file.text();
    const outcome = importLevelText(text, file.size, file.name);
    if (!outcome.ok) return this.say(`Not imported: ${outcome.message}`, true);
    this.load(outcome.draft, `Imported ${file.name}`);
  }

  private async makeShareLink(): Promise<void> {
    try {
      const fragment = await encodeShareFragment(this.history.draft);
      this.shareLink = `${location.origin}${location.pathname}${fragment}`;
      const copied = await navigator.clipboard?.writeText(this.shareLink).then(
        () => true,
        () => false,
      );
      this.say(copied ? 'Link copied to the clipboard' : 'Link below: copy it to share the level');
    } catch (error) {
      this.say(`No link: ${(error as Error).message}`, true);
    }
  }

  private async showOpenList(): Promise<void> {
    if (this.openList) {
      this.openList = null;
      return this.refresh();
    }
    const host = this.host;
    if (!host) return;
    const list: { source: string; label: string }[] = [];
    try {
      for (const saved of await host.store.list())
        list.push({ source: `my:${saved.key}`, label: `${saved.name} (mine)` });
    } catch (error) {
      this.say(`Saved levels cannot be read: ${(error as Error).message}`, true);
    }
    for (const level of host.shippedLevels())
      list.push({ source: `shipped:${level.id}`, label: `${level.name} (a copy)` });
    this.openList = list;
    this.refresh();
  }

  private async openLevel(source: string): Promise<void> {
    const host = this.host;
    if (!host) return;
    this.openList = null;
    if (source.startsWith('my:')) {
      const saved = await host.store.load(source.slice(3));
      if (!saved) return this.say('That level is no longer saved', true);
      this.load(saved.draft, `Opened "${saved.name}"`, true);
    } else {
      const shipped = host.shippedLevels().find((l) => `shipped:${l.id}` === source);
      if (!shipped) return;
      const copy = structuredClone(shipped.level) as unknown as DraftLevel;
      this.load(
        { ...copy, id: `my-${shipped.id}`, name: `${shipped.name} (copy)` },
        `Opened a copy of ${shipped.name}`,
      );
    }
  }

  private say(text: string, error = false): void {
    this.message = text ? { text, error } : null;
    this.refresh();
  }

  // ---- pointer and keys -------------------------------------------------------------------------

  private canvasPoint(event: PointerEvent | WheelEvent): [number, number] {
    const rect = (this.host as EditorHost).canvas.getBoundingClientRect();
    return [event.clientX - rect.left, event.clientY - rect.top];
  }

  private pointerDown(event: PointerEvent): void {
    const view = this.view;
    if (!view || !this.host) return;
    const [x, y] = this.canvasPoint(event);
    if (event.button !== 0) {
      this.cameraDrag = {
        pointerId: event.pointerId,
        x,
        y,
        orbit: this.pose.mode === 'free' && event.button === 2,
      };
      this.host.canvas.setPointerCapture?.(event.pointerId);
      return;
    }
    const hit = view.pick(x, y);
    if (this.placing) {
      const ground = hit?.point ?? view.groundPoint(x, y, 0);
      if (ground) this.placeAt(this.placing, ground);
      if (!event.shiftKey) this.placing = null;
      return this.refresh();
    }
    if (!hit) {
      if (!event.shiftKey) this.selection = [];
      this.cameraDrag = { pointerId: event.pointerId, x, y, orbit: false };
      this.host.canvas.setPointerCapture?.(event.pointerId);
      return this.refresh();
    }
    if (event.shiftKey) return this.select(hit.id, true);
    if (!this.selection.includes(hit.id)) this.selection = [hit.id];
    const start = this.selectedTargets().map((id) => ({
      id,
      value: getTarget(this.history.draft, id) as Draft,
    }));
    const anchorValue = getTarget(this.history.draft, hit.id) as Draft;
    const anchor = proxyOf(anchorValue, this.fieldsOf(hit.id)).shapes[0]?.centre ?? hit.point;
    const anchorPoint = (anchorValue.position ?? anchorValue.from ?? anchor) as Vec3;
    this.drag = {
      pointerId: event.pointerId,
      grabbed: hit.id,
      start,
      from: hit.point,
      anchor: anchorPoint,
      height: hit.point[1],
      moved: false,
    };
    this.host.canvas.setPointerCapture?.(event.pointerId);
    this.refresh();
  }

  private pointerMove(event: PointerEvent): void {
    const view = this.view;
    if (!view) return;
    const [x, y] = this.canvasPoint(event);
    if (this.cameraDrag && event.pointerId === this.cameraDrag.pointerId) {
      const dx = x - this.cameraDrag.x;
      const dy = y - this.cameraDrag.y;
      this.cameraDrag.x = x;
      this.cameraDrag.y = y;
      this.moveCamera(dx, dy, this.cameraDrag.orbit);
      return;
    }
    const drag = this.drag;
    if (!drag || event.pointerId !== drag.pointerId) return;
    const at = view.groundPoint(x, y, drag.height);
    if (!at) return;
    const raw: Vec3 = [at[0] - drag.from[0], 0, at[2] - drag.from[2]];
    const delta = snappedDragDelta(drag.anchor, raw, this.grid);
    if (!drag.moved && Math.hypot(delta[0], delta[2]) === 0) return;
    drag.moved = true;
    let preview = this.history.draft;
    for (const { id, value } of drag.start)
      preview = setTarget(preview, id, moveValue(value, this.fieldsOf(id), delta));
    this.preview = preview;
    this.refresh();
  }

  private pointerUp(event: PointerEvent): void {
    if (this.cameraDrag?.pointerId === event.pointerId) this.cameraDrag = null;
    const drag = this.drag;
    if (!drag || drag.pointerId !== event.pointerId) return;
    this.drag = null;
    const preview = this.preview;
    this.preview = null;
    if (!drag.moved || !preview) {
      this.selection = [drag.grabbed];
      return this.refresh();
    }
    const changes = drag.start
      .map(({ id, value }) => ({ target: id, before: value, after: getTarget(preview, id) as Draft }))
      .filter((c) => JSON.stringify(c.before) !== JSON.stringify(c.after));
    if (changes.length > 0) this.apply(changeTargets('Move', changes, this.selection));
    else this.refresh();
  }

  private cancelDrag(): void {
    this.drag = null;
    this.cameraDrag = null;
    this.preview = null;
  }

  private wheel(event: WheelEvent): void {
    event.preventDefault();
    const factor = Math.exp(Math.sign(event.deltaY) * 0.12);
    this.pose = { ...this.pose, distance: Math.min(400, Math.max(2, this.pose.distance * factor)) };
    this.view?.setPose(this.pose);
    this.refresh();
  }

  /** A camera drag: right button orbits the free camera; otherwise the view pans. */
  private moveCamera(dx: number, dy: number, orbit: boolean): void {
    const pose = this.pose;
    if (orbit) {
      this.pose = {
        ...pose,
        alpha: pose.alpha - dx * 0.01,
        beta: Math.min(Math.PI / 2 - 0.05, Math.max(0.05, pose.beta - dy * 0.01)),
      };
    } else {
      const canvas = this.host?.canvas;
      const metresPerPixel =
        (pose.mode === 'top' ? pose.distance : pose.distance * 0.8) / Math.max(1, canvas?.clientHeight ?? 1);
      // Top view: +x right, +z up on screen; free camera: along the view's own right and forward.
      const heading = pose.mode === 'top' ? -Math.PI / 2 : pose.alpha;
      const right: Vec3 = [-Math.sin(heading), 0, Math.cos(heading)];
      const forward: Vec3 = [-Math.cos(heading), 0, -Math.sin(heading)];
      const t = pose.target;
      this.pose = {
        ...pose,
        target: [
          t[0] - (right[0] * dx - forward[0] * dy) * metresPerPixel,
          t[1],
          t[2] - (right[2] * dx - forward[2] * dy) * metresPerPixel,
        ],
      };
    }
    this.view?.setPose(this.pose);
    this.host?.requestDraw();
  }

  private focusSelection(): void {
    const points = this.selectedTargets()
      .map((id) => proxyOf(getTarget(this.draft, id) as Draft, this.fieldsOf(id)).shapes[0]?.centre)
      .filter((p): p is Vec3 => p !== undefined);
    if (points.length === 0) return;
    const centre: Vec3 = [0, 1, 2].map((i) => points.reduce((s, p) => s + p[i], 0) / points.length) as Vec3;
    this.pose = { ...this.pose, target: centre };
    this.view?.setPose(this.pose);
    this.refresh();
  }

  private keyDown(event: KeyboardEvent): void {
    const target = event.target as HTMLElement | null;
    const typing =
      target instanceof HTMLTextAreaElement ||
      target instanceof HTMLSelectElement ||
      (target instanceof HTMLInputElement && target.type !== 'checkbox');
    const action = editorAction(event);
    if (typing) {
      // In a field, the editor's keys are Escape, save and undo/redo: the field is committed first
      // (its change event), so undo takes back what was just typed.
      const global = action?.kind === 'save' || action?.kind === 'undo' || action?.kind === 'redo';
      if (event.code === 'Escape' || global) target.blur();
      if (!global) return;
    }
    if (!action) return;
    event.preventDefault();
    this.run(action);
  }

  // ---- drawing ---------------------------------------------------------------------------------

  private refresh(): void {
    const draft = this.draft;
    this.check = checkDraft(draft, DRAFT_FILE);
    const problem = this.check.ok ? null : this.check.problem;
    const selected = new Set(this.selection.map(String));
    const targets: { id: TargetId; type: string }[] = [
      { id: 'spawn', type: 'spawn' },
      { id: 'goal', type: 'goal' },
      ...draft.elements.map((e, i) => ({
        id: i as TargetId,
        type: String(e[LEVEL_EDITOR_SCHEMA.discriminator]),
      })),
    ];
    if (this.view) {
      this.view.showGrid(this.grid.step, true);
      this.view.sync(
        targets.map(({ id, type }) => ({
          id,
          type,
          surface: stringField(getTarget(draft, id), 'surface'),
          proxy: proxyOf(getTarget(draft, id) ?? {}, this.fieldsOf(id)),
          state: { selected: selected.has(String(id)), error: problem?.target === id },
        })),
      );
      // Drawn by the render loop (a scene drawn outside it submits to a swap-chain texture already gone).
      this.host?.requestDraw();
    }
    this.screen?.update(this.screenModel(targets, problem));
  }

  private screenModel(
    targets: { id: TargetId; type: string }[],
    problem: DraftProblem | null,
  ): EditorScreenModel {
    const draft = this.draft;
    const single =
      this.selection.length === 1 ? this.selection[0] : this.selection.length === 0 ? 'level' : null;
    const label = (id: TargetId, type: string): string => {
      if (id === 'spawn') return 'Start';
      if (id === 'goal') return 'Goal';
      const element = draft.elements[id as number];
      return `${id} · ${type}${typeof element?.id === 'string' ? ` ${element.id}` : ''}`;
    };
    const value = single === null ? undefined : getTarget(draft, single);
    const fieldProblem = problem && single !== null && problem.target === single ? problem : undefined;
    return {
      kinds: LEVEL_EDITOR_SCHEMA.kinds.map((k) => k.type),
      placing: this.placing,
      outline: targets.map(({ id, type }) => ({
        id,
        label: label(id, type),
        selected: this.selection.includes(id),
        error: problem?.target === id,
      })),
      panelTitle:
        single === null
          ? `${this.selection.length} selected`
          : single === 'level'
            ? 'Level'
            : label(single, targets.find((t) => t.id === single)?.type ?? ''),
      panelTarget: String(single),
      rows: single !== null && value ? panelFields(this.fieldsOf(single), value, fieldProblem) : null,
      panelNote:
        single === null
          ? 'Arrows move, R turns, [ ] resize, Delete deletes them all.'
          : problem && problem.target === single && problem.field.length === 0
            ? problem.reason
            : '',
      problem: problem ? `${problem.path}: ${problem.reason}` : null,
      message: this.message,
      canUndo: this.history.canUndo,
      canRedo: this.history.canRedo,
      grid: this.grid,
      camera: this.pose.mode,
      dirty: this.dirty,
      shareLink: this.shareLink,
      openList: this.openList,
    };
  }
}

function stringField(value: Draft | undefined, key: string): string | undefined {
  const v = value?.[key];
  return typeof v === 'string' ? v : undefined;
}
