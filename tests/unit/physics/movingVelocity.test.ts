import { NullEngine } from '@babylonjs/core/Engines/nullEngine';
import { Scene } from '@babylonjs/core/scene';
import { CreateBox } from '@babylonjs/core/Meshes/Builders/boxBuilder';
import { CreateSphere } from '@babylonjs/core/Meshes/Builders/sphereBuilder';
import { Vector3 } from '@babylonjs/core/Maths/math.vector';
import { describe, expect, it } from 'vitest';
import { loadHavokNode } from '../../../src/physics/havokNode';
import { PhysicsWorld } from '../../../src/physics/physicsWorld';
import { createBody } from '../../../src/physics/bodies';
import { havokGravityLead, MovingVelocities } from '../../../src/physics/movingVelocity';

import { GAME_WORLD } from '../../../src/game/rules/world';
import { TICK_SECONDS, GRAVITY } from '../../../src/core/constants';
import type { Vec3 } from '../../../src/core/vec';

const HAVOK_GRAVITY_LEAD = havokGravityLead(GAME_WORLD.gravity, GAME_WORLD.stepSeconds);

/** Havok's world with one ball of `mass` (and a floor under it when `floor`), stepped by hand. */
async function world(mass: number, floor: boolean) {
  const scene = new Scene(new NullEngine());
  const physics = new PhysicsWorld(scene, await loadHavokNode(), GAME_WORLD);
  if (floor) {
    const slab = CreateBox('floor', { width: 10, height: 1, depth: 10 }, scene);
    slab.position.y = -0.5;
    createBody(physics, slab, { motion: 'static', shape: { kind: 'box', size: [10, 1, 10] } });
  }
  const mesh = CreateSphere('ball', { diameter: 1 }, scene);
  mesh.position.y = floor ? 0.6 : 5;
  const body = createBody(physics, mesh, { motion: 'dynamic', shape: { kind: 'sphere', radius: 0.5 }, mass });
  body.setLinearDamping(0);
  const state = () => {
    const v = body.getLinearVelocity();
    return {
      position: [mesh.position.x, mesh.position.y, mesh.position.z] as Vec3,
      velocity: [v.x, v.y, v.z] as Vec3,
    };
  };
  return { physics, body, mesh, state, dispose: () => scene.dispose() };
}

describe("Havok's gravity lead: what moves with a body between steps moves at its moving velocity", () => {
  it('a falling body moves 3/8·g·Δt faster than it reports, for any mass, and MovingVelocities predicts each step', async () => {
    for (const mass of [1, 366, 5000]) {
      const w = await world(mass, false);
      const moving = new MovingVelocities(GAME_WORLD.gravity, GAME_WORLD.stepSeconds);
      let before = w.state();
      let predicted: Vec3 | null = null;
      for (let t = 1; t <= 30; t++) {
        // A force that does not balance gravity: the lead is gravity's, not the net force's.
        w.body.applyForce(new Vector3(0, 0.5 * mass * GRAVITY, 0), w.mesh.position);
        w.physics.step();
        const now = w.state();
        const shown = (now.position[1] - before.position[1]) / TICK_SECONDS;
        // Havok's first few steps lead by 0.36–0.37; from the fifth on by 0.375. 2e-4 m/s is a few
        // f32 steps of a position near 5 m, over one tick.
        if (t > 4) {
          expect(Math.abs(shown - now.velocity[1] - HAVOK_GRAVITY_LEAD)).toBeLessThan(2e-4);
          // The moving velocity of the last step, plus this step's Δv, is what it moved at.
          const dv = now.velocity[1] - before.velocity[1];
          expect(Math.abs(predicted![1] + dv - shown)).toBeLessThan(2e-4);
        }
        predicted = moving.of(0, now.position, now.velocity);
        before = now;
      }
      w.dispose();
    }
  });

  it('a body resting on a floor has no lead: the contact takes gravity before the move', async () => {
    const w = await world(366, true);
    const moving = new MovingVelocities(GAME_WORLD.gravity, GAME_WORLD.stepSeconds);
    let v: Vec3 = [1, 1, 1];
    for (let t = 0; t < 120; t++) {
      w.physics.step();
      const s = w.state();
      v = moving.of(0, s.position, s.velocity);
    }
    expect(Math.abs(v[1])).toBeLessThan(1e-6);
    w.dispose();
  });

  it('a teleport shows any displacement; the lead it takes stays between 0 and 3/8·g·Δt', () => {
    const moving = new MovingVelocities(GAME_WORLD.gravity, GAME_WORLD.stepSeconds);
    moving.of(0, [0, 0, 0], [0, 0, 0]);
    expect(moving.of(0, [0, 50, 0], [0, 0, 0])[1]).toBeCloseTo(HAVOK_GRAVITY_LEAD, 12);
    expect(moving.of(0, [0, -50, 0], [0, 0, 0])[1]).toBe(0);
  });
});
