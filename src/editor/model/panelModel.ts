import type { FieldEntry, FieldModel } from './schemaForm';
import type { Draft } from './transforms';

/**
 * The properties panel as data (pure; the DOM in propertiesPanel.ts only draws it): one row per
 * field of the target's schema, with the value the draft holds, whether the key is there at all,
 * and the validation problem that concerns it.
 */
export interface PanelField {
  key: string;
  /** The field's path inside the target (`['trigger', 'position']`). */
  path: (string | number)[];
  model: FieldModel;
  optional: boolean;
  defaultValue?: unknown;
  /** Whether the draft holds the key (an optional key may be left out). */
  present: boolean;
  value: unknown;
  /** parseLevel's reason, on the field it names (a tuple's item: `errorItem`). */
  error?: string;
  errorItem?: number;
  /** An object's own fields. */
  children?: PanelField[];
}

/** A problem inside the target: the field's path and the reason. */
export interface FieldProblem {
  field: (string | number)[];
  reason: string;
}

function startsWith(path: readonly (string | number)[], prefix: readonly (string | number)[]): boolean {
  return prefix.length <= path.length && prefix.every((step, i) => path[i] === step);
}

export function panelFields(
  fields: FieldEntry[],
  value: Draft,
  problem?: FieldProblem,
  prefix: (string | number)[] = [],
): PanelField[] {
  return fields.map((field) => {
    const path = [...prefix, field.key];
    const present = Object.prototype.hasOwnProperty.call(value, field.key);
    const current = value[field.key];
    const row: PanelField = {
      key: field.key,
      path,
      model: field.model,
      optional: field.optional,
      present,
      value: current,
    };
    if (field.defaultValue !== undefined) row.defaultValue = field.defaultValue;
    if (field.model.kind === 'object') {
      const inner =
        typeof current === 'object' && current !== null && !Array.isArray(current) ? (current as Draft) : {};
      row.children = panelFields(field.model.fields, inner, problem, path);
      if (problem && problem.field.length === path.length && startsWith(problem.field, path))
        row.error = problem.reason;
    } else if (problem && startsWith(problem.field, path)) {
      row.error = problem.reason;
      const item = problem.field[path.length];
      if (typeof item === 'number') row.errorItem = item;
    }
    return row;
  });
}

/**
 * What a text typed into a number box means: the number, or the text itself when it is not one
 * (parseLevel then names the field: "expected number, received string"), so nothing typed is lost.
 */
export function readNumberInput(text: string): number | string {
  const trimmed = text.trim();
  if (trimmed === '') return text;
  const value = Number(trimmed);
  return Number.isFinite(value) ? value : text;
}
