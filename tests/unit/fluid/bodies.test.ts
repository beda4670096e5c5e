import { describe, expect, it } from 'vitest';
import { CpuSolver } from '../../../src/fluid/cpuSolver';
import { buildScene, parseScene } from '../../../src/fluid/scene';
import { poolWithDroppedSphere, waterLevel } from './tanks';

describe('rigid bodies coupled both ways (CPU reference)', () => {
  it("Newton's third law: the fluid's force on a held sphere is minus the sum of the sphere's forces on the particles, to 1e-4", () => {
    const d = 0.01;
    const scene = parseScene({
      domain: { min: [-0.3, -0.3, -0.3], max: [0.5, 0.5, 0.5] },
      spacing: d,
      fluid: [{ min: [0, 0, 0], max: [0.2, 0.2, 0.2] }],
      bodies: [{ shape: 'sphere', radius: 0.05, density: 1000, position: [0.1, 0.1, 0.1], fixed: true }],
      params: { gravity: [0, 0, 0], stiffness: 400 },
      duration: 1,
      recordEvery: 1,
    });
    const setup = buildScene(scene);
    // The sphere grows by 0.8·d after the lattice was cut around it: the fluid beside it is
    // compressed, so the pair forces are large. A velocity gives the viscous terms work to do.
    setup.bodies![0].radius = 0.058;
    setup.bodies![0].velocity = [0.3, -0.2, 0.1];
    setup.bodies![0].angularVelocity = [2, 0, -3];
    const solver = new CpuSolver(setup);
    solver.updateForces();
    // Σ m a_i over the fluid: fluid-fluid pairs cancel; what remains is the body's action.
    const onFluid = [0, 0, 0];
    let scale = 0;
    for (let i = 0; i < solver.count; i++)
      for (let a = 0; a < 3; a++) {
        onFluid[a] += solver.params.particleMass * solver.accelerations[4 * i + a];
        scale = Math.max(scale, Math.abs(solver.accelerations[4 * i + a]));
      }
    const [{ force }] = solver.bodyForces();
    const magnitude = Math.hypot(...force);
    expect(magnitude).toBeGreaterThan(1e-3);
    const residual = Math.hypot(...[0, 1, 2].map((a) => force[a] + onFluid[a]));
    expect(residual / magnitude).toBeLessThan(1e-4);
    console.log(
      `|F| = ${magnitude.toExponential(3)} N, residual ${(residual / magnitude).toExponential(2)}, max |a| ${scale.toFixed(2)} m/s²`,
    );
    expect(scale).toBeGreaterThan(1);
  });

  it('a 2,600 kg/m³ sphere reaches the floor and stays there', () => {
    const { scene, R } = poolWithDroppedSphere(2600);
    const solver = new CpuSolver(buildScene(scene));
    solver.advance(0.6);
    const landed = solver.bodies[0].position[1];
    solver.advance(0.15);
    expect(landed - R).toBeLessThan(0.1 * R);
    expect(Math.abs(solver.bodies[0].position[1] - landed)).toBeLessThan(0.05 * R);
  });
});

describe('a floating plank (CPU reference)', () => {
  it('a 600 kg/m³ plank 8 × 2 × 1 thicknesses, tipped 30°, rights itself and floats flat with 0.6 of it submerged (within 10%)', () => {
    const d = 0.01;
    const t = 3 * d;
    const W = [8 * t + 8 * d, 4 * t + 8 * d];
    const depth = 10 * d;
    const tip = (30 * Math.PI) / 180;
    const scene = parseScene({
      domain: { min: [0, 0, 0], max: [W[0], depth + 6 * t, W[1]] },
      spacing: d,
      fluid: [{ min: [0, 0, 0], max: [W[0], depth, W[1]] }],
      bodies: [
        {
          shape: 'box',
          size: [8 * t, t, 2 * t],
          density: 600,
          position: [W[0] / 2, depth + 0.6 * t, W[1] / 2],
          // Rolled about its long axis (x).
          rotation: [Math.sin(tip / 2), 0, 0, Math.cos(tip / 2)],
        },
      ],
      // The pool settles around the held plank first: released unsettled, it read 0.548 (0.560 settled).
      relaxSeconds: 0.5,
      duration: 1,
      recordEvery: 1,
    });
    const solver = new CpuSolver(buildScene(scene));
    const body = solver.bodies[0];
    const tilts: number[] = [];
    const drafts: number[] = [];
    while (solver.time < 1.5 - 1e-9) {
      solver.advance(0.02);
      if (solver.time < 1.0) continue;
      // Tilt: angle between the plank's local y and world up.
      const [x, , z] = body.orientation;
      const upY = 1 - 2 * (x * x + z * z);
      tilts.push((Math.acos(Math.min(1, upY)) * 180) / Math.PI);
      // The water level away from the plank: within 2·d of the x ends.
      const level = waterLevel(solver, d, (x) => x < 2 * d || x > W[0] - 2 * d);
      drafts.push(level - (body.position[1] - t / 2));
    }
    const tilt = Math.max(...tilts);
    const fraction = drafts.reduce((s, v) => s + v, 0) / drafts.length / t;
    console.log(
      `plank: tilt ≤ ${tilt.toFixed(1)}° over the last 0.5 s, submerged fraction ${fraction.toFixed(3)}`,
    );
    expect(tilt).toBeLessThan(5);
    expect(Math.abs(fraction - 0.6) / 0.6).toBeLessThan(0.1);
    expect(solver.escaped).toBe(0);
  });
});
