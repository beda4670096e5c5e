import './editor.css';
import { h } from '../ui/dom';
import { GRID_STEPS } from './model/snapping';
import type { PanelField } from './model/panelModel';
import { pathKey, propertiesForm, type FieldEdit } from './propertiesPanel';
import type { TargetId } from './model/levelDraft';
import type { CameraMode } from './model/cameraPose';

/** What the screen's buttons ask of the editor. */
export interface EditorScreenActions {
  toolbar(action: ToolbarAction): void;
  setGridStep(step: number): void;
  place(kind: string): void;
  select(target: TargetId, additive: boolean): void;
  edit: FieldEdit;
  importFile(file: File): void;
  openLevel(source: string): void;
}

export type ToolbarAction =
  | 'title'
  | 'new'
  | 'open'
  | 'save'
  | 'import'
  | 'export'
  | 'share'
  | 'undo'
  | 'redo'
  | 'grid'
  | 'camera'
  | 'play'
  | 'playHere';

/** One row of the element list. */
export interface OutlineItem {
  id: TargetId;
  label: string;
  selected: boolean;
  error: boolean;
}

/** What the screen shows; the editor hands a new one after every change. */
export interface EditorScreenModel {
  kinds: string[];
  placing: string | null;
  outline: OutlineItem[];
  /** The panel's title and rows (null rows: a text instead, e.g. "3 selected"). */
  panelTitle: string;
  panelTarget: string;
  rows: PanelField[] | null;
  panelNote: string;
  problem: string | null;
  message: { text: string; error: boolean } | null;
  canUndo: boolean;
  canRedo: boolean;
  grid: { enabled: boolean; step: number };
  camera: CameraMode;
  dirty: boolean;
  shareLink: string | null;
  openList: { source: string; label: string }[] | null;
}

const TOOLBAR: { action: ToolbarAction; label: string; title: string }[] = [
  { action: 'title', label: '⟵ Title', title: 'Back to the title screen (the level stays here)' },
  { action: 'new', label: 'New', title: 'A new level (undo brings this one back)' },
  { action: 'open', label: 'Open', title: 'Open a saved level or a copy of a shipped one' },
  { action: 'save', label: 'Save', title: 'Save in this browser (Ctrl+S)' },
  { action: 'import', label: 'Import', title: 'Import a .json level file (at most 1 MB)' },
  { action: 'export', label: 'Export', title: 'Download the level as a .json file' },
  { action: 'share', label: 'Share', title: 'A link that holds the level' },
  { action: 'undo', label: 'Undo', title: 'Ctrl+Z' },
  { action: 'redo', label: 'Redo', title: 'Ctrl+Shift+Z or Ctrl+Y' },
  { action: 'grid', label: 'Grid', title: 'Snap to the grid (G)' },
  { action: 'camera', label: 'Camera', title: 'Top view or free camera (C)' },
  { action: 'play', label: '▶ Play', title: 'Play-test from the start (P)' },
  { action: 'playHere', label: '▶ Here', title: 'Play-test from the selection (Shift+P)' },
];

/**
 * The editor's HTML: a toolbar above, the palette and element list on the left, the properties
 * panel on the right, the validation line below; the canvas shows through the middle. The form is
 * rebuilt only when its fields change (another target, a key added or left out); otherwise its
 * inputs are updated in place, so a field being typed in keeps the focus.
 */
export class EditorScreen {
  readonly root: HTMLElement;
  private readonly palette: HTMLElement;
  private readonly outline: HTMLElement;
  private readonly panel: HTMLElement;
  private readonly problem: HTMLElement;
  private readonly message: HTMLElement;
  private readonly buttons = new Map<ToolbarAction, HTMLButtonElement>();
  private readonly stepSelect: HTMLSelectElement;
  private readonly fileInput: HTMLInputElement;
  private readonly share: HTMLElement;
  private readonly openDialog: HTMLElement;
  private formSignature = '';

