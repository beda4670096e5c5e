import type { Box } from '../../core/box';
import type { Vec3 } from '../../core/vec';
import type { ElementOf, LevelData } from './levelSchema';

/** Push boxes and planks a level with water may have: the GPU solver's 16 bodies, less the ball. */
export const MAX_FLOATING_BODIES = 15;

/** One plank of a floating bridge, in world space. */
export interface Plank {
  position: Vec3;
  /** Degrees about +y (the engine's yawQuat convention): the plank's local +z runs from `from` to `to`. */
  yaw: number;
  /** Across (x), thick (y), along (z), in the plank's frame. */
  size: Vec3;
  mass: number;
}

/** The planks of a floating bridge, evenly spaced along its span with `gap` between neighbours. */
export function floatingBridgePlanks(el: ElementOf<'floatingBridge'>): Plank[] {
  const dx = el.to[0] - el.from[0];
  const dz = el.to[2] - el.from[2];
  const span = Math.hypot(dx, dz);
  const length = (span - (el.planks + 1) * el.gap) / el.planks;
  if (!(length > 0)) throw new Error(`${el.id}: ${el.planks} planks and their gaps do not fit in ${span} m`);
  const yaw = (Math.atan2(dx, dz) * 180) / Math.PI;
  const size: Vec3 = [el.width, el.thickness, length];
  const mass = el.density * el.width * el.thickness * length;
  return Array.from({ length: el.planks }, (_, i) => {
    const t = (el.gap + length / 2 + i * (length + el.gap)) / span;
    return {
      position: [
        el.from[0] + t * (el.to[0] - el.from[0]),
        el.from[1] + t * (el.to[1] - el.from[1]),
        el.from[2] + t * (el.to[2] - el.from[2]),
      ],
      yaw,
      size,
      mass,
    };
  });
}

/** Where a raft starts: at `from`, floating at its own draft (density/1000 of its height under the surface). */
export function raftStart(el: ElementOf<'raft'>): Omit<FloatingBody, 'id'> {
  const [w, h, l] = el.size;
  const draft = Math.min(1, el.density / 1000) * h;
  return {
    position: [el.from[0], el.from[1] - draft + h / 2, el.from[2]],
    yaw: 0,
    size: [w, h, l],
    mass: el.density * w * h * l,
  };
}

/** A rigid box a pool couples besides the ball: a push box, a floating plank or a raft. */
export interface FloatingBody {
  /** The push box's id, or `<bridge id>-<plank index>`. */
  id: string;
  position: Vec3;
  yaw: number;
  size: Vec3;
  mass: number;
}

/**
 * The bodies the water couples besides the ball, in level order: each push box, each plank of
 * each floating bridge, each raft. The simulation's body entities follow the same order.
 */
export function floatingBodies(level: LevelData): FloatingBody[] {
  return level.elements.flatMap((e): FloatingBody[] => {
    if (e.type === 'pushBox') return [{ id: e.id, position: e.position, yaw: 0, size: e.size, mass: e.mass }];
    if (e.type === 'floatingBridge')
      return floatingBridgePlanks(e).map((p, i) => ({ id: `${e.id}-${i}`, ...p }));
    if (e.type === 'raft') return [{ id: e.id, ...raftStart(e) }];
    return [];
  });
}

/**
 * An element that moves on its own script: a moving platform between `from` and `to`, or a gate
 * sinking by its height into the floor. In a pool it is a body whose state the script sets: the
 * water feels it and is pushed by it, and does not push back.
 */
export interface MovingSolid {
  id: string;
  /** Its centre where the level starts it. */
  position: Vec3;
  size: Vec3;
  /** Everything its box covers over its whole motion. */
  sweep: Box;
}

export function movingSolids(level: LevelData): MovingSolid[] {
  const sweepOf = (centres: readonly Vec3[], size: Vec3) => ({
    min: [0, 1, 2].map((a) => Math.min(...centres.map((c) => c[a])) - size[a] / 2) as Vec3,
    max: [0, 1, 2].map((a) => Math.max(...centres.map((c) => c[a])) + size[a] / 2) as Vec3,
  });
  return level.elements.flatMap((e): MovingSolid[] => {
    if (e.type === 'movingPlatform')
      return [{ id: e.id, position: e.from, size: e.size, sweep: sweepOf([e.from, e.to], e.size) }];
    if (e.type === 'gate') {
      const open: Vec3 = [e.position[0], e.position[1] - e.size[1], e.position[2]];
      return [{ id: e.id, position: e.position, size: e.size, sweep: sweepOf([e.position, open], e.size) }];
    }
    return [];
  });
}
