import { describe, expect, it } from 'vitest';
import { CpuSolver, type FluidSetup } from '../../../src/fluid/cpuSolver';
import { frontPercentile, probePressure } from '../../../src/fluid/diagnostics';
import { buildScene, parseScene, type SceneDescription } from '../../../src/fluid/scene';
import { fluidKernelsModule, wasmSimdSupported } from '../../../src/fluid/wasm/wasmKernels';
import { hydrostaticTank } from './tanks';
import { MARTIN_MOYCE_N2_2 } from './tanks';

/**
 * Twin tests: the WASM SIMD kernels (src/fluid/wasm) against the TypeScript reference on the same
 * scenes. The kernels compute in f32 where the reference uses f64, so they agree to rounding at
 * first and drift apart as a chaotic run amplifies it: one-step quantities are compared tightly,
 * runs by their physics (position within 0.1·d over a short run, pressure, the surge front).
 */

/** The scene's setup on the given kernels (its settling runs on the reference kernels either way: relaxFluid). */
function buildWith(scene: SceneDescription, kernels: 'js' | 'wasm'): FluidSetup {
  return { ...buildScene(scene), kernels };
}

/** A small dam break (a column 8 spacings wide, 16 high, 6 thick) with no-slip walls and water's viscosity ×50. */
function smallDamBreak(bodies = false): SceneDescription {
  const d = 0.01;
  const a = 8 * d;
  return parseScene({
    domain: { min: [0, 0, 0], max: [4 * a, 2.5 * a, 6 * d] },
    spacing: d,
    fluid: [{ min: [0, 0, 0], max: [a, 2 * a, 6 * d] }],
    params: { wallSlip: 'no-slip', viscosity: 0.05 },
    bodies: bodies ? [{ shape: 'sphere', radius: 2 * d, density: 500, position: [a / 2, a, 3 * d] }] : [],
    duration: 1,
    recordEvery: 1,
  });
}

/** Per-slot values by original particle id, so two solvers' reordered slots line up. */
function byId(solver: CpuSolver, values: Float32Array, stride: number): Float32Array {
  const out = new Float32Array(values.length);
  for (let s = 0; s < solver.count; s++)
    for (let k = 0; k < stride; k++) out[stride * solver.ids[s] + k] = values[stride * s + k];
  return out;
}

function maxAbs(values: Float32Array): number {
  let m = 0;
  for (const v of values) m = Math.max(m, Math.abs(v));
  return m;
}

