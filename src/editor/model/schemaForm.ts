import { z } from 'zod';

/**
 * The properties panel's model, read from the level schema itself (Babylon Inspector, Godot's
 * inspector): each element type is an option of the schema's discriminated union, and each field
 * of an option becomes a FieldModel by its zod type. A new element type, or a new field, appears
 * in the editor with no editor code of its own. Pure: no DOM, tested in Node.
 */
export type FieldModel =
  | { kind: 'number'; min?: Bound; max?: Bound; integer: boolean; role?: NumberRole }
  | { kind: 'string'; pattern?: string }
  | { kind: 'boolean' }
  | { kind: 'enum'; options: string[] }
  | { kind: 'literal'; value: unknown }
  | { kind: 'tuple'; items: FieldModel[] }
  | { kind: 'object'; fields: FieldEntry[] }
  | { kind: 'array'; item: FieldModel }
  /** A discriminated union (the level's elements): one kind per option. */
  | { kind: 'union'; discriminator: string; options: ElementKind[] }
  /** A zod type the panel does not know (shown as read-only JSON). */
  | { kind: 'unknown'; zodType: string };

/**
 * What a number is, where the schema says so (`.meta({ role })`): a coordinate moves with its
 * element, a length is scaled by a resize. Without one, transforms.ts reads it from the bounds.
 */
export type NumberRole = 'coordinate' | 'length';

/** A number's limit; `inclusive` false for `positive()` and `gt()`. */
export interface Bound {
  value: number;
  inclusive: boolean;
}

export interface FieldEntry {
  key: string;
  model: FieldModel;
  /** The key may be left out (`.optional()` or `.default()`). */
  optional: boolean;
  /** What zod fills in when the key is left out (`.default(v)`). */
  defaultValue?: unknown;
}

/** One element type of the union: its discriminator value and its other fields. */
export interface ElementKind {
  type: string;
  fields: FieldEntry[];
}

/** Every element type of a discriminated union, in the schema's order. */
function elementKinds(union: z.ZodDiscriminatedUnion): ElementKind[] {
  const discriminator = union.def.discriminator;
  return union.options.map((option) => {
    if (!(option instanceof z.ZodObject)) throw new Error('expected every option to be an object');
    const tag = option.shape[discriminator];
    if (!(tag instanceof z.ZodLiteral)) throw new Error(`expected "${discriminator}" to be a literal`);
    return {
      type: String(tag.value),
      fields: objectFields(option).filter((field) => field.key !== discriminator),
    };
  });
}

/** The fields of an object schema, in its order. */
export function objectFields(schema: z.ZodObject): FieldEntry[] {
  return Object.entries(schema.shape).map(([key, value]) => fieldEntry(key, value as z.ZodType));
}

function fieldEntry(key: string, schema: z.ZodType): FieldEntry {
  let inner = schema;
  let optional = false;
  let defaultValue: unknown;
  let hasDefault = false;
  // Peel the wrappers that make a key optional; the first default met wins.
  for (;;) {
    if (inner instanceof z.ZodOptional) {
      optional = true;
      inner = inner.unwrap() as z.ZodType;
    } else if (inner instanceof z.ZodDefault) {
      optional = true;
      if (!hasDefault) {
        hasDefault = true;
        defaultValue = structuredClone(inner.def.defaultValue);
      }
      inner = inner.unwrap() as z.ZodType;
    } else break;
  }
  const entry: FieldEntry = { key, model: describeSchema(inner), optional };
  if (hasDefault) entry.defaultValue = defaultValue;
  return entry;
}

