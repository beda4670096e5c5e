import type { Vec3 } from '../../core/vec';

/** The grid: a step in metres and whether placing, moving and resizing snap to it. */
export interface GridSettings {
  step: number;
  enabled: boolean;
}

export const GRID_STEPS = [0.25, 0.5, 1, 2] as const;
export const DEFAULT_GRID: GridSettings = { step: 0.5, enabled: true };
/** How far one key press moves or resizes with the grid off, m. */
export const FREE_STEP = 0.1;
/** Quarter turns with the grid on; this many degrees with it off. */
export const FREE_ROTATION_DEGREES = 15;

/** `value` to the nearest multiple of `step` (float dust removed: 0.1 + 0.2 snaps to 0.3). */
export function snapValue(value: number, step: number): number {
  if (!(step > 0)) return value;
  const snapped = Math.round(value / step) * step;
  return Math.round(snapped * 1e9) / 1e9 || 0;
}

/** Snaps each coordinate when the grid is on; returns the point as it is otherwise. */
export function snapPoint(point: Vec3, grid: GridSettings): Vec3 {
  if (!grid.enabled) return [point[0], point[1], point[2]];
  return [snapValue(point[0], grid.step), snapValue(point[1], grid.step), snapValue(point[2], grid.step)];
}

/**
 * The move of a drag: where the grabbed anchor would go (`anchor + raw`), snapped on x and z when
 * the grid is on (a drag stays at its height), minus where it was.
 */
export function snappedDragDelta(anchor: Vec3, raw: Vec3, grid: GridSettings): Vec3 {
  const target: Vec3 = [anchor[0] + raw[0], anchor[1] + raw[1], anchor[2] + raw[2]];
  if (!grid.enabled) return raw;
  const x = snapValue(target[0], grid.step);
  const z = snapValue(target[2], grid.step);
  return [round(x - anchor[0]), raw[1], round(z - anchor[2])];
}

/** A key press's step: the grid's step with the grid on, FREE_STEP with it off. */
export function nudgeStep(grid: GridSettings): number {
  return grid.enabled ? grid.step : FREE_STEP;
}

export function rotationStep(grid: GridSettings): number {
  return grid.enabled ? 90 : FREE_ROTATION_DEGREES;
}

function round(v: number): number {
  return Math.round(v * 1e9) / 1e9;
}
