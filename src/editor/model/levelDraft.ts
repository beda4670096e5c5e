import type { z } from 'zod';
import { LEVEL_SCHEMA_VERSION, levelSchema } from '../../game/levels';
import { defaultObject, describeSchema, type ElementKind, type FieldEntry } from './schemaForm';
import { isPointModel, moveValue, type Draft } from './transforms';
import { proxyOf, proxyTop } from './proxyShapes';
import type { Vec3 } from '../../core/vec';

/**
 * The level being edited: plain JSON as the player left it, which may not be valid yet (parseLevel
 * says where not). Every edit makes a new draft (the old one stays as it was, for undo).
 */
export interface DraftLevel extends Draft {
  elements: Draft[];
}

/**
 * What can be selected and edited: an element by its index, the spawn, the goal, or the level's
 * own fields ('level': every key but the elements, spawn and goal).
 */
export type TargetId = 'level' | 'spawn' | 'goal' | number;

/** The schema as the editor reads it: the level's fields and the element kinds of its union. */
export interface EditorSchema {
  levelFields: FieldEntry[];
  discriminator: string;
  kinds: ElementKind[];
}

/** Reads a level schema whose `elements` is an array of a discriminated union. */
export function editorSchemaOf(schema: z.ZodObject): EditorSchema {
  const model = describeSchema(schema);
  if (model.kind !== 'object') throw new Error('expected the level schema to be an object');
  const elements = model.fields.find((f) => f.key === 'elements')?.model;
  if (elements?.kind !== 'array' || elements.item.kind !== 'union')
    throw new Error('expected "elements" to be an array of a discriminated union');
  return {
    levelFields: model.fields,
    discriminator: elements.item.discriminator,
    kinds: elements.item.options,
  };
}

export const LEVEL_EDITOR_SCHEMA = editorSchemaOf(levelSchema);

const LEVEL_OWN_EXCLUDED = new Set(['elements', 'spawn', 'goal']);

export function kindOf(schema: EditorSchema, type: unknown): ElementKind | undefined {
  return schema.kinds.find((k) => k.type === type);
}

/** The fields a target shows in the panel (an element of an unknown type has none). */
export function targetFields(schema: EditorSchema, draft: DraftLevel, target: TargetId): FieldEntry[] {
  if (target === 'level') return schema.levelFields.filter((f) => !LEVEL_OWN_EXCLUDED.has(f.key));
  if (target === 'spawn' || target === 'goal') {
    const model = schema.levelFields.find((f) => f.key === target)?.model;
    return model?.kind === 'object' ? model.fields : [];
  }
  const element = draft.elements[target];
  return kindOf(schema, element?.[schema.discriminator])?.fields ?? [];
}

