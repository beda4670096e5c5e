import type { Scene } from '@babylonjs/core/scene';
import type { AbstractMesh } from '@babylonjs/core/Meshes/abstractMesh';
import { TargetCamera } from '@babylonjs/core/Cameras/targetCamera';
import { Ray } from '@babylonjs/core/Culling/ray';
import '@babylonjs/core/Culling/ray';
import { Vector3 } from '@babylonjs/core/Maths/math.vector';
import { Color3 } from '@babylonjs/core/Maths/math.color';
import { boxAround, strictlyInsideBox, type Box } from '../core/box';
import type { LevelData } from '../game/levels';
import { FallWatch } from './nature/fallWatch';
import { ScreenVeil } from './screenVeil';

/** Where the camera sits relative to the ball, in metres. */
export interface FollowCameraRig {
  distance: number;
  height: number;
  /** Extra height and distance while the view is raised (Space held). */
  raisedHeight: number;
  raisedDistance: number;
}

export const DEFAULT_RIG: FollowCameraRig = { distance: 8, height: 4.2, raisedHeight: 9, raisedDistance: 3 };

export interface FollowCameraOptions {
  rig?: FollowCameraRig;
  /** Shorter fades (and no other motion is added). */
  reducedMotion?: boolean;
}

/** Reads the camera options from the game settings where they have them (falls back to defaults). */
export function cameraOptionsFrom(settings: object): FollowCameraOptions {
  const reduced = (settings as { reducedMotion?: unknown }).reducedMotion;
  return typeof reduced === 'boolean' ? { reducedMotion: reduced } : {};
}

/** The nearest the camera comes to the ball when something blocks the view, m. */
const MIN_DISTANCE = 1.2;
/** How far in front of a blocking surface the camera stops, m. */
const WALL_MARGIN = 0.35;
/** Half the width of the bundle of rays that stands in for a sphere cast, m. */
const CAST_RADIUS = 0.25;
const UNDERWATER_TINT = 'rgb(20, 80, 130)';
const UNDERWATER_FOG = new Color3(0.1, 0.32, 0.48);

/** Exponential smoothing factor for `dt` seconds at `rate` per second: frame-rate independent. */
function damp(rate: number, dt: number): number {
  return 1 - Math.exp(-rate * dt);
}

/**
 * A chase camera that never loses the ball. It eases toward the ball (so a bounce or an impact
 * never jolts the view), turns in animated quarter steps, rises while the view is raised, and does
 * nothing while the game is paused (update is not called). `snapTo` is for respawns and tests.
 *
 * - Occlusion: a ray from the ball to where the camera wants to be, against the pickable, opaque
 *   level meshes; when it hits, the camera moves in to just before the hit (and eases back out).
 *   The nature is not pickable and is placed clear of the camera's path.
 * - Under water (the camera inside a water element's box): a blue veil and blue fog, never a wall.
 * - After a fall (FallWatch, fed every tick by `observe`): the camera stays where it was at the
 *   edge and keeps looking at the ball while the screen fades to black by the kill height; after
 *   the respawn it fades back in (shorter with reduced motion).
 */
export class FollowCamera {
  readonly camera: TargetCamera;
  /** Switch off the occlusion test (tests compare with and without). */
  avoidOcclusion = true;
  private readonly target = new Vector3();
  private readonly look = new Vector3();
  private readonly wanted = new Vector3();
  private yaw = 0;
  private raise = 0;
  /** Fraction of the rig's distance the camera keeps (1 = unobstructed). */
  private reach = 1;
  private ball: AbstractMesh | null = null;
  private waters: Box[] = [];
  private fall: FallWatch | null = null;
  private frozen: Vector3 | null = null;
  private fadeInFrom = -Infinity;
  private readonly veil: ScreenVeil;
  private readonly rig: FollowCameraRig;
  private readonly reducedMotion: boolean;
  private fog: { color: Color3; density: number } | null = null;
  /** Whether the last placement was pulled in by an occluder, and whether it is under water. */
  occluded = false;
  underwater = false;
  /** Settings (camera sensitivity, 0.25..4): multiplies how fast the view turns and rises. */
  sensitivity = 1;

