import type { LevelData, LevelElement } from '../game/levels';
import type { Vec3 } from '../core/vec';
import { fanHousing } from '../game/rules/airFlow';

/** What the ball rolls on, as the level names its looks (bridges are wooden planks). */
export type GroundSurface = 'stone' | 'wood' | 'grass' | 'metal';

/** How far the ball's lowest point may sit from a top face and still count as on it, m. */
const ON_TOP = 0.2;

/**
 * The surface under the ball, from the level's static geometry (boxes, cylinders, ramps,
 * bridges, rails): the element whose top the ball rests on, or null in the air. Moving
 * platforms and push boxes move, so they are not looked up; they sound as stone.
 */
export function surfaceUnder(level: LevelData, position: Vec3, radius: number): GroundSurface | null {
  let best: { surface: GroundSurface; gap: number } | null = null;
  for (const element of level.elements) {
    const hit = contact(element, position, radius);
    if (hit && (!best || hit.gap < best.gap)) best = hit;
  }
  return best?.surface ?? null;
}

function contact(e: LevelElement, p: Vec3, r: number): { surface: GroundSurface; gap: number } | null {
  const bottom = p[1] - r;
  switch (e.type) {
    case 'box': {
      // World to box frame: the inverse of the mesh's yaw (RotationYawPitchRoll, fluid/geometry yawQuat).
      const a = (e.rotationY * Math.PI) / 180;
      const dx = p[0] - e.position[0];
      const dz = p[2] - e.position[2];
      const lx = dx * Math.cos(a) - dz * Math.sin(a);
      const lz = dx * Math.sin(a) + dz * Math.cos(a);
      if (Math.abs(lx) > e.size[0] / 2 || Math.abs(lz) > e.size[2] / 2) return null;
      return near(e.surface, bottom - (e.position[1] + e.size[1] / 2));
    }
    case 'bouncePad':
    case 'fan': {
      // The pad's rubber plate and a fan's grille ring like the metal they are set in.
      const { center, size } = e.type === 'fan' ? fanHousing(e) : { center: e.position, size: e.size };
      if (Math.abs(p[0] - center[0]) > size[0] / 2 || Math.abs(p[2] - center[2]) > size[2] / 2) return null;
      return near('metal', bottom - (center[1] + size[1] / 2));
    }
    case 'cylinder': {
      if (Math.hypot(p[0] - e.position[0], p[2] - e.position[2]) > e.radius) return null;
      return near(e.surface, bottom - (e.position[1] + e.height / 2));
    }
    case 'ramp':
    case 'bridge': {
      const [fx, fy, fz] = e.from;
      const [tx, ty, tz] = e.to;
      const ux = tx - fx;
      const uz = tz - fz;
      const length2 = ux * ux + uz * uz;
      if (length2 === 0) return null;
      const t = ((p[0] - fx) * ux + (p[2] - fz) * uz) / length2;
      if (t < 0 || t > 1) return null;
      const lateral = Math.abs((p[0] - fx) * uz - (p[2] - fz) * ux) / Math.sqrt(length2);
      if (lateral > e.width / 2) return null;
      // On a slope the centre sits r/cos θ above the surface: allow for it.
      const slope = Math.abs(ty - fy) / Math.sqrt(length2);
      const lift = r * (Math.sqrt(1 + slope * slope) - 1);
      return near(e.type === 'bridge' ? 'wood' : e.surface, bottom - lift - (fy + (ty - fy) * t));
    }
    case 'rail': {
      const d = distanceToSegment(p, e.from, e.to);
      return near(e.surface, d - r - e.radius);
    }
    default:
      return null;
  }
}

function near(surface: GroundSurface, gap: number): { surface: GroundSurface; gap: number } | null {
  return gap > -ON_TOP && gap < ON_TOP ? { surface, gap: Math.abs(gap) } : null;
}

function distanceToSegment(p: Vec3, a: Vec3, b: Vec3): number {
  const ab = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
  const ap = [p[0] - a[0], p[1] - a[1], p[2] - a[2]];
  const len2 = ab[0] ** 2 + ab[1] ** 2 + ab[2] ** 2;
  const t = len2 > 0 ? Math.min(1, Math.max(0, (ap[0] * ab[0] + ap[1] * ab[1] + ap[2] * ab[2]) / len2)) : 0;
  return Math.hypot(ap[0] - ab[0] * t, ap[1] - ab[1] * t, ap[2] - ab[2] * t);
}
