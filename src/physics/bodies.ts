import type { Scene } from '@babylonjs/core/scene';
import type { Mesh } from '@babylonjs/core/Meshes/mesh';
import { Quaternion, Vector3 } from '@babylonjs/core/Maths/math.vector';
import { PhysicsBody } from '@babylonjs/core/Physics/v2/physicsBody';
import {
  PhysicsShapeBox,
  PhysicsShapeCylinder,
  PhysicsShapeSphere,
} from '@babylonjs/core/Physics/v2/physicsShape';
import type { PhysicsShape } from '@babylonjs/core/Physics/v2/physicsShape';
import { PhysicsMotionType, PhysicsPrestepType } from '@babylonjs/core/Physics/v2/IPhysicsEnginePlugin';
import type { PhysicsWorld } from './physicsWorld';

export type ShapeKind =
  | { kind: 'box'; size: [number, number, number] }
  | { kind: 'sphere'; radius: number }
  /** Along the mesh's local y axis. */
  | { kind: 'cylinder'; radius: number; height: number };

export interface BodyOptions {
  motion: 'static' | 'animated' | 'dynamic';
  shape: ShapeKind;
  /** kg; dynamic bodies only. */
  mass?: number;
  /** Level surfaces use friction 1 and restitution 0: Havok combines friction by MINIMUM and restitution by MAXIMUM, so the ball's own values decide. */
  friction?: number;
  restitution?: number;
}

function makeShape(shape: ShapeKind, scene: Scene): PhysicsShape {
  switch (shape.kind) {
    case 'box':
      return new PhysicsShapeBox(Vector3.Zero(), Quaternion.Identity(), new Vector3(...shape.size), scene);
    case 'sphere':
      return new PhysicsShapeSphere(Vector3.Zero(), shape.radius, scene);
    case 'cylinder':
      return new PhysicsShapeCylinder(
        new Vector3(0, -shape.height / 2, 0),
        new Vector3(0, shape.height / 2, 0),
        shape.radius,
        scene,
      );
  }
}

const MOTION = {
  static: PhysicsMotionType.STATIC,
  animated: PhysicsMotionType.ANIMATED,
  dynamic: PhysicsMotionType.DYNAMIC,
} as const;

/**
 * A Havok body for a mesh, with its shape given explicitly (not guessed from
 * the mesh bounds). Pre-step is disabled: the body drives the mesh, and
 * moving a body on purpose goes through teleport() or setTargetTransform.
 */
export function createBody(world: PhysicsWorld, mesh: Mesh, options: BodyOptions): PhysicsBody {
  const scene = world.scene;
  mesh.computeWorldMatrix(true);
  const body = new PhysicsBody(mesh, MOTION[options.motion], false, scene);
  const shape = makeShape(options.shape, scene);
  shape.material = { friction: options.friction ?? 1, restitution: options.restitution ?? 0 };
  body.shape = shape;
  if (options.motion === 'dynamic') body.setMassProperties({ mass: options.mass ?? 1 });
  else if (options.motion === 'animated') body.setMassProperties({ mass: 0 });
  body.disablePreStep = true;
  return body;
}

/** Moves a body (and its mesh) to a pose at once, without sweeping, and stops it. */
export function teleport(
  world: PhysicsWorld,
  body: PhysicsBody,
  position: Vector3,
  rotation?: Quaternion,
): void {
  const node = body.transformNode;
  node.position.copyFrom(position);
  if (rotation) {
    node.rotationQuaternion ??= Quaternion.Identity();
    node.rotationQuaternion.copyFrom(rotation);
  }
  node.computeWorldMatrix(true);
  body.setPrestepType(PhysicsPrestepType.TELEPORT);
  world.plugin.setPhysicsBodyTransformation(body, node);
  body.disablePreStep = true;
  body.setLinearVelocity(Vector3.Zero());
  body.setAngularVelocity(Vector3.Zero());
}
