import { describe, expect, it } from 'vitest';
import { CpuSolver } from '../../../src/fluid/cpuSolver';
import { frontPercentile } from '../../../src/fluid/diagnostics';
import { buildScene, parseScene } from '../../../src/fluid/scene';
import { MARTIN_MOYCE_N2_2 } from './tanks';

describe('dam break against Martin & Moyce 1952 (CPU reference)', () => {
  it('a column 20 spacings wide in a channel 10 thick: the surge front (99th percentile of x) is within 10% for T ≥ 1.4', () => {
    const d = 0.01;
    const a = 20 * d;
    const scene = parseScene({
      domain: { min: [0, 0, 0], max: [5 * a, 2.5 * a, 10 * d] },
      spacing: d,
      fluid: [{ min: [0, 0, 0], max: [a, 2 * a, 10 * d] }],
      duration: 1,
      recordEvery: 1,
    });
    const solver = new CpuSolver(buildScene(scene));
    const timeScale = Math.sqrt((2 * 9.81) / a);
    const rows: string[] = ['     T   Z/a (SPH)   Z/a (M&M)'];
    const errors: number[] = [];
    for (const [T, measured] of MARTIN_MOYCE_N2_2) {
      solver.advance(T / timeScale - solver.time);
      const z = frontPercentile(solver, 0.99) / a;
      rows.push(
        `${T.toFixed(2).padStart(6)} ${z.toFixed(3).padStart(10)} ${measured.toFixed(2).padStart(11)}`,
      );
      if (T >= 1.4) errors.push(Math.abs(z - measured) / measured);
    }
    console.log(rows.join('\n'));
    for (const e of errors) expect(e).toBeLessThan(0.1);
    expect(solver.escaped).toBe(0);
  });
});