  constructor(
    private readonly scene: Scene,
    options: FollowCameraOptions | FollowCameraRig = {},
  ) {
    const opts: FollowCameraOptions = 'distance' in options ? { rig: options } : options;
    this.rig = opts.rig ?? DEFAULT_RIG;
    this.reducedMotion = opts.reducedMotion ?? false;
    this.camera = new TargetCamera('followCamera', new Vector3(0, 5, -8), scene);
    this.camera.minZ = 0.1;
    this.camera.maxZ = 800;
    this.camera.fov = 0.9;
    this.veil = new ScreenVeil(scene.getEngine().getRenderingCanvas());
    // The level's scene goes as a whole: the veil (a DOM layer) goes with it.
    scene.onDisposeObservable.addOnce(() => this.veil.dispose());
  }

  /** Where the camera would be with nothing in the way (tests put occluders between it and the ball). */
  unobstructedPosition(): Vector3 {
    return this.wanted.clone();
  }

  /** The point the camera looks at: 0.4 m above the ball. */
  lookPoint(): Vector3 {
    return this.look.clone();
  }

  /** The level the camera works in: its ball (never an occluder), water boxes and fall edges. */
  setCourse(level: LevelData, ball: AbstractMesh): void {
    this.ball = ball;
    this.fall = new FallWatch(level);
    this.waters = level.elements.filter((e) => e.type === 'water').map((e) => boxAround(e.position, e.size));
  }

  /** Every fixed tick, with the ball's position after it: watches for a fall off the course. */
  observe(ball: readonly [number, number, number]): void {
    if (!this.fall) return;
    this.fall.observe(ball);
    if (this.fall.falling && !this.frozen) this.frozen = this.camera.position.clone();
    if (!this.fall.falling) this.frozen = null;
  }

  /** The ball came back (respawn): follow again, and fade the screen back in. */
  respawned(ball: readonly [number, number, number]): void {
    const wasDark = this.fall?.falling ?? false;
    this.fall?.reset(ball);
    this.frozen = null;
    if (wasDark || this.veil.opacity > 0.05) this.fadeInFrom = performance.now();
  }

  get falling(): boolean {
    return this.frozen !== null;
  }

  snapTo(ball: Vector3, heading: number): void {
    this.target.copyFrom(ball);
    this.yaw = (heading * Math.PI) / 2;
    this.reach = 1;
    this.place(true);
  }

  /** Eases toward the ball; `dt` is wall-clock seconds since the last frame. */
  update(ball: Vector3, heading: number, raised: boolean, dt: number): void {
    const step = Math.min(dt, 0.1);
    // Follow the ball faster horizontally than vertically: bounces stay calm.
    const horizontal = damp(8, step);
    const vertical = damp(3, step);
    this.target.x += (ball.x - this.target.x) * horizontal;
    this.target.z += (ball.z - this.target.z) * horizontal;
    this.target.y += (ball.y - this.target.y) * vertical;
    // Turn along the shortest way to the wanted quarter heading.
    const wanted = (heading * Math.PI) / 2;
    let delta = wanted - this.yaw;
    delta = Math.atan2(Math.sin(delta), Math.cos(delta));
    this.yaw += delta * damp(10 * this.sensitivity, step);
    this.raise += ((raised ? 1 : 0) - this.raise) * damp(6 * this.sensitivity, step);
    this.place(false, step);
  }

  private place(snap: boolean, dt = 0): void {
    const forward = new Vector3(Math.sin(this.yaw), 0, Math.cos(this.yaw));
    const distance = this.rig.distance - this.rig.raisedDistance * this.raise;
    const height = this.rig.height + this.rig.raisedHeight * this.raise;
    this.look.copyFrom(this.target);
    this.look.y += 0.4;
    if (this.frozen) {
      // Fallen: hold still at the edge and watch the ball go.
      this.camera.position.copyFrom(this.frozen);
      this.camera.setTarget(this.look);
      this.occluded = false;
      this.updateVeil();
      return;
    }
    this.wanted.copyFrom(this.target).subtractInPlace(forward.scale(distance));
    this.wanted.y += height;
    const offset = this.wanted.subtract(this.look);
    const full = offset.length();
    const free = this.avoidOcclusion ? this.freeReach(offset, full) : 1;
    // In at once (the ball must never be hidden), back out gently.
    this.reach = snap || free < this.reach ? free : this.reach + (free - this.reach) * damp(2.5, dt);
    this.occluded = free < 0.999;
    this.camera.position.copyFrom(this.look).addInPlace(offset.scale(this.reach));
    this.camera.setTarget(this.look);
    this.updateVeil();
  }

