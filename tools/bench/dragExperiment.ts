import { CpuSolver } from '../../src/fluid/cpuSolver';
import { buildScene, parseScene } from '../../src/fluid/scene';

/** Size of the drag experiment: the report's, or the test's smaller one. */
export interface DragChannel {
  spacing: number;
  /** Sphere radius in spacings. */
  radius: number;
  /** Channel length and width (and depth) in radii; distance travelled in radii. */
  length: number;
  width: number;
  travel: number;
}

export const REPORT_CHANNEL: DragChannel = { spacing: 0.01, radius: 4, length: 15, width: 6, travel: 6 };
export const TEST_CHANNEL: DragChannel = { spacing: 0.02, radius: 3, length: 10, width: 5, travel: 4 };

/**
 * A sphere moved at constant `speed` along a channel (the game's setBodyState path: integrateBodies
 * off); the fluid's mean force against the motion over the second half of the run, as
 * C_d = F / (½ ρ v² π R²).
 */
export function dragAt(
  speed: number,
  channel: DragChannel = REPORT_CHANNEL,
): { cd: number; force: number; re: number; particles: number; spacing: number } {
  const d = channel.spacing;
  const R = channel.radius * d;
  const L = channel.length * R;
  const W = channel.width * R;
  const start: [number, number, number] = [3 * R, W / 2, W / 2];
  const scene = parseScene({
    domain: { min: [0, 0, 0], max: [L, W + 2 * R, W] },
    spacing: d,
    fluid: [{ min: [0, 0, 0], max: [L, W, W] }],
    bodies: [
      { shape: 'sphere', radius: R, density: 1000, position: start, velocity: [speed, 0, 0], fixed: true },
    ],
    duration: 1,
    recordEvery: 1,
  });
  const solver = new CpuSolver({ ...buildScene(scene), integrateBodies: false });
  const travel = channel.travel * R;
  const duration = travel / speed;
  let sum = 0;
  let samples = 0;
  while (solver.time < duration - 1e-9) {
    const dt = solver.step(undefined, duration - solver.time);
    const x = start[0] + speed * solver.time;
    solver.setBodyState(0, {
      position: [x, start[1], start[2]],
      orientation: [0, 0, 0, 1],
      velocity: [speed, 0, 0],
      angularVelocity: [0, 0, 0],
    });
    // Average over the second half of the run, once the wake has formed.
    if (solver.time > duration / 2) {
      sum += -solver.bodies[0].force[0] * dt;
      samples += dt;
    }
  }
  const force = sum / samples;
  const rho = solver.params.restDensity;
  return {
    force,
    cd: force / (0.5 * rho * speed * speed * Math.PI * R * R),
    re: (2 * R * speed) / 1e-6,
    particles: solver.count,
    spacing: d,
  };
}
