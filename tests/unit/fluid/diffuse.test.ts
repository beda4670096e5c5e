import { describe, expect, it } from 'vitest';
import { CpuSolver } from '../../../src/fluid/cpuSolver';
import { DiffuseKind, DiffuseParticles, dragShare, type DiffuseParams } from '../../../src/fluid/diffuse';
import { buildScene, parseScene } from '../../../src/fluid/scene';
import { waterLevel } from './tanks';
import type { Vec3 } from '../../../src/core/vec';

const d = 0.02;
const POOL_TOP = 0.1;
const G = 9.81;

/** A pool 15 × 5 × 15 spacings (1,125 particles) in a box 0.5 m high, settled for 0.3 s. */
function stillPool(): CpuSolver {
  return new CpuSolver(
    buildScene(
      parseScene({
        domain: { min: [0, 0, 0], max: [0.3, 0.5, 0.3] },
        spacing: d,
        fluid: [{ min: [0, 0, 0], max: [0.3, POOL_TOP, 0.3] }],
        relaxSeconds: 0.3,
        duration: 1,
        recordEvery: 1,
      }),
    ),
  );
}

/** The same pool with a 2 m/s geyser of radius 3 cm at its floor, on for `onSeconds` (then off for good). */
function jetPool(onSeconds: number): CpuSolver {
  return new CpuSolver(
    buildScene(
      parseScene({
        domain: { min: [0, 0, 0], max: [0.3, 0.5, 0.3] },
        spacing: d,
        fluid: [{ min: [0, 0, 0], max: [0.3, POOL_TOP, 0.3] }],
        emitters: [
          {
            position: [0.15, 0, 0.15],
            direction: [0, 1, 0],
            radius: 0.03,
            speed: 2,
            period: 1000,
            duty: onSeconds / 1000,
            sink: { min: [0, 0, 0], max: [0.3, 0.08, 0.3] },
          },
        ],
        duration: 1,
        recordEvery: 1,
      }),
    ),
  );
}

/** Steps the fluid and then the diffuse material until `until` (s); `each` runs after every step. */
function run(solver: CpuSolver, diffuse: DiffuseParticles, until: number, each?: () => void): void {
  while (solver.time < until - 1e-9) {
    const dt = solver.step();
    diffuse.step(solver, dt);
    each?.();
  }
}

function maxSpecificKineticEnergy(solver: CpuSolver): number {
  let max = 0;
  for (let i = 0; i < solver.count; i++) {
    const v = solver.velocities;
    max = Math.max(max, 0.5 * (v[4 * i] ** 2 + v[4 * i + 1] ** 2 + v[4 * i + 2] ** 2));
  }
  return max;
}

/** Live slots of one kind: their positions. */
function ofKind(diffuse: DiffuseParticles, kind: DiffuseKind): Vec3[] {
  const out: Vec3[] = [];
  for (let p = 0; p < diffuse.capacity; p++)
    if (diffuse.velocities[4 * p + 3] === kind)
      out.push([diffuse.positions[4 * p], diffuse.positions[4 * p + 1], diffuse.positions[4 * p + 2]]);
  return out;
}

