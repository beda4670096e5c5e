import type { LevelData } from '../../game/levels';
import type { Vec3 } from '../../core/vec';
import { courseFootprints, type Footprint } from './courseBounds';

/** How far below the last course top it passed the ball must drop, off the course, to count as falling (m). */
const DROP = 1.5;
/** How near a footprint (horizontally) the ball still counts as on the course (m). */
const NEAR = 0.8;

/**
 * Tells when the ball has left the course for good, from its position each tick (pure, tested in
 * Node): off every footprint and more than 1.5 m under the last course top it was over, or under
 * the bottom of the footprints it is over (fallen through a gap), or within 2 m of the kill height.
 * `progress` runs 0 → 1 from the moment it fell to the kill height: the fade to black.
 */
export class FallWatch {
  private readonly footprints: Footprint[];
  private lastTop: number;
  /** The ball's y when the fall began, or null while it is on the course. */
  private fallFrom: number | null = null;
  private fraction = 0;

  constructor(private readonly level: LevelData) {
    this.footprints = courseFootprints(level);
    this.lastTop = level.spawn.position[1];
  }

  get falling(): boolean {
    return this.fallFrom !== null;
  }

  /** 0 on the course, rising to 1 as the falling ball reaches the kill height. */
  get progress(): number {
    return this.fraction;
  }

  observe(ball: Readonly<Vec3>): void {
    const [x, y, z] = ball;
    let top = -Infinity;
    let bottom = Infinity;
    for (const f of this.footprints) {
      const dx = Math.max(f.minX - x, 0, x - f.maxX);
      const dz = Math.max(f.minZ - z, 0, z - f.maxZ);
      if (Math.hypot(dx, dz) > NEAR) continue;
      // Only what lies under the ball (or around it) carries it: a wall high above does not.
      if (f.bottom > y + 1) continue;
      top = Math.max(top, f.top);
      bottom = Math.min(bottom, f.bottom);
    }
    const over = top > -Infinity;
    if (over && y >= bottom - 0.5) this.lastTop = top;
    const fallen = (over ? y < bottom - 0.5 : y < this.lastTop - DROP) || y < this.level.killHeight + 2;
    if (!fallen) {
      this.fallFrom = null;
      this.fraction = 0;
      return;
    }
    if (this.fallFrom === null) this.fallFrom = y;
    const span = Math.max(0.5, this.fallFrom - this.level.killHeight);
    this.fraction = Math.min(1, Math.max(0, (this.fallFrom - y) / span));
  }

  /** After a respawn: on the course again, wherever that is. */
  reset(ball: Readonly<Vec3>): void {
    this.fallFrom = null;
    this.fraction = 0;
    this.lastTop = ball[1];
  }
}
