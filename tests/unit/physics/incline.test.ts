import { NullEngine } from '@babylonjs/core/Engines/nullEngine';
import { Scene } from '@babylonjs/core/scene';
import { CreateBox } from '@babylonjs/core/Meshes/Builders/boxBuilder';
import { CreateSphere } from '@babylonjs/core/Meshes/Builders/sphereBuilder';
import { Quaternion, Vector3 } from '@babylonjs/core/Maths/math.vector';
import { describe, expect, it } from 'vitest';
import { createBody } from '../../../src/physics/bodies';
import { loadHavokNode } from '../../../src/physics/havokNode';
import { PhysicsWorld } from '../../../src/physics/physicsWorld';
import { GAME_WORLD } from '../../../src/game/rules/world';
import { TICK_RATE, GRAVITY } from '../../../src/core/constants';

describe('Havok at the fixed step', () => {
  it('a solid sphere rolling without slipping down a 10° incline accelerates at 5/7·g·sinθ (within 5 %)', async () => {
    const havok = await loadHavokNode();
    const engine = new NullEngine();
    const scene = new Scene(engine);
    const world = new PhysicsWorld(scene, havok, GAME_WORLD);
    const theta = (10 * Math.PI) / 180;
    const tilt = Quaternion.RotationAxis(Vector3.Right(), theta);
    const slab = CreateBox('incline', { width: 6, height: 1, depth: 60 }, scene);
    slab.rotationQuaternion = tilt;
    createBody(world, slab, { motion: 'static', shape: { kind: 'box', size: [6, 1, 60] }, friction: 1 });
    const normal = Vector3.Up().applyRotationQuaternion(tilt);
    const downhill = new Vector3(0, 0, 1).applyRotationQuaternion(tilt);
    const sign = downhill.y < 0 ? 1 : -1; // roll towards whichever end is lower
    const r = 0.5;
    const ball = CreateSphere('ball', { diameter: 2 * r }, scene);
    ball.position = normal.scale(0.5 + r + 1e-3).add(downhill.scale(sign * -20));
    ball.rotationQuaternion = Quaternion.Identity();
    // No damping, friction 1 (combined by MINIMUM with the slab's 1): the ideal rolling sphere.
    const body = createBody(world, ball, {
      motion: 'dynamic',
      shape: { kind: 'sphere', radius: r },
      mass: 1,
      friction: 1,
    });
    body.setMassProperties({ mass: 1, inertia: new Vector3(0.4 * r * r, 0.4 * r * r, 0.4 * r * r) });
    body.setLinearDamping(0);
    body.setAngularDamping(0);

    const speedAt = (): number => body.getLinearVelocity().dot(downhill) * sign;
    for (let i = 0; i < TICK_RATE / 2; i++) world.step(); // settle onto the slope
    const v0 = speedAt();
    const seconds = 2;
    for (let i = 0; i < seconds * TICK_RATE; i++) world.step();
    const v1 = speedAt();
    const measured = (v1 - v0) / seconds;
    const expected = (5 / 7) * GRAVITY * Math.sin(theta); // 1.2166 m/s²
    expect(Math.abs(measured - expected) / expected).toBeLessThan(0.05);
    // Rolling, not sliding: the contact point is at rest, |ω|·r = |v| (2 %).
    const omega = body.getAngularVelocity().length();
    expect(Math.abs(omega * r - v1) / v1).toBeLessThan(0.02);
    // And clearly not a frictionless slide, which would be g·sinθ = 1.70 m/s².
    expect(measured).toBeLessThan(0.8 * GRAVITY * Math.sin(theta));
    scene.dispose();
    engine.dispose();
  });
});
