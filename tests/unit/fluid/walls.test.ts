import { describe, expect, it } from 'vitest';
import { CpuSolver } from '../../../src/fluid/cpuSolver';
import { buildScene, obstacleBox, parseScene } from '../../../src/fluid/scene';
import { boxSignedDistance } from '../../../src/fluid/geometry';

const d = 0.01;

/** A scene around one fluid box; the domain is `room` spacings larger on the sides named. */
function sceneWith(fields: Record<string, unknown>) {
  return parseScene({
    spacing: d,
    duration: 1,
    recordEvery: 1,
    params: { gravity: [0, -9.81, 0] },
    ...fields,
  });
}

describe('walls where the scene puts them (CPU reference)', () => {
  it('boxes of 4, 6, 10 and 40 spacings hold N·d³ = their volume within 2%, against min- and max-side walls', () => {
    for (const n of [4, 6, 10, 40]) {
      const L = n * d;
      // Min-side walls: the box fills the domain's corner at the origin; max-side: the far corner.
      for (const side of ['min', 'max'] as const) {
        const domain = { min: [0, 0, 0], max: [L + 7 * d, L + 7 * d, L + 7 * d] };
        const fluid =
          side === 'min'
            ? { min: [0, 0, 0], max: [L, L, L] }
            : { min: [7 * d, 7 * d, 7 * d], max: [L + 7 * d, L + 7 * d, L + 7 * d] };
        const setup = buildScene(sceneWith({ domain, fluid: [fluid] }), { balanceAtWalls: false });
        const volume = (setup.positions.length / 4) * d ** 3;
        expect(Math.abs(volume - L ** 3) / L ** 3, `${n} spacings, ${side}-side walls`).toBeLessThan(0.02);
      }
    }
  });

  it('boxes that are not a whole number of spacings hold their volume: the fitted lattice fills them, its mass within 2%', () => {
    // 25.5 × 13.7 × 9.3 and 4.4 × 7.6 × 12.2 spacings: a lattice of side d kept 25 × 13 × 9 (88%)
    // and 4 × 7 × 12 (82%) of their cells.
    for (const size of [
      [25.5, 13.7, 9.3],
      [4.4, 7.6, 12.2],
    ]) {
      const L = size.map((n) => n * d);
      const domain = { min: [0, 0, 0], max: [L[0], L[1] + 5 * d, L[2]] };
      const setup = buildScene(sceneWith({ domain, fluid: [{ min: [0, 0, 0], max: L }] }), {
        balanceAtWalls: false,
      });
      const mass = (setup.positions.length / 4) * setup.params.particleMass;
      const expected = setup.params.restDensity * L[0] * L[1] * L[2];
      expect(Math.abs(mass - expected) / expected, `${size.join(' × ')} spacings`).toBeLessThan(0.02);
      // Every particle lies inside the box, at least a third of a spacing from its faces.
      for (let i = 0; i < setup.positions.length; i += 4)
        for (let a = 0; a < 3; a++) {
          expect(setup.positions[i + a]).toBeGreaterThan(d / 3);
          expect(setup.positions[i + a]).toBeLessThan(L[a] - d / 3);
        }
      // Filled to its faces: the outermost layers lie within a spacing of them on every side.
      for (let a = 0; a < 3; a++) {
        let hi = -Infinity;
        for (let i = a; i < setup.positions.length; i += 4) hi = Math.max(hi, setup.positions[i]);
        expect(L[a] - hi, `${size.join(' × ')}: axis ${a}`).toBeLessThan(0.7 * d);
      }
    }
  });

  it('a box minus an axis-aligned, a yawed and a ramp obstacle holds its remaining volume within 2%', () => {
    const L = 40 * d;
    const obstacles = [
      { min: [0.05, 0, 0.05], max: [0.15, 0.1, 0.15] },
      { center: [0.28, 0.06, 0.1], size: [0.1, 0.12, 0.06], rotation: 30 },
      { shape: 'ramp', from: [0.05, 0.02, 0.3], to: [0.35, 0.2, 0.3], width: 0.08, thickness: 0.03 },
    ];
    const scene = sceneWith({
      domain: { min: [0, 0, 0], max: [L, L, L] },
      fluid: [{ min: [0, 0, 0], max: [L, L, L] }],
      obstacles,
    });
    const setup = buildScene(scene, { balanceAtWalls: false });
    // Solid volume inside the fluid box, by Monte Carlo on a fine grid (independent of the lattice).
    const boxes = scene.obstacles!.map(obstacleBox);
    let solid = 0;
    const m = 100;
    for (let i = 0; i < m; i++)
      for (let j = 0; j < m; j++)
        for (let k = 0; k < m; k++) {
          const p = [(i + 0.5) / m, (j + 0.5) / m, (k + 0.5) / m].map((c) => c * L);
          if (boxes.some((b) => boxSignedDistance(b, p) < 0)) solid++;
        }
    const expected = L ** 3 * (1 - solid / m ** 3);
    const volume = (setup.positions.length / 4) * d ** 3;
    expect(Math.abs(volume - expected) / expected).toBeLessThan(0.02);
    // No particle starts inside a solid.
    for (let i = 0; i < setup.positions.length; i += 4) {
      const p = [setup.positions[i], setup.positions[i + 1], setup.positions[i + 2]];
      for (const b of boxes) expect(boxSignedDistance(b, p)).toBeGreaterThan(0);
    }
  });

  it('after settling, the outer layer lies d/2 from every wall on both sides of each axis, and the surface within d/2 of the box top', () => {
    // An obstacle pillar in the middle gives walls facing the other way on x and z. Its faces are
    // 6·d across: a face much narrower than h is a strip of samples, not a wall, and the fluid
    // comes closer to it (a 2·d pillar's faces held the layer at 0.33·d).
    const scene = sceneWith({
      domain: { min: [0, 0, 0], max: [0.16, 0.16, 0.16] },
      fluid: [{ min: [0, 0, 0], max: [0.16, 0.1, 0.16] }],
      obstacles: [{ min: [0.05, 0, 0.05], max: [0.11, 0.16, 0.11] }],
    });
    const solver = new CpuSolver(buildScene(scene));
    solver.advance(0.4);
    const layer = (select: (p: number[]) => number | null): number => {
      let sum = 0;
      let n = 0;
      for (let i = 0; i < solver.count; i++) {
        const v = select([0, 1, 2].map((a) => solver.positions[4 * i + a]));
        if (v !== null) {
          sum += v;
          n++;
        }
      }
      expect(n).toBeGreaterThan(10);
      return sum / n;
    };
    const gaps: Record<string, number> = {};
    for (let a = 0; a < 3; a++) {
      const name = 'xyz'[a];
      // Distance of the nearest layer (the particles within d of the wall) from each wall.
      gaps[`-${name}`] = layer((p) => (p[a] < d ? p[a] : null));
      if (a !== 1) gaps[`+${name}`] = layer((p) => (0.16 - p[a] < d ? 0.16 - p[a] : null));
    }
    // The pillar's faces: +x face at 0.11 (fluid on its +x side), −x face at 0.05; likewise z.
    const mid = (c: number): boolean => c > 0.06 && c < 0.1;
    gaps['pillar +x'] = layer((p) =>
      mid(p[2]) && p[1] < 0.08 && p[0] > 0.11 && p[0] < 0.11 + d ? p[0] - 0.11 : null,
    );
    gaps['pillar -x'] = layer((p) =>
      mid(p[2]) && p[1] < 0.08 && p[0] < 0.05 && p[0] > 0.05 - d ? 0.05 - p[0] : null,
    );
    gaps['pillar +z'] = layer((p) =>
      mid(p[0]) && p[1] < 0.08 && p[2] > 0.11 && p[2] < 0.11 + d ? p[2] - 0.11 : null,
    );
    gaps['pillar -z'] = layer((p) =>
      mid(p[0]) && p[1] < 0.08 && p[2] < 0.05 && p[2] > 0.05 - d ? 0.05 - p[2] : null,
    );
    console.log(
      Object.entries(gaps)
        .map(([w, g]) => `${w}: ${(g / d).toFixed(3)}·d`)
        .join(', '),
    );
    // Measured 0.34–0.41·d: under pressure the Akinci sheet lets the layer 0.1–0.16·d closer than
    // the d/2 it starts at (boundaryPressureCorrection would hold it at 0.53·d, see boundary.ts).
    for (const [wall, gap] of Object.entries(gaps))
      expect(Math.abs(gap - d / 2), `${wall}: outer layer at ${(gap / d).toFixed(3)}·d`).toBeLessThan(
        0.2 * d,
      );
    let top = -Infinity;
    for (let i = 0; i < solver.count; i++) top = Math.max(top, solver.positions[4 * i + 1]);
    expect(Math.abs(top + d / 2 - 0.1)).toBeLessThan(d / 2);
    expect(solver.escaped).toBe(0);
  });
});
