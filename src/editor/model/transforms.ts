import type { FieldEntry, FieldModel } from './schemaForm';
import type { Vec3 } from '../../core/vec';

/**
 * Moving, turning and resizing any element, read from its fields' models rather than its type, so
 * that a new element type is editable with no code of its own:
 * - a point is a tuple of three coordinates (`position`, `from`, `to`, a trigger's position);
 * - an extent is a tuple of three lengths (`size`);
 * (the schema's `role` metadata says which; a schema without it, by the bounds: a point's numbers
 * unbounded, an extent's bounded below and not above);
 * - `rotationY` is the turn about y in degrees;
 * - positive numbers named radius, width or scale are horizontal sizes, height and thickness vertical.
 * Nested objects (a gate's trigger) move and turn with their element. Values may hold what the
 * player typed (a string in a number field): such a field is left as it is.
 */
export type Draft = Record<string, unknown>;

const HORIZONTAL_SCALARS = new Set(['radius', 'width', 'scale']);
const VERTICAL_SCALARS = new Set(['height', 'thickness']);
/** Below this an extent stops shrinking, m. */
export const MIN_EXTENT = 0.05;

function isNumberTuple3(model: FieldModel): model is { kind: 'tuple'; items: FieldModel[] } {
  return model.kind === 'tuple' && model.items.length === 3 && model.items.every((i) => i.kind === 'number');
}

export function isPointModel(model: FieldModel): boolean {
  return (
    isNumberTuple3(model) &&
    model.items.every(
      (i) => i.kind === 'number' && (i.role === 'coordinate' || (i.role === undefined && !i.min && !i.max)),
    )
  );
}

export function isExtentModel(model: FieldModel): boolean {
  return (
    isNumberTuple3(model) &&
    model.items.every(
      (i) =>
        i.kind === 'number' &&
        (i.role === 'length' || (i.role === undefined && i.min !== undefined && i.min.value >= 0 && !i.max)),
    )
  );
}

export function asVec3(value: unknown): Vec3 | null {
  if (!Array.isArray(value) || value.length !== 3) return null;
  if (!value.every((v) => typeof v === 'number' && Number.isFinite(v))) return null;
  return [value[0], value[1], value[2]];
}

/** The keys of the top-level point fields that hold a point now. */
function pointKeys(value: Draft, fields: FieldEntry[]): string[] {
  return fields.filter((f) => isPointModel(f.model) && asVec3(value[f.key])).map((f) => f.key);
}

/** A copy with every point (nested ones too) moved by `delta`. */
export function moveValue(value: Draft, fields: FieldEntry[], delta: Vec3): Draft {
  return mapPoints(value, fields, (p) => [p[0] + delta[0], p[1] + delta[1], p[2] + delta[2]]);
}

function mapPoints(value: Draft, fields: FieldEntry[], f: (p: Vec3) => Vec3): Draft {
  const next: Draft = { ...value };
  for (const field of fields) {
    const current = value[field.key];
    if (isPointModel(field.model)) {
      const p = asVec3(current);
      if (p) next[field.key] = f(p);
    } else if (field.model.kind === 'object' && isDraft(current)) {
      next[field.key] = mapPoints(current, field.model.fields, f);
    }
  }
  return next;
}

function mapExtents(value: Draft, fields: FieldEntry[], f: (s: Vec3) => Vec3): Draft {
  const next: Draft = { ...value };
  for (const field of fields) {
    const current = value[field.key];
    if (isExtentModel(field.model)) {
      const s = asVec3(current);
      if (s) next[field.key] = f(s);
    } else if (field.model.kind === 'object' && isDraft(current)) {
      next[field.key] = mapExtents(current, field.model.fields, f);
    }
  }
  return next;
}

