import { Mesh } from '@babylonjs/core/Meshes/mesh';
import { CreateBox } from '@babylonjs/core/Meshes/Builders/boxBuilder';
import { CreateCylinder } from '@babylonjs/core/Meshes/Builders/cylinderBuilder';
import { Quaternion, Vector3 } from '@babylonjs/core/Maths/math.vector';
import type { ElementOf } from '../../levels/levelSchema';
import { createBody } from '../../../physics/bodies';
import type { BuildContext, LevelEntity } from './levelEntity';
import { SURFACE_COLORS } from '../../../render/materials/lookCache';
import type { Vec3 } from '../../../core/vec';

/** A pose whose local +z runs from `from` to `to`, local +y as close to world up as possible. */
export function poseAlong(
  from: Vec3,
  to: Vec3,
): { center: Vector3; rotation: Quaternion; length: number; up: Vector3 } {
  const a = new Vector3(...from);
  const b = new Vector3(...to);
  const dir = b.subtract(a);
  const length = dir.length();
  dir.scaleInPlace(1 / length);
  const worldUp = Math.abs(dir.y) > 0.99 ? new Vector3(1, 0, 0) : Vector3.Up();
  const right = Vector3.Cross(worldUp, dir).normalize();
  const up = Vector3.Cross(dir, right).normalize();
  const rotation = Quaternion.FromLookDirectionLH(dir, up);
  return { center: a.add(b).scaleInPlace(0.5), rotation, length, up };
}

function finish(mesh: Mesh, ctx: BuildContext): LevelEntity {
  mesh.parent = ctx.root;
  return { dispose: () => mesh.dispose() };
}

export function buildBox(el: ElementOf<'box'>, ctx: BuildContext): LevelEntity {
  const mesh = CreateBox(
    el.id ?? 'box',
    { width: el.size[0], height: el.size[1], depth: el.size[2] },
    ctx.scene,
  );
  mesh.position.set(...el.position);
  mesh.rotationQuaternion = Quaternion.RotationYawPitchRoll((el.rotationY * Math.PI) / 180, 0, 0);
  mesh.material = ctx.looks.get(SURFACE_COLORS[el.surface]);
  createBody(ctx.world, mesh, { motion: 'static', shape: { kind: 'box', size: el.size } });
  return finish(mesh, ctx);
}

/** The slab's top face runs along from → to, so authors give the surface the ball rolls on. */
export function buildRamp(el: ElementOf<'ramp'>, ctx: BuildContext): LevelEntity {
  const pose = poseAlong(el.from, el.to);
  const mesh = CreateBox('ramp', { width: el.width, height: el.thickness, depth: pose.length }, ctx.scene);
  mesh.position.copyFrom(pose.center.subtract(pose.up.scale(el.thickness / 2)));
  mesh.rotationQuaternion = pose.rotation;
  mesh.material = ctx.looks.get(SURFACE_COLORS[el.surface]);
  createBody(ctx.world, mesh, {
    motion: 'static',
    shape: { kind: 'box', size: [el.width, el.thickness, pose.length] },
  });
  return finish(mesh, ctx);
}

export function buildCylinder(el: ElementOf<'cylinder'>, ctx: BuildContext): LevelEntity {
  const mesh = CreateCylinder(
    'cylinder',
    { diameter: el.radius * 2, height: el.height, tessellation: 32 },
    ctx.scene,
  );
  mesh.position.set(...el.position);
  mesh.material = ctx.looks.get(SURFACE_COLORS[el.surface]);
  createBody(ctx.world, mesh, {
    motion: 'static',
    shape: { kind: 'cylinder', radius: el.radius, height: el.height },
  });
  return finish(mesh, ctx);
}

export function buildRail(el: ElementOf<'rail'>, ctx: BuildContext): LevelEntity {
  const pose = poseAlong(el.from, el.to);
  const mesh = CreateCylinder(
    'rail',
    { diameter: el.radius * 2, height: pose.length, tessellation: 12 },
    ctx.scene,
  );
  mesh.position.copyFrom(pose.center);
  // The cylinder's axis is local y; turn it onto the pose's z.
  mesh.rotationQuaternion = pose.rotation.multiply(Quaternion.RotationAxis(Vector3.Right(), Math.PI / 2));
  mesh.material = ctx.looks.get(SURFACE_COLORS[el.surface], 1, 0.6);
  createBody(ctx.world, mesh, {
    motion: 'static',
    shape: { kind: 'cylinder', radius: el.radius, height: pose.length },
  });
  return finish(mesh, ctx);
}