describe('WASM SIMD kernels against the TypeScript reference', () => {
  it('load in Node: SIMD validates and the module compiles synchronously', () => {
    expect(wasmSimdSupported()).toBe(true);
    expect(fluidKernelsModule()).not.toBeNull();
    const setup = buildScene(smallDamBreak());
    expect(new CpuSolver(setup).kernelBackend).toBe('wasm');
    expect(new CpuSolver({ ...setup, kernels: 'js' }).kernelBackend).toBe('js');
  });

  it('densities within 1e-5 and accelerations within 1e-4·max|a| of the reference, after 40 steps of a dam break with no-slip walls', () => {
    const scene = smallDamBreak();
    const [js, wasm] = (['js', 'wasm'] as const).map((k) => new CpuSolver(buildWith(scene, k)));
    // The reference's state copied into the twin after 40 steps: moving water (viscosity and
    // Monaghan's term between approaching pairs), a splash against the walls, one shared state.
    for (let s = 0; s < 40; s++) js.step();
    wasm.positions.set(js.positions);
    wasm.velocities.set(js.velocities);
    wasm.ids.set(js.ids);
    js.updateForces();
    wasm.updateForces();
    let worstDensity = 0;
    for (let i = 0; i < js.count; i++)
      worstDensity = Math.max(worstDensity, Math.abs(wasm.densities[i] - js.densities[i]) / js.densities[i]);
    expect(worstDensity).toBeLessThan(1e-5);
    const scale = maxAbs(js.accelerations);
    let worstAcceleration = 0;
    for (let i = 0; i < 4 * js.count; i++)
      worstAcceleration = Math.max(worstAcceleration, Math.abs(wasm.accelerations[i] - js.accelerations[i]));
    console.log(
      `${js.count} particles: densities within ${worstDensity.toExponential(1)}, accelerations within ${(worstAcceleration / scale).toExponential(1)}·max|a| (${scale.toFixed(0)} m/s²)`,
    );
    expect(worstAcceleration / scale).toBeLessThan(1e-4);
    expect(wasm.stableTimeStep() / js.stableTimeStep()).toBeCloseTo(1, 4);
  });

  it('a sphere in the water: densities, accelerations and the force on the body match the reference', () => {
    const scene = smallDamBreak(true);
    const [js, wasm] = (['js', 'wasm'] as const).map((k) => new CpuSolver(buildWith(scene, k)));
    for (let s = 0; s < 40; s++) js.step();
    wasm.positions.set(js.positions);
    wasm.velocities.set(js.velocities);
    wasm.ids.set(js.ids);
    const body = js.bodies[0];
    wasm.setBodyState(0, {
      position: body.position,
      orientation: body.orientation,
      velocity: body.velocity,
      angularVelocity: body.angularVelocity,
    });
    js.updateForces();
    wasm.updateForces();
    for (let i = 0; i < js.count; i++)
      expect(Math.abs(wasm.densities[i] - js.densities[i]) / js.densities[i]).toBeLessThan(1e-5);
    const scale = maxAbs(js.accelerations);
    for (let i = 0; i < 4 * js.count; i++)
      expect(Math.abs(wasm.accelerations[i] - js.accelerations[i]) / scale).toBeLessThan(1e-4);
    const [fj] = js.bodyForces();
    const [fw] = wasm.bodyForces();
    expect(fj.contacts).toBeGreaterThan(10);
    expect(fw.contacts).toBe(fj.contacts);
    const forceScale = Math.hypot(...fj.force);
    for (let a = 0; a < 3; a++) {
      expect(Math.abs(fw.force[a] - fj.force[a]) / forceScale).toBeLessThan(1e-4);
      expect(Math.abs(fw.torque[a] - fj.torque[a])).toBeLessThan(1e-4 * forceScale * 0.02);
    }
  });

  it('neighbour lists longer than first allotted grow, and the pass reruns: a block squeezed to a third of its size', () => {
    const setup = buildScene(smallDamBreak());
    // ~27× the neighbours of water at rest: past the 40 per particle each list is first sized for.
    const positions = Float32Array.from(setup.positions);
    for (let i = 0; i < positions.length / 4; i++)
      for (let a = 0; a < 3; a++) positions[4 * i + a] = 0.02 + positions[4 * i + a] / 3;
    const [js, wasm] = (['js', 'wasm'] as const).map(
      (kernels) => new CpuSolver({ ...setup, positions, kernels }),
    );
    js.updateForces();
    wasm.updateForces();
    const mean = js.neighbourCounts().reduce((sum, c) => sum + c, 0) / js.count;
    expect(mean).toBeGreaterThan(100);
    for (let i = 0; i < js.count; i++)
      expect(Math.abs(wasm.densities[i] - js.densities[i]) / js.densities[i]).toBeLessThan(1e-5);
    const scale = maxAbs(js.accelerations);
    for (let i = 0; i < 4 * js.count; i++)
      expect(Math.abs(wasm.accelerations[i] - js.accelerations[i]) / scale).toBeLessThan(1e-4);
  });

  it('positions within 0.1·d of the reference after 100 steps of the small dam break', () => {
    const scene = smallDamBreak();
    const [js, wasm] = (['js', 'wasm'] as const).map((k) => new CpuSolver(buildWith(scene, k)));
    const dt = 2e-4;
    for (let s = 0; s < 100; s++) {
      js.step(dt);
      wasm.step(dt);
    }
    const a = byId(js, js.positions, 4);
    const b = byId(wasm, wasm.positions, 4);
    let worst = 0;
    for (let i = 0; i < a.length; i++) worst = Math.max(worst, Math.abs(a[i] - b[i]));
    console.log(
      `after 100 steps (${(100 * dt).toFixed(2)} s): positions within ${(worst / scene.spacing).toExponential(1)}·d`,
    );
    expect(worst).toBeLessThan(0.1 * scene.spacing);
    // The water moved: the comparison is not of two resting states.
    const v = maxAbs(js.velocities);
    expect(v).toBeGreaterThan(0.05);
  });

  it('a settled tank 10 spacings wide on the WASM kernels: time-averaged pressure is ρ0·g·depth within 3%, as hydrostaticWidths.test.ts asks of the reference', () => {
    const { scene, probes, depth } = hydrostaticTank(10);
    const solver = new CpuSolver(buildWith(scene, 'wasm'));
    const sums = probes.map(() => 0);
    let samples = 0;
    while (solver.time < 0.3 - 1e-9) {
      solver.advance(0.01);
      if (solver.time < 0.1) continue;
      solver.updateForces();
      probes.forEach((p, k) => (sums[k] += probePressure(solver, solver.grid, solver.kernels.h2, p)));
      samples++;
    }
    expect(solver.escaped).toBe(0);
    probes.forEach((p, k) => {
      const expected = solver.params.restDensity * 9.81 * (depth - p[1]);
      const measured = sums[k] / samples;
      console.log(
        `probe ${(p[1] / scene.spacing).toFixed(0)}·d up: WASM ${measured.toFixed(1)} Pa, ρ0·g·depth ${expected.toFixed(1)}`,
      );
      expect(Math.abs(measured - expected) / expected).toBeLessThan(0.03);
    });
  });

  it('the surge front of a dam break 12 spacings wide: within 10% of Martin & Moyce for 1.4 ≤ T ≤ 2.5 on both, within 4% of a of each other', () => {
    const d = 0.01;
    const a = 12 * d;
    const scene = parseScene({
      domain: { min: [0, 0, 0], max: [5 * a, 2.5 * a, 6 * d] },
      spacing: d,
      fluid: [{ min: [0, 0, 0], max: [a, 2 * a, 6 * d] }],
      duration: 1,
      recordEvery: 1,
    });
    const timeScale = Math.sqrt((2 * 9.81) / a);
    // Martin & Moyce's first ten rows (T ≤ 2.51).
    const table = MARTIN_MOYCE_N2_2.slice(0, 10);
    const fronts = (['js', 'wasm'] as const).map((kernels) => {
      const solver = new CpuSolver(buildWith(scene, kernels));
      const z = table.map(([T]) => {
        solver.advance(T / timeScale - solver.time);
        return frontPercentile(solver, 0.99) / a;
      });
      expect(solver.escaped).toBe(0);
      return z;
    });
    table.forEach(([T, expected], k) => {
      const [ts, simd] = [fronts[0][k], fronts[1][k]];
      console.log(
        `T ${T.toFixed(2)}: TS ${ts.toFixed(3)}, WASM ${simd.toFixed(3)}, M&M ${expected.toFixed(2)}`,
      );
      if (T >= 1.4) {
        expect(Math.abs(ts - expected) / expected).toBeLessThan(0.1);
        expect(Math.abs(simd - expected) / expected).toBeLessThan(0.1);
      }
      expect(Math.abs(simd - ts)).toBeLessThan(0.04);
    });
  });
});
