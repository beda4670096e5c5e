import { h } from '../ui/dom';
import { readNumberInput, type PanelField } from './model/panelModel';
import { defaultValueFor, type FieldModel } from './model/schemaForm';

/** An edit typed into the panel: the field's path in the target and its new value (undefined: left out). */
export type FieldEdit = (path: (string | number)[], value: unknown) => void;

/** `trigger.position.2`: the hook tests and styles find a field by. */
export function pathKey(path: readonly (string | number)[]): string {
  return path.join('.');
}

function boundsHint(model: FieldModel): string {
  if (model.kind === 'number') {
    const parts: string[] = [];
    if (model.min) parts.push(`${model.min.inclusive ? '≥' : '>'} ${model.min.value}`);
    if (model.max) parts.push(`${model.max.inclusive ? '≤' : '<'} ${model.max.value}`);
    if (model.integer) parts.push('whole number');
    return parts.join(', ');
  }
  if (model.kind === 'string' && model.pattern) return `pattern ${model.pattern}`;
  return '';
}

function numberText(value: unknown): string {
  if (typeof value === 'number') return String(value);
  if (typeof value === 'string') return value;
  return '';
}

/** One input for a leaf value (number, string, enum, boolean, literal or read-only JSON). */
function leafInput(
  model: FieldModel,
  value: unknown,
  path: (string | number)[],
  enabled: boolean,
  onEdit: FieldEdit,
): HTMLElement {
  const key = pathKey(path);
  let input: HTMLInputElement | HTMLSelectElement;
  switch (model.kind) {
    case 'number':
    case 'string': {
      const text = h('input', { attrs: { type: 'text', 'data-path': key, spellcheck: 'false' } });
      text.value =
        model.kind === 'number' ? numberText(value) : typeof value === 'string' ? value : numberText(value);
      if (model.kind === 'number') text.inputMode = 'decimal';
      text.addEventListener('change', () =>
        onEdit(path, model.kind === 'number' ? readNumberInput(text.value) : text.value),
      );
      input = text;
      break;
    }
    case 'boolean': {
      const box = h('input', { attrs: { type: 'checkbox', 'data-path': key } });
      box.checked = value === true;
      box.addEventListener('change', () => onEdit(path, box.checked));
      input = box;
      break;
    }
    case 'enum': {
      const select = h(
        'select',
        { attrs: { 'data-path': key } },
        model.options.map((option) => h('option', { text: option, attrs: { value: option } })),
      );
      select.value = typeof value === 'string' ? value : '';
      select.addEventListener('change', () => onEdit(path, select.value));
      input = select;
      break;
    }
    case 'literal':
      return h('span', {
        class: 'field-literal',
        text: JSON.stringify(model.value),
        attrs: { 'data-path': key },
      });
    default:
      return h('code', {
        class: 'field-json',
        text: JSON.stringify(value) ?? '',
        attrs: { 'data-path': key },
      });
  }
  input.disabled = !enabled;
  const hint = boundsHint(model);
  if (hint) input.title = hint;
  return input;
}

function fieldRow(row: PanelField, onEdit: FieldEdit): HTMLElement {
  const enabled = row.present || !row.optional;
  const label = h('span', { class: 'field-label', text: row.key });
  const head: HTMLElement[] = [];
  if (row.optional) {
    const present = h('input', {
      class: 'field-present',
      attrs: {
        type: 'checkbox',
        'data-present': pathKey(row.path),
        title: 'set (unchecked: left out of the file)',
      },
    });
    present.checked = row.present;
    present.addEventListener('change', () =>
      onEdit(
        row.path,
        present.checked ? structuredClone(row.defaultValue ?? defaultValueFor(row.model)) : undefined,
      ),
    );
    head.push(present);
  }
  head.push(label);
  let body: HTMLElement;
  if (row.children) {
    body = h(
      'div',
      { class: 'field-children' },
      row.present || !row.optional ? row.children.map((child) => fieldRow(child, onEdit)) : [],
    );
  } else if (row.model.kind === 'tuple') {
    const items = row.model.items;
    const value = Array.isArray(row.value) ? row.value : [];
    body = h(
      'div',
      { class: 'field-tuple' },
      items.map((item, i) => {
        // The item's own path: the edit reads the tuple as it is then (the form may be older).
        const input = leafInput(item, value[i], [...row.path, i], enabled, onEdit);
        if (row.errorItem === i) input.classList.add('field-error');
        return input;
      }),
    );
  } else {
    const shown = row.present ? row.value : row.defaultValue;
    body = leafInput(row.model, shown, row.path, enabled, onEdit);
    if (row.error) body.classList.add('field-error');
  }
  return h(
    'div',
    { class: `field${row.error ? ' has-error' : ''}`, attrs: { 'data-field': pathKey(row.path) } },
    [
      h('div', { class: 'field-head' }, head),
      body,
      row.error ? h('div', { class: 'field-message', text: row.error }) : null,
    ],
  );
}

/** The panel's form for one target's rows. */
export function propertiesForm(rows: PanelField[], onEdit: FieldEdit): HTMLElement {
  return h(
    'div',
    { class: 'editor-form' },
    rows.map((row) => fieldRow(row, onEdit)),
  );
}