function isDraft(value: unknown): value is Draft {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

/** Normalises degrees into (-180, 180]. */
export function normalizeDegrees(degrees: number): number {
  const d = ((((degrees + 180) % 360) + 360) % 360) - 180;
  return d === -180 ? 180 : d;
}

/**
 * A copy turned by `degrees` about y (positive turns +z toward +x, as the level's `rotationY` and
 * Babylon's yaw do): every point turns about the centre of the top-level points, `rotationY`
 * adds the angle, and where there is no `rotationY` an odd quarter turn swaps the extents' x and z.
 * Returns the value unchanged where nothing can turn (a lone point with a size, by a non-quarter turn).
 */
export function rotateValue(value: Draft, fields: FieldEntry[], degrees: number): Draft {
  const points = pointKeys(value, fields).map((k) => asVec3(value[k]) as Vec3);
  if (points.length === 0) return value;
  const pivot: Vec3 = [0, 1, 2].map((i) => points.reduce((s, p) => s + p[i], 0) / points.length) as Vec3;
  const quarterTurns = Math.round(degrees / 90);
  const exactQuarter = Math.abs(degrees - quarterTurns * 90) < 1e-9;
  const radians = (degrees * Math.PI) / 180;
  const [c, s] = exactQuarter
    ? [Math.round(Math.cos(radians)), Math.round(Math.sin(radians))]
    : [Math.cos(radians), Math.sin(radians)];
  let next = mapPoints(value, fields, (p) => {
    const dx = p[0] - pivot[0];
    const dz = p[2] - pivot[2];
    return [round(pivot[0] + c * dx + s * dz), p[1], round(pivot[2] - s * dx + c * dz)];
  });
  const angle = fields.find((f) => f.key === 'rotationY' && f.model.kind === 'number');
  if (angle) {
    const current = typeof value.rotationY === 'number' ? value.rotationY : 0;
    next.rotationY = round(normalizeDegrees(current + degrees));
  } else if (exactQuarter && quarterTurns % 2 !== 0) {
    next = mapExtents(next, fields, (e) => [e[2], e[1], e[0]]);
  }
  return next;
}

/** Rounds away float dust (1e-9 m) so that turned points stay on the grid. */
function round(v: number): number {
  return Math.round(v * 1e9) / 1e9;
}

/**
 * A copy grown by `delta` metres (negative: shrunk) along `axis`: 'horizontal' grows the extents'
 * x and z, radius (by half), width and scale, and a sizeless segment's length (its `to` moves
 * away from `from`); 'vertical' grows the extents' y, height and thickness. Nothing shrinks below
 * MIN_EXTENT.
 */
export function resizeValue(
  value: Draft,
  fields: FieldEntry[],
  axis: 'horizontal' | 'vertical',
  delta: number,
): Draft {
  const grow = (v: number, by: number) => round(Math.max(MIN_EXTENT, v + by));
  let next = mapExtents(value, fields, (e) =>
    axis === 'horizontal' ? [grow(e[0], delta), e[1], grow(e[2], delta)] : [e[0], grow(e[1], delta), e[2]],
  );
  let scalars = false;
  for (const field of fields) {
    const current = value[field.key];
    if (field.model.kind !== 'number' || typeof current !== 'number') continue;
    const names = axis === 'horizontal' ? HORIZONTAL_SCALARS : VERTICAL_SCALARS;
    if (!names.has(field.key)) continue;
    next[field.key] = grow(current, field.key === 'radius' ? delta / 2 : delta);
    scalars = true;
  }
  const hasExtent = fields.some((f) => isExtentModel(f.model));
  if (axis === 'horizontal' && !hasExtent) next = lengthenSegment(next, fields, delta);
  return scalars || hasExtent || next !== value ? next : value;
}

/** Moves `to` along from→to by `delta` (a segment keeps at least MIN_EXTENT of length). */
function lengthenSegment(value: Draft, fields: FieldEntry[], delta: number): Draft {
  const keys = pointKeys(value, fields);
  if (!keys.includes('from') || !keys.includes('to')) return value;
  const from = asVec3(value.from) as Vec3;
  const to = asVec3(value.to) as Vec3;
  const d: Vec3 = [to[0] - from[0], to[1] - from[1], to[2] - from[2]];
  const length = Math.hypot(d[0], d[1], d[2]);
  if (length === 0) return value;
  const next = Math.max(MIN_EXTENT, length + delta);
  const k = next / length;
  return { ...value, to: [round(from[0] + d[0] * k), round(from[1] + d[1] * k), round(from[2] + d[2] * k)] };
}
