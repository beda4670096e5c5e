import { CreateSphere } from '@babylonjs/core/Meshes/Builders/sphereBuilder';
import type { Mesh } from '@babylonjs/core/Meshes/mesh';
import type { PhysicsBody } from '@babylonjs/core/Physics/v2/physicsBody';
import { Quaternion, Vector3 } from '@babylonjs/core/Maths/math.vector';
import { BALL_MATERIALS, ballInertia, ballMass } from '../../rules/materials';
import { createBody, teleport } from '../../../physics/bodies';
import type { PhysicsWorld } from '../../../physics/physicsWorld';
import type { LookCache } from '../../../render/materials/lookCache';
import { bodyPose, type BodyPose } from './movingElements';
import type { Vec3 } from '../../../core/vec';
import type { BallMaterialName } from '../../levels/ballMaterialNames';

/** The player's ball: one Havok sphere whose mass, damping and surface follow the material table. */
export class BallEntity {
  readonly mesh: Mesh;
  readonly body: PhysicsBody;
  material: BallMaterialName;
  private readonly tmpForce = new Vector3();
  private readonly tmpTorque = new Vector3();

  constructor(
    private readonly world: PhysicsWorld,
    private readonly looks: LookCache,
    position: Vec3,
    material: BallMaterialName,
  ) {
    // A unit-diameter mesh scaled to the radius, so a material change needs no new geometry.
    this.mesh = CreateSphere('ball', { diameter: 1, segments: 24 }, world.scene);
    this.mesh.position.set(...position);
    this.mesh.rotationQuaternion = Quaternion.Identity();
    const r = BALL_MATERIALS[material].radius;
    this.body = createBody(world, this.mesh, {
      motion: 'dynamic',
      shape: { kind: 'sphere', radius: r },
      mass: 1,
    });
    this.material = material;
    this.setMaterial(material);
  }

  /** Inertia Havok adds for the water dragged along (added-mass correction, game/water/addedMass). */
  private extraMass = 0;

  setMaterial(name: BallMaterialName): void {
    const m = BALL_MATERIALS[name];
    this.material = name;
    this.applyMass(m);
    this.body.setLinearDamping(m.linearDamping);
    this.body.setAngularDamping(m.angularDamping);
    this.mesh.scaling.setAll(m.radius * 2);
    this.mesh.material = this.looks.get(m.look.color, 1, m.look.specular);
  }

  /** Raises the ball's inertia by `kg` (0 out of the water); updated only when it changes by 0.5% or more. */
  setExtraMass(kg: number): void {
    const m = BALL_MATERIALS[this.material];
    if (Math.abs(kg - this.extraMass) <= 0.005 * (ballMass(m) + this.extraMass)) return;
    this.extraMass = kg;
    this.applyMass(m);
  }

  private applyMass(m: (typeof BALL_MATERIALS)[BallMaterialName]): void {
    const shape = this.body.shape;
    if (shape) shape.material = { friction: m.friction, restitution: m.restitution };
    // Havok takes the inertia per unit mass: a solid sphere's 2/5·r² (ballInertia / mass).
    const inertia = ballInertia(m) / ballMass(m);
    this.body.setMassProperties({
      mass: ballMass(m) + this.extraMass,
      centerOfMass: Vector3.Zero(),
      inertia: new Vector3(inertia, inertia, inertia),
      inertiaOrientation: Quaternion.Identity(),
    });
  }

  position(): Vec3 {
    const p = this.mesh.position;
    return [p.x, p.y, p.z];
  }

  velocity(): Vec3 {
    const v = this.body.getLinearVelocity();
    return [v.x, v.y, v.z];
  }

  setVelocity(v: Vec3): void {
    this.body.setLinearVelocity(new Vector3(...v));
  }

  applyForce(force: Vec3): void {
    this.tmpForce.set(...force);
    this.body.applyForce(this.tmpForce, this.mesh.position);
  }

  applyTorque(torque: Vec3): void {
    this.tmpTorque.set(...torque);
    this.body.applyTorque(this.tmpTorque);
  }

  /** Pose and velocities, as the fluid solver takes them. */
  state(): BodyPose {
    return bodyPose(this.mesh, this.body);
  }

  teleport(position: Vec3): void {
    teleport(this.world, this.body, new Vector3(...position), Quaternion.Identity());
  }

  dispose(): void {
    this.mesh.dispose();
  }
}
