import type { Scene } from '@babylonjs/core/scene';
import { TargetCamera } from '@babylonjs/core/Cameras/targetCamera';
import { Vector3 } from '@babylonjs/core/Maths/math.vector';

/** Where the camera sits relative to the ball, in metres. */
export interface FollowCameraRig {
  distance: number;
  height: number;
  /** Extra height and distance while the view is raised (Space held). */
  raisedHeight: number;
  raisedDistance: number;
}

export const DEFAULT_RIG: FollowCameraRig = { distance: 8, height: 4.2, raisedHeight: 9, raisedDistance: 3 };

/**
 * The direction "forward" points for a view heading (quarter turns, 0..3).
 * Heading 0 looks along +z; each +1 turns the view 90° to the right, seen from above.
 */
export function headingForward(heading: number): Vector3 {
  const angle = (heading * Math.PI) / 2;
  return new Vector3(Math.sin(angle), 0, Math.cos(angle));
}

/** Exponential smoothing factor for `dt` seconds at `rate` per second: frame-rate independent. */
function damp(rate: number, dt: number): number {
  return 1 - Math.exp(-rate * dt);
}

/**
 * A chase camera. It eases toward the ball (so a bounce or an impact never
 * jolts the view), turns in animated quarter steps, rises while the view is
 * raised, and does nothing while the game is paused (update is not called).
 * `snapTo` is for respawns, where easing across the level would look wrong.
 */
export class FollowCamera {
  readonly camera: TargetCamera;
  private readonly target = new Vector3();
  private yaw = 0;
  private raise = 0;
  /** Settings (camera sensitivity, 0.25..4): multiplies how fast the view turns and rises. */
  sensitivity = 1;

  constructor(
    scene: Scene,
    private readonly rig: FollowCameraRig = DEFAULT_RIG,
  ) {
    this.camera = new TargetCamera('followCamera', new Vector3(0, 5, -8), scene);
    this.camera.minZ = 0.1;
    this.camera.maxZ = 800;
    this.camera.fov = 0.9;
  }

  snapTo(ball: Vector3, heading: number): void {
    this.target.copyFrom(ball);
    this.yaw = (heading * Math.PI) / 2;
    this.place();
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
    this.place();
  }

  private place(): void {
    const forward = new Vector3(Math.sin(this.yaw), 0, Math.cos(this.yaw));
    const distance = this.rig.distance - this.rig.raisedDistance * this.raise;
    const height = this.rig.height + this.rig.raisedHeight * this.raise;
    this.camera.position.copyFrom(this.target).subtractInPlace(forward.scale(distance));
    this.camera.position.y += height;
    this.camera.setTarget(this.target.add(new Vector3(0, 0.4, 0)));
  }

  dispose(): void {
    this.camera.dispose();
  }
}
