import type { LevelData, LevelElement } from '../../game/levels';
import { fanHousing } from '../../game/rules/airFlow';

/** The ground plan of one course element: an axis-aligned rectangle in x–z and its top and bottom y. */
export interface Footprint {
  minX: number;
  maxX: number;
  minZ: number;
  maxZ: number;
  top: number;
  bottom: number;
}

function rect(cx: number, cz: number, hx: number, hz: number, top: number, bottom: number): Footprint {
  return { minX: cx - hx, maxX: cx + hx, minZ: cz - hz, maxZ: cz + hz, top, bottom };
}

/** A box of half sizes (hx, hz) turned by `degrees` about y: the rectangle that holds it. */
function turned(hx: number, hz: number, degrees: number): [number, number] {
  const a = (degrees * Math.PI) / 180;
  const c = Math.abs(Math.cos(a));
  const s = Math.abs(Math.sin(a));
  return [hx * c + hz * s, hx * s + hz * c];
}

/** A segment from `from` to `to` of half width `half`: the rectangle around it. */
function segment(from: readonly number[], to: readonly number[], half: number, below: number): Footprint {
  return {
    minX: Math.min(from[0], to[0]) - half,
    maxX: Math.max(from[0], to[0]) + half,
    minZ: Math.min(from[2], to[2]) - half,
    maxZ: Math.max(from[2], to[2]) + half,
    top: Math.max(from[1], to[1]),
    bottom: Math.min(from[1], to[1]) - below,
  };
}

function elementFootprint(el: LevelElement): Footprint | null {
  switch (el.type) {
    case 'fan': {
      const { center, size } = fanHousing(el);
      return rect(
        center[0],
        center[2],
        size[0] / 2,
        size[2] / 2,
        center[1] + size[1] / 2,
        center[1] - size[1] / 2,
      );
    }
    case 'box':
    case 'gate':
    case 'pushBox':
    case 'bouncePad':
    case 'water': {
      const [x, y, z] = el.position;
      const [hx, hz] = turned(el.size[0] / 2, el.size[2] / 2, el.type === 'box' ? el.rotationY : 0);
      return rect(x, z, hx, hz, y + el.size[1] / 2, y - el.size[1] / 2);
    }
    case 'cylinder': {
      const [x, y, z] = el.position;
      return rect(x, z, el.radius, el.radius, y + el.height / 2, y - el.height / 2);
    }
    case 'ramp':
      return segment(el.from, el.to, el.width / 2, el.thickness);
    case 'bridge':
      return segment(el.from, el.to, el.width / 2, 0.3);
    case 'rail':
      return segment(el.from, el.to, el.radius, el.radius);
    case 'movingPlatform': {
      const hx = el.size[0] / 2;
      const hz = el.size[2] / 2;
      const a = rect(
        el.from[0],
        el.from[2],
        hx,
        hz,
        el.from[1] + el.size[1] / 2,
        el.from[1] - el.size[1] / 2,
      );
      const b = rect(el.to[0], el.to[2], hx, hz, el.to[1] + el.size[1] / 2, el.to[1] - el.size[1] / 2);
      return {
        minX: Math.min(a.minX, b.minX),
        maxX: Math.max(a.maxX, b.maxX),
        minZ: Math.min(a.minZ, b.minZ),
        maxZ: Math.max(a.maxZ, b.maxZ),
        top: Math.max(a.top, b.top),
        bottom: Math.min(a.bottom, b.bottom),
      };
    }
    default:
      // Markers (switchers, checkpoints, lives, geysers, decorations) sit on the geometry above.
      return null;
  }
}

/** Every solid element's ground plan, plus the spawn and the goal. */
export function courseFootprints(level: LevelData): Footprint[] {
  const out: Footprint[] = [];
  for (const el of level.elements) {
    const f = elementFootprint(el);
    if (f) out.push(f);
  }
  const [sx, sy, sz] = level.spawn.position;
  out.push(rect(sx, sz, 0.5, 0.5, sy, sy - 1));
  const [gx, gy, gz] = level.goal.position;
  out.push(
    rect(
      gx,
      gz,
      level.goal.size[0] / 2,
      level.goal.size[2] / 2,
      gy + level.goal.size[1] / 2,
      gy - level.goal.size[1] / 2,
    ),
  );
  return out;
}

/** Horizontal distance from (x, z) to the nearest footprint (0 inside one). */
export function distanceToCourse(footprints: readonly Footprint[], x: number, z: number): number {
  let best = Infinity;
  for (const f of footprints) {
    const dx = Math.max(f.minX - x, 0, x - f.maxX);
    const dz = Math.max(f.minZ - z, 0, z - f.maxZ);
    const d = Math.hypot(dx, dz);
    if (d < best) best = d;
  }
  return best;
}

/** The highest top among the footprints within `reach` of (x, z) horizontally, or null. */
export function courseTopNear(
  footprints: readonly Footprint[],
  x: number,
  z: number,
  reach: number,
): number | null {
  let best: number | null = null;
  for (const f of footprints) {
    const dx = Math.max(f.minX - x, 0, x - f.maxX);
    const dz = Math.max(f.minZ - z, 0, z - f.maxZ);
    if (Math.hypot(dx, dz) <= reach && (best === null || f.top > best)) best = f.top;
  }
  return best;
}

/** Points on the course's tops about `step` m apart: where the ball can be. */
export function coursePoints(footprints: readonly Footprint[], step = 2): [number, number, number][] {
  const out: [number, number, number][] = [];
  for (const f of footprints) {
    const nx = Math.max(1, Math.ceil((f.maxX - f.minX) / step));
    const nz = Math.max(1, Math.ceil((f.maxZ - f.minZ) / step));
    for (let i = 0; i <= nx; i++)
      for (let j = 0; j <= nz; j++)
        out.push([f.minX + ((f.maxX - f.minX) * i) / nx, f.top, f.minZ + ((f.maxZ - f.minZ) * j) / nz]);
  }
  return out;
}
