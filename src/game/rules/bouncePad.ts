import type { ElementOf } from '../levels/levelSchema';
import type { Vec3 } from '../../core/vec';

/** A bounce pad's top face and spring, as the rules use them. */
export interface PadSurface {
  minX: number;
  maxX: number;
  minZ: number;
  maxZ: number;
  /** y of the top face. */
  top: number;
  /** m/s: how fast the plate snaps up. */
  launchSpeed: number;
  maxSpeed: number;
}

export function padSurface(el: ElementOf<'bouncePad'>): PadSurface {
  const [x, y, z] = el.position;
  const [w, h, d] = el.size;
  return {
    minX: x - w / 2,
    maxX: x + w / 2,
    minZ: z - d / 2,
    maxZ: z + d / 2,
    top: y + h / 2,
    launchSpeed: el.launchSpeed,
    maxSpeed: el.maxSpeed,
  };
}

/**
 * The vertical speed a ball leaves the pad with. The plate is a heavy sprung slab snapping up at V
 * when struck; Newton's law of restitution holds in its frame: the ball approaches it at v_in + V
 * and leaves at e·(v_in + V), so in the world it leaves at
 *   v_out = e·v_in + (1 + e)·V,
 * e being the ball's own coefficient of restitution (the plate is far stiffer than the ball, so the
 * ball's deformation decides what is lost). Rubber (e = 0.9) goes highest, rock (0.1) lowest;
 * V = 0 is a plain floor, e·v_in. Capped at the pad's maxSpeed.
 */
export function padLaunchSpeed(restitution: number, impactSpeed: number, pad: PadSurface): number {
  const v = restitution * Math.max(0, impactSpeed) + (1 + restitution) * pad.launchSpeed;
  return Math.min(pad.maxSpeed, v);
}

/** How close (m) the ball's lowest point must come to the plate within a step to count as touching it. */
const CONTACT_SLOP = 0.01;

/**
 * The pad the ball strikes within the next step of `dt` seconds, or −1: its centre over the pad's
 * top face, not rising, and its lowest point reaching the plate by the end of the step. Found
 * before the physics step so the ball leaves at padLaunchSpeed instead of Havok's own bounce.
 */
export function padStruck(
  pads: readonly PadSurface[],
  position: Vec3,
  velocity: Vec3,
  radius: number,
  dt: number,
): number {
  if (velocity[1] > 0) return -1;
  for (let i = 0; i < pads.length; i++) {
    const p = pads[i];
    if (position[0] < p.minX || position[0] > p.maxX || position[2] < p.minZ || position[2] > p.maxZ)
      continue;
    const gap = position[1] - radius - p.top;
    // Below the plate by more than a radius: beside or under the pad, not on it.
    if (gap < -radius / 2) continue;
    if (gap + velocity[1] * dt <= CONTACT_SLOP) return i;
  }
  return -1;
}
