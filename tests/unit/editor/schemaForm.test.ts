import { z } from 'zod';
import { describe, expect, it } from 'vitest';
import { levelElementSchema, levelSchema } from '../../../src/game/levels';
import {
  editorSchemaOf,
  kindOf,
  LEVEL_EDITOR_SCHEMA,
  newElement,
  newLevelDraft,
} from '../../../src/editor/model/levelDraft';
import { panelFields } from '../../../src/editor/model/panelModel';
import { defaultValueFor, describeSchema } from '../../../src/editor/model/schemaForm';
import { checkDraft } from '../../../src/editor/model/validation';

/**
 * A schema fixture: the game's level schema with one more element type, a windmill. The editor
 * has no code for it; everything it shows of it comes from the schema.
 */
const windmill = z.strictObject({
  type: z.literal('windmill'),
  id: z.string().regex(/^[a-z0-9][a-z0-9-]*$/),
  position: z.tuple([z.number(), z.number(), z.number()]),
  blades: z.number().int().min(2).max(8),
  speed: z.number().positive().default(1.5),
  spin: z.enum(['clockwise', 'anticlockwise']),
  braked: z.boolean().default(false),
  label: z.string().optional(),
  hub: z.strictObject({
    radius: z.number().positive(),
    tint: z.tuple([z.number(), z.number(), z.number()]).optional(),
  }),
});
const fixtureSchema = levelSchema.extend({
  elements: z.array(z.discriminatedUnion('type', [...levelElementSchema.options, windmill])),
});

describe('the properties panel is built from the schema', () => {
  it('a type added to the schema fixture is listed with its fields, kinds, bounds and defaults', () => {
    const schema = editorSchemaOf(fixtureSchema);
    expect(schema.kinds.map((k) => k.type)).toContain('windmill');
    expect(kindOf(LEVEL_EDITOR_SCHEMA, 'windmill')).toBeUndefined(); // the game's own schema has none
    const kind = kindOf(schema, 'windmill')!;
    expect(kind.fields.map((f) => f.key)).toEqual([
      'id',
      'position',
      'blades',
      'speed',
      'spin',
      'braked',
      'label',
      'hub',
    ]);
    const byKey = Object.fromEntries(kind.fields.map((f) => [f.key, f]));
    expect(byKey.id.model).toEqual({ kind: 'string', pattern: '^[a-z0-9][a-z0-9-]*$' });
    expect(byKey.position.model.kind).toBe('tuple');
    expect(byKey.blades.model).toEqual({
      kind: 'number',
      integer: true,
      min: { value: 2, inclusive: true },
      max: { value: 8, inclusive: true },
    });
    expect(byKey.speed).toMatchObject({
      optional: true,
      defaultValue: 1.5,
      model: { min: { value: 0, inclusive: false } },
    });
    expect(byKey.spin.model).toEqual({ kind: 'enum', options: ['clockwise', 'anticlockwise'] });
    expect(byKey.braked).toMatchObject({ optional: true, defaultValue: false, model: { kind: 'boolean' } });
    expect(byKey.label).toMatchObject({ optional: true, model: { kind: 'string' } });
    expect(byKey.label.defaultValue).toBeUndefined();
    expect(
      byKey.hub.model.kind === 'object' && byKey.hub.model.fields.map((f) => [f.key, f.optional]),
    ).toEqual([
      ['radius', false],
      ['tint', true],
    ]);

    // The panel model lists the new element's fields with the values a new one gets.
    const draft = newLevelDraft();
    const element = newElement(schema, kind, [1, 0, 2], draft);
    expect(element).toEqual({
      type: 'windmill',
      id: 'windmill-1',
      position: [1, 0, 2],
      blades: 2,
      speed: 1.5,
      spin: 'clockwise',
      braked: false,
      hub: { radius: 1 },
    });
    const rows = panelFields(kind.fields, element);
    expect(rows.map((r) => [r.key, r.model.kind, r.present])).toEqual([
      ['id', 'string', true],
      ['position', 'tuple', true],
      ['blades', 'number', true],
      ['speed', 'number', true],
      ['spin', 'enum', true],
      ['braked', 'boolean', true],
      ['label', 'string', false],
      ['hub', 'object', true],
    ]);
    expect(rows[7].children!.map((r) => [r.path.join('.'), r.present])).toEqual([
      ['hub.radius', true],
      ['hub.tint', false],
    ]);
  });

  it('every element type of the game appears, and a new one of each passes parseLevel', () => {
    const types = LEVEL_EDITOR_SCHEMA.kinds.map((k) => k.type);
    expect(types).toEqual(levelElementSchema.options.map((o) => o.shape.type.value));
    for (const kind of LEVEL_EDITOR_SCHEMA.kinds) {
      const draft = newLevelDraft();
      draft.elements.push(newElement(LEVEL_EDITOR_SCHEMA, kind, [2, 0.5, 3], draft));
      const check = checkDraft(draft, 'new.json');
      expect(check.ok ? 'ok' : `${check.problem.path}: ${check.problem.reason}`, kind.type).toBe('ok');
    }
  });

  it('bounds come from the checks: positive is exclusive, gt/max mixed, and defaults stay inside', () => {
    const duty = describeSchema(z.number().gt(0).max(1));
    expect(duty).toEqual({
      kind: 'number',
      integer: false,
      min: { value: 0, inclusive: false },
      max: { value: 1, inclusive: true },
    });
    expect(defaultValueFor(duty)).toBe(1);
    expect(defaultValueFor(describeSchema(z.number().min(3)))).toBe(3);
    expect(defaultValueFor(describeSchema(z.number().gt(5).lt(7)))).toBe(6);
    expect(defaultValueFor(describeSchema(z.number()))).toBe(0);
  });

  it('a type the panel does not know is reported as such, not dropped', () => {
    expect(describeSchema(z.map(z.string(), z.number()))).toEqual({ kind: 'unknown', zodType: 'map' });
  });
});