  constructor(private readonly actions: EditorScreenActions) {
    const toolbar = h('header', { class: 'editor-toolbar' });
    for (const item of TOOLBAR) {
      const button = h('button', {
        class: 'editor-button',
        text: item.label,
        attrs: { 'data-action': item.action, title: item.title },
      });
      button.addEventListener('click', () => actions.toolbar(item.action));
      this.buttons.set(item.action, button);
      toolbar.append(button);
    }
    this.stepSelect = h(
      'select',
      { attrs: { 'data-action': 'gridStep', title: 'Grid step, m' } },
      GRID_STEPS.map((step) => h('option', { text: `${step} m`, attrs: { value: String(step) } })),
    );
    this.stepSelect.addEventListener('change', () => actions.setGridStep(Number(this.stepSelect.value)));
    this.buttons.get('grid')?.after(this.stepSelect);
    this.fileInput = h('input', {
      attrs: { type: 'file', accept: '.json,application/json', id: 'editor-import-file' },
    });
    this.fileInput.hidden = true;
    this.fileInput.addEventListener('change', () => {
      const file = this.fileInput.files?.[0];
      if (file) actions.importFile(file);
      this.fileInput.value = '';
    });
    toolbar.append(this.fileInput);

    this.palette = h('div', { class: 'editor-palette', id: 'editor-palette' });
    this.outline = h('div', { class: 'editor-outline', id: 'editor-outline' });
    this.panel = h('div', { class: 'editor-panel-body' });
    this.problem = h('div', { class: 'editor-problem', id: 'editor-problem' });
    this.message = h('div', { class: 'editor-message', id: 'editor-message', attrs: { role: 'status' } });
    this.share = h('div', { class: 'editor-share' });
    this.openDialog = h('div', { class: 'editor-open', id: 'editor-open' });
    this.root = h('section', { class: 'editor-screen', id: 'level-editor' }, [
      toolbar,
      h('aside', { class: 'editor-left' }, [
        h('h2', { text: 'Place' }),
        this.palette,
        h('h2', { text: 'Level' }),
        this.outline,
      ]),
      h('aside', { class: 'editor-right', id: 'editor-panel' }, [this.panel, this.share, this.openDialog]),
      h('footer', { class: 'editor-status' }, [this.problem, this.message]),
    ]);
    this.problem.addEventListener('click', () => this.onProblemClick?.());
  }

  /** Set by the editor: a click on the validation line selects what it concerns. */
  onProblemClick: (() => void) | undefined;

  /** Opens the hidden file chooser (the Import button). */
  chooseFile(): void {
    this.fileInput.click();
  }

  update(model: EditorScreenModel): void {
    this.paletteUpdate(model);
    this.outlineUpdate(model.outline);
    this.panelUpdate(model);
    this.problem.textContent = model.problem ? `✗ ${model.problem}` : '✓ The level is valid';
    this.problem.classList.toggle('bad', model.problem !== null);
    this.message.textContent = model.message?.text ?? (model.dirty ? 'Not saved yet' : 'Saved');
    this.message.classList.toggle('bad', model.message?.error ?? false);
    this.buttons.get('undo')!.disabled = !model.canUndo;
    this.buttons.get('redo')!.disabled = !model.canRedo;
    this.buttons.get('grid')!.classList.toggle('on', model.grid.enabled);
    this.buttons.get('grid')!.textContent = model.grid.enabled ? 'Grid ✓' : 'Grid ✗';
    this.buttons.get('camera')!.textContent = model.camera === 'top' ? 'Top view' : 'Free cam';
    this.stepSelect.value = String(model.grid.step);
    this.share.replaceChildren(
      ...(model.shareLink
        ? [
            h('label', { text: 'Link to this level:' }),
            Object.assign(
              h('input', { attrs: { type: 'text', id: 'editor-share-link', readonly: 'true' } }),
              {
                value: model.shareLink,
              },
            ),
          ]
        : []),
    );
    this.openDialog.replaceChildren(
      ...(model.openList
        ? [
            h('h3', { text: 'Open' }),
            ...model.openList.map((item) => {
              const button = h('button', {
                class: 'editor-button',
                text: item.label,
                attrs: { 'data-open': item.source },
              });
              button.addEventListener('click', () => this.actions.openLevel(item.source));
              return button;
            }),
          ]
        : []),
    );
  }