  /**
   * The fraction of `offset` (from the ball's look point to the wanted camera) that is free of level
   * geometry: five parallel rays (the centre and four 0.25 m off it, across and up) stand in for a
   * sphere cast, so the camera does not graze a wall's edge with its near plane.
   */
  private freeReach(offset: Vector3, length: number): number {
    if (length < 1e-6) return 1;
    const direction = offset.scale(1 / length);
    const across = Vector3.Cross(direction, Vector3.Up());
    if (across.lengthSquared() < 1e-6) across.set(1, 0, 0);
    across.normalize().scaleInPlace(CAST_RADIUS);
    const up = Vector3.Cross(across, direction).normalize().scaleInPlace(CAST_RADIUS);
    let nearest = Infinity;
    for (const shift of [Vector3.Zero(), across, across.negate(), up, up.negate()]) {
      const ray = new Ray(this.look.add(shift), direction, length + WALL_MARGIN);
      const hit = this.scene.pickWithRay(ray, (mesh) => this.blocks(mesh), false);
      if (hit?.hit && hit.distance !== undefined) nearest = Math.min(nearest, hit.distance);
    }
    if (nearest === Infinity) return 1;
    const allowed = Math.max(MIN_DISTANCE, nearest - WALL_MARGIN);
    return Math.min(1, allowed / length);
  }

  /** Opaque, visible, pickable level meshes block the view; the ball, water and glassy markers do not. */
  private blocks(mesh: AbstractMesh): boolean {
    if (mesh === this.ball || !mesh.isPickable || !mesh.isVisible || !mesh.isEnabled()) return false;
    if (mesh.visibility < 0.5 || (mesh.material?.alpha ?? 1) < 0.99) return false;
    if (mesh.name.startsWith('water') || mesh.hasThinInstances) return false;
    return true;
  }

  /** The fall's black and the water's blue, and the scene's fog under water. */
  private updateVeil(): void {
    const p = this.camera.position;
    // Strictly inside: a camera exactly on the water's surface is still above it.
    this.underwater = this.waters.some((w) => strictlyInsideBox([p.x, p.y, p.z], w));
    this.setUnderwaterFog(this.underwater);
    const fadeSeconds = this.reducedMotion ? 0.2 : 0.6;
    const sinceRespawn = (performance.now() - this.fadeInFrom) / 1000;
    const fadeIn = sinceRespawn >= 0 && sinceRespawn < fadeSeconds ? 1 - sinceRespawn / fadeSeconds : 0;
    const dark = Math.max(this.fall?.progress ?? 0, fadeIn);
    if (dark > 0.001) this.veil.set('rgb(0, 0, 0)', Math.pow(dark, 0.7));
    else if (this.underwater) this.veil.set(UNDERWATER_TINT, 0.35);
    else this.veil.set('rgb(0, 0, 0)', 0);
  }

  private setUnderwaterFog(on: boolean): void {
    if (on && !this.fog) {
      this.fog = { color: this.scene.fogColor.clone(), density: this.scene.fogDensity };
      this.scene.fogColor = UNDERWATER_FOG;
      this.scene.fogDensity = 0.09;
    } else if (!on && this.fog) {
      this.scene.fogColor = this.fog.color;
      this.scene.fogDensity = this.fog.density;
      this.fog = null;
    }
  }

  /** What the tests read (docs/test-api.md, `camera()`). */
  probe(): {
    position: number[];
    target: number[];
    falling: boolean;
    occluded: boolean;
    underwater: boolean;
    veil: { color: string; opacity: number };
  } {
    const p = this.camera.position;
    return {
      position: [p.x, p.y, p.z],
      target: [this.look.x, this.look.y, this.look.z],
      falling: this.falling,
      occluded: this.occluded,
      underwater: this.underwater,
      veil: { color: this.veil.color, opacity: this.veil.opacity },
    };
  }

  dispose(): void {
    this.setUnderwaterFog(false);
    this.veil.dispose();
    this.camera.dispose();
  }
}
