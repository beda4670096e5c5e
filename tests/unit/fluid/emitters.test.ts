import { describe, expect, it } from 'vitest';
import { CpuSolver } from '../../../src/fluid/cpuSolver';
import { buildScene, parseScene } from '../../../src/fluid/scene';

describe('emitters: the game geysers (CPU reference)', () => {
  it('an emitter in a pool emits ρ·A·v while on (within 5%), conserves the particle count over 10 s and loses none', () => {
    const d = 0.02;
    const scene = parseScene({
      domain: { min: [0, 0, 0], max: [0.3, 0.5, 0.3] },
      spacing: d,
      fluid: [{ min: [0, 0, 0], max: [0.3, 0.1, 0.3] }],
      emitters: [
        { position: [0.15, 0.0, 0.15], direction: [0, 1, 0], radius: 0.05, speed: 1.5, period: 2, duty: 0.5 },
      ],
      duration: 10,
      recordEvery: 0.5,
    });
    const solver = new CpuSolver(buildScene(scene));
    const [emitter] = solver.emitters;
    const count = solver.count;
    let onTime = 0;
    while (solver.time < 10 - 1e-9) {
      const before = solver.time;
      solver.advance(0.05);
      // Whole 0.05 s slices lie inside or outside the on phase (period 2 s, duty 0.5).
      if (emitter.isOn(before)) onTime += solver.time - before;
      expect(solver.count).toBe(count);
    }
    const massFlux = (emitter.emitted * solver.params.particleMass) / onTime;
    const expected = solver.params.restDensity * Math.PI * 0.05 ** 2 * 1.5;
    console.log(
      `emitter: ${massFlux.toFixed(3)} kg/s against ρAv = ${expected.toFixed(3)} kg/s over ${onTime.toFixed(2)} s on`,
    );
    expect(Math.abs(massFlux - expected) / expected).toBeLessThan(0.05);
    expect(solver.escaped).toBe(0);
    expect(solver.nonFinite).toBe(0);
  });

  it('a 700 kg/m³ sphere floating above a nozzle is lifted by at least one diameter', () => {
    const d = 0.01;
    const R = 0.03;
    const scene = parseScene({
      domain: { min: [0, 0, 0], max: [0.3, 0.6, 0.3] },
      spacing: d,
      fluid: [{ min: [0, 0, 0], max: [0.3, 0.1, 0.3] }],
      emitters: [{ position: [0.15, 0.0, 0.15], direction: [0, 1, 0], radius: 0.03, speed: 2.5 }],
      bodies: [{ shape: 'sphere', radius: R, density: 700, position: [0.15, 0.1 + 0.3 * R, 0.15] }],
      duration: 1,
      recordEvery: 1,
    });
    const solver = new CpuSolver(buildScene(scene));
    const start = solver.bodies[0].position[1];
    let highest = start;
    while (solver.time < 0.5 - 1e-9) {
      solver.advance(0.01);
      highest = Math.max(highest, solver.bodies[0].position[1]);
    }
    console.log(`sphere over the geyser rose ${((highest - start) / (2 * R)).toFixed(2)} diameters`);
    expect(highest - start).toBeGreaterThan(2 * R);
  });
});
