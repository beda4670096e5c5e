import { describe, expect, it } from 'vitest';
import { CpuSolver } from '../../../src/fluid/cpuSolver';
import { buildScene } from '../../../src/fluid/scene';
import { loadScene } from './helpers';

describe('determinism', () => {
  it('the same scene run twice gives bit-identical state', () => {
    const scene = loadScene('block-into-pool', { spacing: 0.04, jitter: 0.2 });
    const run = (): CpuSolver => {
      const solver = new CpuSolver(buildScene(scene));
      solver.advance(0.3);
      solver.updateForces();
      return solver;
    };
    const a = run();
    const b = run();
    expect(a.stepCount).toBe(b.stepCount);
    expect(a.time).toBe(b.time);
    expect(Buffer.from(a.positions.buffer).equals(Buffer.from(b.positions.buffer))).toBe(true);
    expect(Buffer.from(a.velocities.buffer).equals(Buffer.from(b.velocities.buffer))).toBe(true);
    expect(Buffer.from(a.densities.buffer).equals(Buffer.from(b.densities.buffer))).toBe(true);
    expect(Array.from(a.ids)).toEqual(Array.from(b.ids));
    // And the fluid moved, so equality is not trivial.
    const first = new CpuSolver(buildScene(scene));
    expect(Buffer.from(first.positions.buffer).equals(Buffer.from(a.positions.buffer))).toBe(false);
  });
});
