import type { AbstractEngine } from '@babylonjs/core/Engines/abstractEngine';
import type { LevelData } from '../game/levels';
import type { Vec3 } from '../core/vec';
import { editorAction, type EditorAction } from './model/editorKeys';
import { EditorDocument } from './model/editorDocument';
import { getTarget, newLevelDraft, uniqueId, type DraftLevel, type TargetId } from './model/levelDraft';
import { storeKey, type CustomLevelStore } from './model/levelStore';
import { proxyOf } from './model/proxyShapes';
import type { GridSettings } from './model/snapping';
import {
  DEFAULT_CAMERA,
  focused,
  orbited,
  panned,
  toggledMode,
  zoomed,
  type CameraPose,
} from './model/cameraPose';
import { EditorScreen, type ToolbarAction } from './editorScreen';
import { EditorView } from './editorView';
import { downloadLevel, readLevelFile, shareUrl } from './levelFiles';
import { screenModelOf, viewTargets } from './screenModel';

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

/** A drag with the middle or right button, or the left on empty ground: the camera moves. */
interface CameraDrag {
  pointerId: number;
  x: number;
  y: number;
  orbit: boolean;
}

/**
 * The level editor on the page: the document (draft, undo history, selection, clipboard, grid:
 * model/editorDocument.ts) and the camera outlast the screen, so a play-test closes it and opens
 * it again where it was. This class turns pointer and key events into the document's edits and
 * redraws the view and the screen after each.
 */
export class LevelEditor {
  private readonly doc = new EditorDocument();
  private pose: CameraPose = structuredClone(DEFAULT_CAMERA);
  private shareLink: string | null = null;
  private openList: { source: string; label: string }[] | null = null;

  private host: EditorHost | null = null;
  private view: EditorView | null = null;
  private screen: EditorScreen | null = null;
  private dragPointer: number | null = null;
  private dragHeight = 0;
  private cameraDrag: CameraDrag | null = null;
  private readonly detach: (() => void)[] = [];