describe('diffuse particles (Ihmsen et al. 2012) on the CPU', () => {
  it('still water at rest makes none over 1 s', () => {
    const solver = stillPool();
    const diffuse = DiffuseParticles.forFluid(d, solver.count);
    let maxEnergy = 0;
    run(solver, diffuse, 1, () => (maxEnergy = Math.max(maxEnergy, maxSpecificKineticEnergy(solver))));
    console.log(
      `still pool: max ½v² ${maxEnergy.toExponential(2)} J/kg, ${diffuse.counts().spawned} spawned`,
    );
    // The potentials need ½v² above kineticMin; the settled pool's ripples stay far below it.
    expect(maxEnergy).toBeLessThan(diffuse.params.kineticMin);
    expect(diffuse.counts().spawned).toBe(0);
  });

  it('a geyser makes many: spray above the pool, bubbles lower down in the water', () => {
    const solver = jetPool(1000);
    const diffuse = DiffuseParticles.forFluid(d, solver.count);
    run(solver, diffuse, 0.5);
    const counts = diffuse.counts();
    const spray = ofKind(diffuse, DiffuseKind.spray);
    const bubbles = ofKind(diffuse, DiffuseKind.bubble);
    // (The jet's column above the pool is water too: bubbles ride up in it.)
    const meanHeight = (list: Vec3[]): number => list.reduce((s, p) => s + p[1], 0) / list.length;
    console.log(
      `geyser 0.5 s: ${JSON.stringify(counts)}; mean height of spray ${meanHeight(spray).toFixed(3)} m, ` +
        `of bubbles ${meanHeight(bubbles).toFixed(3)} m (pool surface ${POOL_TOP} m)`,
    );
    // 7 jet particles a spacing, 100 disks a second, each at ½v² = 2 J/kg (I_k = 1) as it leaves
    // the nozzle: a few hundred spawns in 0.5 s at potentials of 0.1 and k = 200/s.
    expect(counts.spawned).toBeGreaterThan(200);
    expect(spray.length).toBeGreaterThan(10);
    expect(bubbles.length).toBeGreaterThan(10);
    // Spray has fewer than 6 fluid neighbours within h (1.9 d): above the water, never deep in it.
    expect(spray.filter((p) => p[1] > POOL_TOP).length / spray.length).toBeGreaterThan(0.9);
    expect(meanHeight(bubbles)).toBeLessThan(meanHeight(spray));
  });

  describe('the classes against known answers, in still water', () => {
    it('spray with no fluid near follows the ballistic parabola', () => {
      const solver = stillPool();
      solver.step();
      const diffuse = DiffuseParticles.forFluid(d, solver.count);
      const x0: Vec3 = [0.15, 0.4, 0.15];
      const v0: Vec3 = [0.3, 0.8, -0.2];
      const slot = diffuse.add(x0, v0, 1);
      const dt = 1 / 240;
      let worst = 0;
      for (let n = 1; n <= 60; n++) {
        diffuse.step(solver, dt);
        const t = n * dt;
        const expected = [x0[0] + v0[0] * t, x0[1] + v0[1] * t - 0.5 * G * t * t, x0[2] + v0[2] * t];
        for (let a = 0; a < 3; a++)
          worst = Math.max(worst, Math.abs(diffuse.positions[4 * slot + a] - expected[a]));
        expect(diffuse.velocities[4 * slot + 3]).toBe(DiffuseKind.spray);
      }
      console.log(
        `ballistic spray: worst deviation from the parabola ${worst.toExponential(2)} m over 0.25 s`,
      );
      // Float32 positions near 0.3 m round to 3e-8 m; 60 steps of rounding stay below 60 of them.
      expect(worst).toBeLessThan(60 * 3e-8);
      expect(diffuse.velocities[4 * slot + 1]).toBeCloseTo(v0[1] - G * 60 * dt, 5);
    });

    it('a bubble deep in still water rises at the buoyancy-drag speed and ends as foam at the surface', () => {
      const solver = stillPool();
      const diffuse = DiffuseParticles.forFluid(d, solver.count);
      const slot = diffuse.add([0.15, 0.03, 0.15], [0, 0, 0], 10);
      const dt = 1e-3;
      const share = dragShare(diffuse.params, dt);
      let fluidSpeed = 0;
      for (let n = 1; n <= 20; n++) {
        solver.step(dt);
        diffuse.step(solver, dt);
        fluidSpeed = Math.max(fluidSpeed, Math.sqrt(2 * maxSpecificKineticEnergy(solver)));
        expect(diffuse.velocities[4 * slot + 3]).toBe(DiffuseKind.bubble);
      }
      // v_{n+1} = (1 − s) v_n + k_b g dt + s ṽ: from rest, v_n = (k_b g dt / s)(1 − (1 − s)^n) plus
      // at most the fluid's speed (ṽ is an average of it).
      const rise = ((diffuse.params.buoyancy * G * dt) / share) * (1 - (1 - share) ** 20);
      const vy = diffuse.velocities[4 * slot + 1];
      console.log(
        `bubble after 20 ms: vy ${vy.toFixed(4)} m/s, expected ${rise.toFixed(4)} ± ${fluidSpeed.toExponential(1)}`,
      );
      expect(vy).toBeGreaterThan(0);
      expect(Math.abs(vy - rise)).toBeLessThan(fluidSpeed + 1e-6);
      run(solver, diffuse, 1);
      const level = waterLevel(solver, d, () => true);
      const y = diffuse.positions[4 * slot + 1];
      console.log(`bubble after 1 s: y ${y.toFixed(4)} m, surface ${level.toFixed(4)} m`);
      expect(diffuse.velocities[4 * slot + 3]).toBe(DiffuseKind.foam);
      expect(Math.abs(y - level)).toBeLessThan(d);
    });

    it('foam on still water stays at the surface within a spacing and ages by the time it spent', () => {
      const solver = stillPool();
      solver.step();
      const level = waterLevel(solver, d, () => true);
      const diffuse = DiffuseParticles.forFluid(d, solver.count);
      const slot = diffuse.add([0.12, level, 0.17], [0, 0, 0], 5);
      const start = solver.time;
      let foamSeconds = 0;
      let maxOffset = 0;
      let steps = 0;
      run(solver, diffuse, start + 1, () => {
        steps++;
        if (diffuse.velocities[4 * slot + 3] === DiffuseKind.foam) foamSeconds += solver.lastTimeStep;
        maxOffset = Math.max(maxOffset, Math.abs(diffuse.positions[4 * slot + 1] - level));
      });
      console.log(
        `foam: ${foamSeconds.toFixed(3)} s as foam, largest offset from the surface ${maxOffset.toFixed(4)} m`,
      );
      expect(foamSeconds).toBeGreaterThan(0.9);
      expect(maxOffset).toBeLessThan(d);
      // The lifetime is a float32: each step's subtraction rounds by half an ulp of 4–5 (2.4e-7).
      expect(Math.abs(diffuse.positions[4 * slot + 3] - (5 - foamSeconds))).toBeLessThan(steps * 2.4e-7);
    });
  });

  it('once the geyser stops, every particle dies within its lifetime of its last spawn', () => {
    const lifetimes: Partial<DiffuseParams> = { lifetimeMin: 0.2, lifetimeMax: 0.4 };
    const solver = jetPool(0.3);
    const diffuse = DiffuseParticles.forFluid(d, solver.count, lifetimes);
    let lastSpawn = 0;
    let spawned = 0;
    let aliveAtStop = 0;
    let lastAlive = 0;
    const alive = (): number => {
      const c = diffuse.counts();
      return c.spray + c.foam + c.bubbles;
    };
    run(solver, diffuse, 2, () => {
      if (diffuse.head > spawned) lastSpawn = solver.time;
      spawned = diffuse.head;
      if (aliveAtStop === 0 && solver.time >= 0.3) aliveAtStop = alive();
      if (alive() > 0) lastAlive = solver.time;
    });
    console.log(
      `after the geyser: ${aliveAtStop} alive when it stopped at 0.3 s, last spawn at ${lastSpawn.toFixed(3)} s, ` +
        `last alive at ${lastAlive.toFixed(3)} s`,
    );
    expect(aliveAtStop).toBeGreaterThan(50);
    // The jet's water is back in the pool 0.4 s after it stops (a 2 m/s jet peaks 0.2 m up), and
    // the pool then calms below kineticMin: spawning ends.
    expect(lastSpawn).toBeLessThan(0.3 + 0.6);
    // Foam lives at most 0.4 s; a bubble rises out of 0.1 m of water at 0.24 m/s in 0.45 s and
    // spray lands within 0.3 s: 1 s after the last spawn nothing is left.
    expect(lastAlive).toBeLessThan(lastSpawn + 1);
    expect(alive()).toBe(0);
  });
});