function isDraft(value: unknown): value is Draft {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

/** The target's value now (undefined for an element index out of range). */
export function getTarget(draft: DraftLevel, target: TargetId): Draft | undefined {
  if (typeof target === 'number') return draft.elements[target];
  if (target === 'level')
    return Object.fromEntries(Object.entries(draft).filter(([key]) => !LEVEL_OWN_EXCLUDED.has(key)));
  const value = draft[target];
  return isDraft(value) ? value : undefined;
}

/** A new draft with the target replaced. */
export function setTarget(draft: DraftLevel, target: TargetId, value: Draft): DraftLevel {
  if (typeof target === 'number') {
    const elements = draft.elements.slice();
    elements[target] = value;
    return { ...draft, elements };
  }
  if (target === 'level') {
    const kept = Object.fromEntries(Object.entries(draft).filter(([key]) => LEVEL_OWN_EXCLUDED.has(key)));
    return { ...value, ...kept } as DraftLevel;
  }
  return { ...draft, [target]: value };
}

/** A copy of `value` with `path` set (arrays and objects copied along the way). */
export function setAtPath(value: unknown, path: readonly (string | number)[], leaf: unknown): unknown {
  if (path.length === 0) return leaf;
  const [head, ...rest] = path;
  if (typeof head === 'number') {
    const array = Array.isArray(value) ? value.slice() : [];
    array[head] = setAtPath(array[head], rest, leaf);
    return array;
  }
  const object: Draft = isDraft(value) ? { ...value } : {};
  if (rest.length === 0 && leaf === undefined) delete object[head];
  else object[head] = setAtPath(object[head], rest, leaf);
  return object;
}

export function getAtPath(value: unknown, path: readonly (string | number)[]): unknown {
  let current = value;
  for (const key of path) {
    if (current === null || typeof current !== 'object') return undefined;
    current = (current as Record<string | number, unknown>)[key];
  }
  return current;
}

/** A level that parseLevel accepts: a spawn on a pad, the goal 8 m ahead, nothing else yet. */
export function newLevelDraft(id = 'my-level', name = 'My level'): DraftLevel {
  return {
    schemaVersion: LEVEL_SCHEMA_VERSION,
    id,
    name,
    timeOfDay: 12,
    spawn: { position: [0, 1, 0], material: 'wood', heading: 0 },
    goal: { position: [0, 1, 8], size: [3, 2, 2] },
    killHeight: -10,
    medals: { gold: 30, silver: 60, bronze: 120 },
    elements: [],
  };
}

function kebab(type: string): string {
  return type.replace(/([a-z0-9])([A-Z])/g, '$1-$2').toLowerCase();
}

/** Every id the elements use now. */
function usedIds(draft: DraftLevel): Set<string> {
  return new Set(draft.elements.map((e) => e.id).filter((id): id is string => typeof id === 'string'));
}

/** `<type>-<n>` with the smallest n no element uses (`moving-platform-1`). */
export function uniqueId(used: ReadonlySet<string>, type: string): string {
  const base = kebab(type).replace(/-\d+$/, '');
  for (let n = 1; ; n++) if (!used.has(`${base}-${n}`)) return `${base}-${n}`;
}

/** How far apart a new element's points start, m: a ramp spans 4 m along x. */
const POINT_SPACING = 4;
/** A nested object's points (a gate's trigger) start this far ahead along z, m. */
const NESTED_OFFSET = 3;

/**
 * A new element of `kind` at `point`: every required field at a value its model allows, every
 * defaulted field at its default, a fresh id where an id is required. Its first point is `point`,
 * the next ones POINT_SPACING further along x (so `from` and `to` differ), nested points ahead.
 */
export function newElement(schema: EditorSchema, kind: ElementKind, point: Vec3, draft: DraftLevel): Draft {
  const value: Draft = { [schema.discriminator]: kind.type, ...defaultObject(kind.fields) };
  const idField = kind.fields.find((f) => f.key === 'id' && f.model.kind === 'string' && !f.optional);
  if (idField) value.id = uniqueId(usedIds(draft), kind.type);
  let index = 0;
  for (const field of kind.fields) {
    if (isPointModel(field.model)) {
      value[field.key] = [point[0] + POINT_SPACING * index, point[1], point[2]];
      index++;
    } else if (field.model.kind === 'object' && isDraft(value[field.key])) {
      const nested = value[field.key] as Draft;
      const fields = field.model.fields;
      const placed = Object.fromEntries(
        fields
          .filter((f) => isPointModel(f.model) && f.key in nested)
          .map((f) => [f.key, [point[0], point[1], point[2] + NESTED_OFFSET]]),
      );
      value[field.key] = { ...nested, ...placed };
    }
  }
  return value;
}

/**
 * Copies of `elements` for pasting, moved by `offset`, each id that is taken (in the draft or by
 * an earlier copy) replaced by a fresh one.
 */
export function pasteCopies(
  schema: EditorSchema,
  draft: DraftLevel,
  elements: Draft[],
  offset: Vec3,
): Draft[] {
  const used = usedIds(draft);
  return elements.map((element) => {
    const fields = kindOf(schema, element[schema.discriminator])?.fields ?? [];
    const copy = moveValue(structuredClone(element), fields, offset);
    if (typeof copy.id === 'string' && used.has(copy.id)) copy.id = uniqueId(used, copy.id);
    if (typeof copy.id === 'string') used.add(copy.id);
    return copy;
  });
}

/** How far above a target's top a play-test from it sets the ball's centre down, m (its radius and a little). */
const SPAWN_CLEARANCE = 0.6;

/**
 * The draft with its spawn moved above a target (a play-test from there): over the centre of the
 * target's first shape, SPAWN_CLEARANCE above its top. Null when the target has nothing to stand on.
 */
export function withSpawnAbove(schema: EditorSchema, draft: DraftLevel, target: TargetId): DraftLevel | null {
  const value = getTarget(draft, target);
  const spawn = getTarget(draft, 'spawn');
  if (!value || !spawn || target === 'level') return null;
  const proxy = proxyOf(value, targetFields(schema, draft, target));
  const top = proxyTop(proxy);
  const centre = proxy.shapes.find((s) => !s.ghost)?.centre;
  if (top === null || !centre) return null;
  return setTarget(draft, 'spawn', {
    ...spawn,
    position: [centre[0], round(top + SPAWN_CLEARANCE), centre[2]],
  });
}

function round(v: number): number {
  return Math.round(v * 1e9) / 1e9;
}