/** The panel's model of one zod type. */
export function describeSchema(schema: z.ZodType): FieldModel {
  if (schema instanceof z.ZodDiscriminatedUnion)
    return { kind: 'union', discriminator: schema.def.discriminator, options: elementKinds(schema) };
  if (schema instanceof z.ZodNumber) return numberModel(schema);
  if (schema instanceof z.ZodString) {
    const regex = (schema.def.checks ?? [])
      .map((check) => check._zod.def as { check: string; format?: string; pattern?: RegExp })
      .find((def) => def.check === 'string_format' && def.format === 'regex');
    return regex?.pattern ? { kind: 'string', pattern: regex.pattern.source } : { kind: 'string' };
  }
  if (schema instanceof z.ZodBoolean) return { kind: 'boolean' };
  if (schema instanceof z.ZodEnum) return { kind: 'enum', options: schema.options.map(String) };
  if (schema instanceof z.ZodLiteral) return { kind: 'literal', value: schema.value };
  if (schema instanceof z.ZodTuple)
    return { kind: 'tuple', items: (schema.def.items as z.ZodType[]).map(describeSchema) };
  if (schema instanceof z.ZodObject) return { kind: 'object', fields: objectFields(schema) };
  if (schema instanceof z.ZodArray)
    return { kind: 'array', item: describeSchema(schema.element as z.ZodType) };
  if (schema instanceof z.ZodOptional || schema instanceof z.ZodDefault)
    return describeSchema(schema.unwrap() as z.ZodType);
  return { kind: 'unknown', zodType: schema.def.type };
}

function numberModel(schema: z.ZodNumber): FieldModel {
  const model: { kind: 'number'; min?: Bound; max?: Bound; integer: boolean; role?: NumberRole } = {
    kind: 'number',
    integer: false,
  };
  const role = (schema.meta() as { role?: unknown } | undefined)?.role;
  if (role === 'coordinate' || role === 'length') model.role = role;
  for (const check of schema.def.checks ?? []) {
    const def = check._zod.def as { check: string; value?: number; inclusive?: boolean; format?: string };
    if (def.check === 'greater_than' && def.value !== undefined)
      model.min = tighter(model.min, { value: def.value, inclusive: def.inclusive ?? false }, 1);
    if (def.check === 'less_than' && def.value !== undefined)
      model.max = tighter(model.max, { value: def.value, inclusive: def.inclusive ?? false }, -1);
    if (def.check === 'number_format' && def.format?.includes('int')) model.integer = true;
  }
  return model;
}

/** The stricter of two bounds (`sign` 1 for a minimum, -1 for a maximum). */
function tighter(current: Bound | undefined, next: Bound, sign: 1 | -1): Bound {
  if (!current) return next;
  if (next.value * sign > current.value * sign) return next;
  if (next.value === current.value && !next.inclusive) return next;
  return current;
}

/** Whether a number satisfies a model's bounds and integrality. */
export function numberAllowed(model: Extract<FieldModel, { kind: 'number' }>, value: number): boolean {
  if (!Number.isFinite(value)) return false;
  if (model.integer && !Number.isInteger(value)) return false;
  const { min, max } = model;
  if (min && (min.inclusive ? value < min.value : value <= min.value)) return false;
  if (max && (max.inclusive ? value > max.value : value >= max.value)) return false;
  return true;
}

/**
 * A value that fits the model, for a new element: 0 for unbounded numbers (points), else 1 held
 * inside the bounds; the first option of an enum; false; an empty string; each item of a tuple.
 */
export function defaultValueFor(model: FieldModel): unknown {
  switch (model.kind) {
    case 'number': {
      const unbounded = model.role === 'coordinate' || (!model.min && !model.max);
      const preferred = unbounded ? 0 : 1;
      if (numberAllowed(model, preferred)) return preferred;
      if (model.min) {
        const above = model.min.inclusive ? model.min.value : model.min.value + 1;
        if (numberAllowed(model, above)) return above;
      }
      if (model.max) return model.max.inclusive ? model.max.value : model.max.value - 1;
      return preferred;
    }
    case 'string':
      return '';
    case 'boolean':
      return false;
    case 'enum':
      return model.options[0];
    case 'literal':
      return model.value;
    case 'tuple':
      return model.items.map(defaultValueFor);
    case 'array':
      return [];
    case 'object':
      return defaultObject(model.fields);
    case 'union': {
      const first = model.options[0];
      return first ? { [model.discriminator]: first.type, ...defaultObject(first.fields) } : {};
    }
    case 'unknown':
      return null;
  }
}

/** An object with every required key and every defaulted key at its default; optional keys left out. */
export function defaultObject(fields: FieldEntry[]): Record<string, unknown> {
  const value: Record<string, unknown> = {};
  for (const field of fields) {
    if (field.defaultValue !== undefined) value[field.key] = structuredClone(field.defaultValue);
    else if (!field.optional) value[field.key] = defaultValueFor(field.model);
  }
  return value;
}