  private paletteUpdate(model: EditorScreenModel): void {
    const kinds = ['spawn', 'goal', ...model.kinds];
    if (this.palette.childElementCount !== kinds.length) {
      this.palette.replaceChildren(
        ...kinds.map((kind) => {
          const label = kind === 'spawn' ? 'Start' : kind === 'goal' ? 'Goal' : kind;
          const button = h('button', { class: 'editor-button', text: label, attrs: { 'data-kind': kind } });
          button.addEventListener('click', () => this.actions.place(kind));
          return button;
        }),
      );
    }
    for (const button of this.palette.querySelectorAll<HTMLButtonElement>('button'))
      button.classList.toggle('on', button.dataset.kind === model.placing);
  }

  private outlineUpdate(items: OutlineItem[]): void {
    this.outline.replaceChildren(
      ...items.map((item) => {
        const button = h('button', {
          class: `editor-item${item.selected ? ' on' : ''}${item.error ? ' bad' : ''}`,
          text: item.label,
          attrs: { 'data-target': String(item.id) },
        });
        button.addEventListener('click', (event) => this.actions.select(item.id, event.shiftKey));
        return button;
      }),
    );
  }

  private panelUpdate(model: EditorScreenModel): void {
    const rows = model.rows;
    const signature = JSON.stringify([model.panelTarget, rows && structureOf(rows)]);
    if (signature !== this.formSignature || !rows) {
      this.formSignature = signature;
      this.panel.replaceChildren(
        h('h2', { text: model.panelTitle, attrs: { 'data-panel-target': model.panelTarget } }),
        model.panelNote ? h('p', { class: 'editor-note', text: model.panelNote }) : '',
        rows ? propertiesForm(rows, this.actions.edit) : '',
      );
      return;
    }
    patchRows(this.panel, rows);
  }
}

/** What decides the form's inputs: which fields, of which kinds, which are there. */
function structureOf(rows: PanelField[]): unknown[] {
  return rows.map((r) => [
    pathKey(r.path),
    r.model.kind,
    r.present,
    r.children ? structureOf(r.children) : null,
  ]);
}

/** Puts the rows' values and errors into the inputs already there (the focused one keeps its text). */
function patchRows(panel: HTMLElement, rows: PanelField[]): void {
  for (const row of rows) {
    const field = panel.querySelector<HTMLElement>(`[data-field="${CSS.escape(pathKey(row.path))}"]`);
    if (!field) continue;
    field.classList.toggle('has-error', row.error !== undefined);
    let message = field.querySelector(':scope > .field-message');
    if (row.error && !message) {
      message = h('div', { class: 'field-message' });
      field.append(message);
    }
    if (message) {
      if (row.error) message.textContent = row.error;
      else message.remove();
    }
    if (row.children) {
      patchRows(panel, row.children);
      continue;
    }
    const values =
      row.model.kind === 'tuple'
        ? Array.isArray(row.value)
          ? row.value
          : []
        : [row.present ? row.value : row.defaultValue];
    const paths = row.model.kind === 'tuple' ? row.model.items.map((_, i) => [...row.path, i]) : [row.path];
    paths.forEach((path, i) => {
      const input = field.querySelector<HTMLInputElement | HTMLSelectElement>(
        `[data-path="${CSS.escape(pathKey(path))}"]`,
      );
      if (!input) return;
      const invalid = row.model.kind === 'tuple' ? row.errorItem === i : row.error !== undefined;
      input.classList.toggle('field-error', invalid);
      if (input === document.activeElement) return;
      const value = values[i];
      if (input instanceof HTMLInputElement && input.type === 'checkbox') input.checked = value === true;
      else input.value = value === undefined || value === null ? '' : String(value);
    });
  }
}