  /** Shows the editor on the host's canvas and overlay. */
  open(host: EditorHost): void {
    this.close();
    this.host = host;
    this.view = new EditorView(host.engine, this.pose);
    this.screen = new EditorScreen({
      toolbar: (action) => this.toolbar(action),
      setGridStep: (step) => this.change(() => (this.doc.grid = { ...this.doc.grid, step })),
      place: (kind) => this.change(() => (this.doc.placing = this.doc.placing === kind ? null : kind)),
      select: (id, additive) => this.change(() => this.doc.select(id, additive)),
      edit: (path, value) => this.change(() => this.doc.edit(path, value)),
      importFile: (file) => void this.importFile(file),
      openLevel: (source) => void this.openLevel(source),
    });
    this.screen.onProblemClick = () => {
      const check = this.doc.check;
      if (!check.ok) this.change(() => (this.doc.selection = [check.problem.target]));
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

  /** Takes the screen and the scene down; the document and the camera stay. */
  close(): void {
    for (const off of this.detach.splice(0)) off();
    this.doc.cancelDrag();
    this.dragPointer = null;
    this.cameraDrag = null;
    this.view?.dispose();
    this.view = null;
    this.screen = null;
    this.host = null;
  }

  render(): void {
    this.view?.render();
  }

  /** A level to edit (a shared link): replaces the draft as one undoable step. */
  load(draft: DraftLevel, message: string): void {
    this.change(() => this.doc.load(draft, message));
  }

  probe(): EditorProbe {
    const check = this.doc.check;
    const problem = check.ok ? null : check.problem;
    return {
      draft: structuredClone(this.doc.draft),
      selection: [...this.doc.selection],
      problem: problem && { path: problem.path, reason: problem.reason, target: problem.target },
      grid: { ...this.doc.grid },
      camera: structuredClone(this.pose),
      placing: this.doc.placing,
      dirty: this.doc.dirty,
      message: this.doc.message?.text ?? null,
      canUndo: this.doc.history.canUndo,
      canRedo: this.doc.history.canRedo,
    };
  }

  /** A world point on the canvas, CSS pixels from the page's top left (null while closed). */
  screenPoint(point: Vec3): { x: number; y: number } | null {
    if (!this.view || !this.host) return null;
    const rect = this.host.canvas.getBoundingClientRect();
    const p = this.view.screenPoint(point);
    return { x: rect.left + p.x, y: rect.top + p.y };
  }

  /** Runs a change of the document, then redraws; an edit makes an old share link stale. */
  private change(f: () => void): void {
    const before = this.doc.draft;
    f();
    if (this.doc.draft !== before) this.shareLink = null;
    this.refresh();
  }

  private say(text: string, error = false): void {
    this.change(() => this.doc.say(text, error));
  }

  private setPose(pose: CameraPose): void {
    this.pose = pose;
    this.view?.setPose(pose);
    this.refresh();
  }

  private run(action: EditorAction): void {
    const doc = this.doc;
    switch (action.kind) {
      case 'undo':
        return this.change(() => doc.undo());
      case 'redo':
        return this.change(() => doc.redo());
      case 'copy':
        return this.change(() => doc.copy());
      case 'cut':
        return this.change(() => doc.cut());
      case 'paste':
        return this.change(() => doc.paste());
      case 'duplicate':
        return this.change(() => doc.duplicate());
      case 'delete':
        return this.change(() => doc.deleteSelection());
      case 'selectAll':
        return this.change(() => (doc.selection = doc.draft.elements.map((_, i) => i)));
      case 'deselect':
        this.openList = null;
        return this.change(() => {
          doc.placing = null;
          doc.selection = [];
        });
      case 'save':
        return void this.save();
      case 'toggleGrid':
        return this.change(() => (doc.grid = { ...doc.grid, enabled: !doc.grid.enabled }));
      case 'toggleCamera':
        return this.setPose(toggledMode(this.pose));
      case 'focus': {
        const points = doc
          .selectedTargets()
          .map((id) => proxyOf(getTarget(doc.draft, id) ?? {}, doc.fieldsOf(id)).shapes[0]?.centre)
          .filter((p): p is Vec3 => p !== undefined);
        return this.setPose(focused(this.pose, points));
      }
      case 'play':
        return this.playTest(action.fromSelection);
      case 'nudge':
        return this.change(() => doc.nudge(action.steps));
      case 'rotate':
        return this.change(() => doc.rotate(action.steps));
      case 'resize':
        return this.change(() => doc.resize(action.axis, action.steps));
    }
  }

  private toolbar(action: ToolbarAction): void {
    switch (action) {
      case 'title':
        return this.host?.exit();
      case 'new':
        return void this.newLevel();
      case 'open':
        return void this.showOpenList();
      case 'save':
        return void this.save();
      case 'import':
        return this.screen?.chooseFile();
      case 'export':
        return this.say(`Exported ${downloadLevel(this.doc.history.draft)}`);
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
    const playable = this.doc.playable(fromSelection);
    if (playable.ok) this.host?.playTest(playable.level);
    else this.say(playable.message, true);
  }

  private async save(): Promise<void> {
    const host = this.host;
    if (!host) return;
    const draft = this.doc.history.draft;
    const key = storeKey(draft);
    this.say('Saving…');
    let taken: boolean;
    try {
      taken = (await host.store.load(key)) !== undefined;
    } catch (error) {
      return this.say(`Not saved: ${(error as Error).message}`, true);
    }
    if (!this.doc.maySaveAs(key, taken))
      return this.say(
        `Not saved: another saved level has the id "${key}"; give this one its own id first`,
        true,
      );
    const outcome = await host.store.save(draft);
    if (outcome.ok) {
      this.doc.markSaved(draft, outcome.key);
      this.say(`Saved as "${outcome.key}" in this browser`);
    } else {
      this.say(`Not saved: ${outcome.reason}. What was saved before is unchanged.`, true);
    }
  }

  /** A new level, with an id no saved level has (so that saving it replaces none). */
  private async newLevel(): Promise<void> {
    const taken = new Set<string>();
    try {
      for (const saved of (await this.host?.store.list()) ?? []) taken.add(saved.key);
    } catch {
      // Unreadable storage: the save will say so; the new level is made all the same.
    }
    const id = taken.has('my-level') ? uniqueId(taken, 'my-level') : 'my-level';
    this.load(newLevelDraft(id), 'A new level (Undo brings the last one back)');
  }

  private async importFile(file: File): Promise<void> {
    const outcome = await readLevelFile(file);
    if (outcome.ok) this.load(outcome.draft, `Imported ${file.name}`);
    else this.say(`Not imported: ${outcome.message}`, true);
  }

  private async makeShareLink(): Promise<void> {
    try {
      const link = await shareUrl(this.doc.history.draft);
      const copied = await navigator.clipboard?.writeText(link).then(
        () => true,
        () => false,
      );
      this.say(copied ? 'Link copied to the clipboard' : 'Link below: copy it to share the level');
      this.shareLink = link;
      this.refresh();
    } catch (error) {
      this.say(`No link: ${(error as Error).message}`, true);
    }
  }

  private async showOpenList(): Promise<void> {
    const host = this.host;
    if (!host || this.openList) {
      this.openList = null;
      return this.refresh();
    }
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
      this.change(() => this.doc.load(saved.draft, `Opened "${saved.name}"`, saved.key));
      return;
    }
    const shipped = host.shippedLevels().find((l) => `shipped:${l.id}` === source);
    if (!shipped) return;
    const copy = structuredClone(shipped.level) as unknown as DraftLevel;
    this.load(
      { ...copy, id: `my-${shipped.id}`, name: `${shipped.name} (copy)` },
      `Opened a copy of ${shipped.name}`,
    );
  }

  // ---- pointer and keys -------------------------------------------------------------------------

  private canvasPoint(event: PointerEvent | WheelEvent): [number, number] {
    const rect = (this.host as EditorHost).canvas.getBoundingClientRect();
    return [event.clientX - rect.left, event.clientY - rect.top];
  }

  private pointerDown(event: PointerEvent): void {
    const view = this.view;
    const host = this.host;
    if (!view || !host) return;
    const [x, y] = this.canvasPoint(event);
    const startCamera = (orbit: boolean) => {
      this.cameraDrag = { pointerId: event.pointerId, x, y, orbit };
      host.canvas.setPointerCapture?.(event.pointerId);
    };
    if (event.button !== 0) return startCamera(this.pose.mode === 'free' && event.button === 2);
    const hit = view.pick(x, y);
    const doc = this.doc;
    if (doc.placing) {
      const ground = hit?.point ?? view.groundPoint(x, y, 0);
      const kind = doc.placing;
      return this.change(() => {
        if (ground) doc.place(kind, ground);
        // Shift keeps placing the same kind.
        doc.placing = event.shiftKey ? kind : null;
      });
    }
    if (!hit) {
      if (!event.shiftKey) this.change(() => (doc.selection = []));
      return startCamera(false);
    }
    this.change(() => doc.beginDrag(hit.id, hit.point, event.shiftKey));
    if (!doc.dragging) return;
    this.dragPointer = event.pointerId;
    this.dragHeight = hit.point[1];
    host.canvas.setPointerCapture?.(event.pointerId);
  }

  private pointerMove(event: PointerEvent): void {
    const view = this.view;
    if (!view) return;
    const [x, y] = this.canvasPoint(event);
    const camera = this.cameraDrag;
    if (camera && event.pointerId === camera.pointerId) {
      const dx = x - camera.x;
      const dy = y - camera.y;
      camera.x = x;
      camera.y = y;
      const height = this.host?.canvas.clientHeight ?? 1;
      this.setPose(camera.orbit ? orbited(this.pose, dx, dy) : panned(this.pose, dx, dy, height));
      return;
    }
    if (event.pointerId !== this.dragPointer) return;
    // In the top view the ray is vertical, so the grab's height does not matter; in the free
    // camera the grabbed point stays on its horizontal plane.
    const at = view.groundPoint(x, y, this.dragHeight);
    if (at) this.change(() => this.doc.dragTo(at));
  }

  private pointerUp(event: PointerEvent): void {
    if (this.cameraDrag?.pointerId === event.pointerId) this.cameraDrag = null;
    if (event.pointerId !== this.dragPointer) return;
    this.dragPointer = null;
    this.change(() => this.doc.endDrag());
  }

  private wheel(event: WheelEvent): void {
    event.preventDefault();
    this.setPose(zoomed(this.pose, event.deltaY));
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
    if (this.view) {
      this.view.showGrid(this.doc.grid.step, true);
      this.view.sync(viewTargets(this.doc));
      // Drawn by the render loop (a scene drawn outside it submits to a swap-chain texture already gone).
      this.host?.requestDraw();
    }
    this.screen?.update(
      screenModelOf(this.doc, { camera: this.pose.mode, shareLink: this.shareLink, openList: this.openList }),
    );
  }
}
