import type { Vec3 } from '../../core/vec';

/** How the editor looks at the level: straight down (orthographic) or from any side. */
export type CameraMode = 'top' | 'free';

/** The camera's pose, kept by the editor across play-tests. */
export interface CameraPose {
  mode: CameraMode;
  target: Vec3;
  /** Free camera: distance to the target, m; top view: the height of the view, m. */
  distance: number;
  /** The free camera's orbit angles (Babylon's ArcRotateCamera alpha and beta), radians. */
  alpha: number;
  beta: number;
}

export const DEFAULT_CAMERA: CameraPose = {
  mode: 'top',
  target: [0, 0, 4],
  distance: 24,
  alpha: -Math.PI / 2.4,
  beta: 1,
};

/** The top view's fixed heading: +x right, +z up on screen. */
export const TOP_ALPHA = -Math.PI / 2;

export function toggledMode(pose: CameraPose): CameraPose {
  return { ...pose, mode: pose.mode === 'top' ? 'free' : 'top' };
}

/** The wheel: each notch nearer or further by 12%, between 2 and 400 m. */
export function zoomed(pose: CameraPose, wheelDeltaY: number): CameraPose {
  const factor = Math.exp(Math.sign(wheelDeltaY) * 0.12);
  return { ...pose, distance: Math.min(400, Math.max(2, pose.distance * factor)) };
}

/** A right-drag of the free camera: dx turns it about the target, dy tilts it (above the ground). */
export function orbited(pose: CameraPose, dx: number, dy: number): CameraPose {
  return {
    ...pose,
    alpha: pose.alpha - dx * 0.01,
    beta: Math.min(Math.PI / 2 - 0.05, Math.max(0.05, pose.beta - dy * 0.01)),
  };
}

/**
 * A pan by a drag of (dx, dy) CSS pixels on a view `viewHeight` pixels tall: the ground under the
 * pointer follows it (top view exactly; the free camera about as much, at the target's distance).
 */
export function panned(pose: CameraPose, dx: number, dy: number, viewHeight: number): CameraPose {
  const metresPerPixel =
    (pose.mode === 'top' ? pose.distance : pose.distance * 0.8) / Math.max(1, viewHeight);
  const heading = pose.mode === 'top' ? TOP_ALPHA : pose.alpha;
  // The view's right and its forward along the ground (ArcRotateCamera: the eye at target + r·(cos α, ·, sin α)).
  const right: Vec3 = [-Math.sin(heading), 0, Math.cos(heading)];
  const forward: Vec3 = [-Math.cos(heading), 0, -Math.sin(heading)];
  const t = pose.target;
  return {
    ...pose,
    target: [
      t[0] - (right[0] * dx - forward[0] * dy) * metresPerPixel,
      t[1],
      t[2] - (right[2] * dx - forward[2] * dy) * metresPerPixel,
    ],
  };
}

/** Looks at the centre of `points` (the selection), or stays when there are none. */
export function focused(pose: CameraPose, points: Vec3[]): CameraPose {
  if (points.length === 0) return pose;
  const centre = [0, 1, 2].map((i) => points.reduce((s, p) => s + p[i], 0) / points.length) as Vec3;
  return { ...pose, target: centre };
}
