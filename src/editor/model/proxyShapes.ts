import type { FieldEntry } from './schemaForm';
import { asVec3, isExtentModel, isPointModel, moveValue, type Draft } from './transforms';
import type { Vec3 } from '../../core/vec';

/**
 * What the editor draws for an element, read from its fields as transforms.ts reads them (no
 * drawing code per type): a point with an extent is a box (turned by `rotationY`); a point with a
 * radius a cylinder (with a height) or a sphere; `from` and `to` a slab along the segment (with a
 * size: a box at `from`, its ghost at `to`, a line between); a lone point a marker sphere. Nested
 * objects (a gate's trigger) are drawn as ghosts. Pure, so Node tests read it.
 */
export interface ProxyShape {
  kind: 'box' | 'cylinder' | 'sphere';
  centre: Vec3;
  /** Box: its extents; cylinder: [diameter, height, diameter]; sphere: [diameter ×3]. */
  size: Vec3;
  /** Pitch about x and yaw about y, radians (Babylon's rotation order: yaw, then pitch). */
  rotation: Vec3;
  /** Drawn faint: a nested part, or where a mover goes. */
  ghost: boolean;
}

export interface ProxyLine {
  from: Vec3;
  to: Vec3;
}

export interface Proxy {
  shapes: ProxyShape[];
  lines: ProxyLine[];
}

/** A marker's diameter where nothing gives one (the spawn: the ball's 1 m), m. */
const MARKER_DIAMETER = 1;
/** A segment's cross-section where neither width, radius nor thickness gives it, m. */
const SEGMENT_WIDTH = 0.5;
const SEGMENT_THICKNESS = 0.3;

function numberField(value: Draft, key: string): number | undefined {
  const v = value[key];
  return typeof v === 'number' && Number.isFinite(v) && v > 0 ? v : undefined;
}

export function proxyOf(value: Draft, fields: FieldEntry[], ghost = false): Proxy {
  const proxy: Proxy = { shapes: [], lines: [] };
  const point = (key: string) =>
    fields.some((f) => f.key === key && isPointModel(f.model)) ? asVec3(value[key]) : null;
  const extent = fields.filter((f) => isExtentModel(f.model)).map((f) => asVec3(value[f.key]))[0] ?? null;
  const firstPoint = fields
    .filter((f) => isPointModel(f.model))
    .map((f) => asVec3(value[f.key]))
    .find((p) => p);
  const position = point('position') ?? (point('from') && point('to') ? null : (firstPoint ?? null));
  const from = point('from');
  const to = point('to');
  const radius = numberField(value, 'radius');
  const yaw = ((typeof value.rotationY === 'number' ? value.rotationY : 0) * Math.PI) / 180;

  if (position && extent) {
    proxy.shapes.push({ kind: 'box', centre: position, size: extent, rotation: [0, yaw, 0], ghost });
  } else if (from && to && extent) {
    proxy.shapes.push({ kind: 'box', centre: from, size: extent, rotation: [0, yaw, 0], ghost });
    proxy.shapes.push({ kind: 'box', centre: to, size: extent, rotation: [0, yaw, 0], ghost: true });
    proxy.lines.push({ from, to });
  } else if (from && to) {
    proxy.shapes.push(segmentBox(value, from, to, radius, ghost));
  } else if (position && radius !== undefined) {
    const height = numberField(value, 'height');
    proxy.shapes.push(
      height !== undefined
        ? {
            kind: 'cylinder',
            centre: position,
            size: [2 * radius, height, 2 * radius],
            rotation: [0, 0, 0],
            ghost,
          }
        : {
            kind: 'sphere',
            centre: position,
            size: [2 * radius, 2 * radius, 2 * radius],
            rotation: [0, 0, 0],
            ghost,
          },
    );
  } else if (position) {
    const d = MARKER_DIAMETER * (numberField(value, 'scale') ?? 1);
    proxy.shapes.push({ kind: 'sphere', centre: position, size: [d, d, d], rotation: [0, 0, 0], ghost });
  }
  for (const field of fields) {
    const nested = value[field.key];
    if (
      field.model.kind !== 'object' ||
      typeof nested !== 'object' ||
      nested === null ||
      Array.isArray(nested)
    )
      continue;
    const inner = proxyOf(nested as Draft, field.model.fields, true);
    proxy.shapes.push(...inner.shapes);
    proxy.lines.push(...inner.lines);
  }
  return proxy;
}

function segmentBox(
  value: Draft,
  from: Vec3,
  to: Vec3,
  radius: number | undefined,
  ghost: boolean,
): ProxyShape {
  const d: Vec3 = [to[0] - from[0], to[1] - from[1], to[2] - from[2]];
  const horizontal = Math.hypot(d[0], d[2]);
  const length = Math.hypot(horizontal, d[1]);
  const width = numberField(value, 'width') ?? (radius !== undefined ? 2 * radius : SEGMENT_WIDTH);
  const thickness =
    numberField(value, 'thickness') ?? (radius !== undefined ? 2 * radius : SEGMENT_THICKNESS);
  return {
    kind: 'box',
    centre: [(from[0] + to[0]) / 2, (from[1] + to[1]) / 2, (from[2] + to[2]) / 2],
    size: [width, thickness, Math.max(length, 0.01)],
    // Local +z along the segment: yaw turns it toward +x, a negative pitch lifts it (Babylon: +x pitch dips +z).
    rotation: [-Math.atan2(d[1], horizontal), Math.atan2(d[0], d[2]), 0],
    ghost,
  };
}

/** The lowest y of a proxy's solid (not ghost) shapes, or null when it has none. */
export function proxyBottom(proxy: Proxy): number | null {
  let bottom: number | null = null;
  for (const shape of proxy.shapes) {
    if (shape.ghost) continue;
    const pitch = shape.rotation[0];
    const halfY =
      shape.kind === 'box'
        ? Math.abs((shape.size[1] / 2) * Math.cos(pitch)) + Math.abs((shape.size[2] / 2) * Math.sin(pitch))
        : shape.size[1] / 2;
    const y = shape.centre[1] - halfY;
    bottom = bottom === null ? y : Math.min(bottom, y);
  }
  return bottom;
}

/** The highest y of a proxy's solid shapes, or null when it has none. */
export function proxyTop(proxy: Proxy): number | null {
  const solid = proxy.shapes.filter((s) => !s.ghost);
  if (solid.length === 0) return null;
  return Math.max(...solid.map((s) => s.centre[1] + s.size[1] / 2));
}

/** Lifts a value so its lowest solid part sits at `height` (a new box on the ground, not half in it). */
export function restOn(value: Draft, fields: FieldEntry[], height: number): Draft {
  const bottom = proxyBottom(proxyOf(value, fields));
  if (bottom === null) return value;
  return moveValue(value, fields, [0, Math.round((height - bottom) * 1e9) / 1e9, 0]);
}
