import type { SceneDescription } from '../../../../src/fluid/scene';

/** A dam break: a block of water against the left wall of a longer tank. */
export function damBreakScene(
  spacing: number,
  size: [number, number, number] = [0.2, 0.3, 0.1],
): SceneDescription {
  const [w, hgt, depth] = size;
  return {
    name: 'gpu-dam-break',
    domain: { min: [0, 0, 0], max: [2.5 * w, 1.3 * hgt, depth] },
    spacing,
    fluid: [{ min: [0, 0, 0], max: [w, hgt, depth] }],
    duration: 0.1,
    recordEvery: 0.05,
  };
}
