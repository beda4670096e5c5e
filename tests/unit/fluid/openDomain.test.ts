import { describe, expect, it } from 'vitest';
import { CpuSolver } from '../../../src/fluid/cpuSolver';
import { buildScene, parseScene } from '../../../src/fluid/scene';

describe('open domains (CPU reference)', () => {
  it('water running out through an open face is recycled into the respawn box: counted, never clamped, none lost', () => {
    const d = 0.02;
    const scene = parseScene({
      domain: {
        min: [0, 0, 0],
        max: [0.6, 0.5, 0.12],
        open: ['+x'],
        respawn: { min: [0.02, 0.38, 0.01], max: [0.3, 0.46, 0.11] },
      },
      spacing: d,
      fluid: [{ min: [0, 0, 0], max: [0.3, 0.3, 0.12] }],
      duration: 1,
      recordEvery: 1,
    });
    const solver = new CpuSolver(buildScene(scene));
    const count = solver.count;
    solver.advance(0.8);
    expect(solver.count).toBe(count);
    expect(solver.recycled, 'some water left through +x').toBeGreaterThan(20);
    expect(solver.escaped, 'the closed walls still hold').toBe(0);
    // Nothing rests in a wall layer at the open face: no particle sits on the +x safety net.
    let onFace = 0;
    for (let i = 0; i < solver.count; i++)
      if (solver.positions[4 * i] >= solver.domain.max[0] - 1e-6) onFace++;
    expect(onFace).toBe(0);
  });
});
