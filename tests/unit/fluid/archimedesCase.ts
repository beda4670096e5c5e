import { describe, expect, it } from 'vitest';
import { CpuSolver } from '../../../src/fluid/cpuSolver';
import { buildScene } from '../../../src/fluid/scene';
import { poolWithDroppedSphere, waterLevel } from './tanks';

/**
 * Archimedes: a sphere of radius 5·d in a pool 4 radii wide and deep settles with its submerged
 * fraction at ρ_body/ρ_water; the cap of height z holds π z² (3R − z)/3. Each ~40 s on one core,
 * so the densities are spread over two files that the two test workers run side by side.
 */
export function describeArchimedes(densities: readonly number[]): void {
  describe('Archimedes from the pressure sum (CPU reference)', () => {
    for (const density of densities) {
      it(`a ${density} kg/m³ sphere floats with its submerged volume fraction within 10% of ${density / 1000}`, () => {
        const { scene, R, depth: W } = poolWithDroppedSphere(density);
        const d = scene.spacing;
        const solver = new CpuSolver(buildScene(scene));
        const fractions: number[] = [];
        // Settled within ~0.6 s in every run we made; the mean over the next 0.35 s averages out
        // the remaining bob. The cap is measured from the water's level, not the fluid box's top:
        // in a pool 4.5 radii wide at d = 0.02 m the two differed by 0.08 in the fraction.
        while (solver.time < 0.95 - 1e-9) {
          solver.advance(0.02);
          if (solver.time <= 0.6) continue;
          const level = waterLevel(solver, d, (x, z) => Math.hypot(x - W / 2, z - W / 2) > R + 2 * d);
          const z = Math.min(2 * R, Math.max(0, level - (solver.bodies[0].position[1] - R)));
          fractions.push((z * z * (3 * R - z)) / (4 * R ** 3));
        }
        const fraction = fractions.reduce((s, v) => s + v, 0) / fractions.length;
        console.log(
          `ρ = ${density}: submerged fraction ${fraction.toFixed(3)} (Archimedes ${density / 1000})`,
        );
        expect(
          Math.abs(fraction - density / 1000) / (density / 1000),
          `submerged ${fraction.toFixed(3)}`,
        ).toBeLessThan(0.1);
        expect(solver.escaped).toBe(0);
      });
    }
  });
}
