import { CreateBox } from '@babylonjs/core/Meshes/Builders/boxBuilder';
import type { Mesh } from '@babylonjs/core/Meshes/mesh';
import type { PhysicsBody } from '@babylonjs/core/Physics/v2/physicsBody';
import { Quaternion, Vector3 } from '@babylonjs/core/Maths/math.vector';
import { elementsOfType, type ElementOf } from '../../levels/levelSchema';
import type { GameRules } from '../../rules/gameRules';
import { createBody, teleport } from '../../../physics/bodies';
import type { PhysicsWorld } from '../../../physics/physicsWorld';
import type { BuildContext, LevelEntity } from './levelEntity';
import { SURFACE_COLORS } from '../../../render/materials/lookCache';
import { poseAlong } from './staticGeometry';
import { lerp } from '../../../core/vec';
import { TICK_RATE, GRAVITY } from '../../../core/constants';

/** Gates sink into the floor over this long once opened. */
const GATE_OPEN_SECONDS = 1;
/** Painted steel for gates; the trigger plates' paint (CourseMaterials' gate and plate looks). */
const GATE_TINT: [number, number, number] = [0.36, 0.4, 0.46];
const PLATE_BALL: [number, number, number] = [0.95, 0.68, 0.15];
const PLATE_BLOCK: [number, number, number] = [0.62, 0.44, 0.26];

/** A moving platform or a gate: its pose and velocity, for the pools it moves through (movingSolids). */
export interface MovingSolidEntity extends LevelEntity {
  readonly id: string;
  state(): BodyPose;
}

/** Back and forth between from and to, easing at the ends: (1 - cos)/2 per round trip. */
export function buildMovingPlatform(el: ElementOf<'movingPlatform'>, ctx: BuildContext): MovingSolidEntity {
  const mesh = CreateBox(el.id, { width: el.size[0], height: el.size[1], depth: el.size[2] }, ctx.scene);
  mesh.parent = ctx.root;
  mesh.position.set(...el.from);
  mesh.material = ctx.looks.get(SURFACE_COLORS[el.surface]);
  const body = createBody(ctx.world, mesh, { motion: 'animated', shape: { kind: 'box', size: el.size } });
  const at = (tick: number) => {
    const phase = (2 * Math.PI * tick) / (TICK_RATE * el.period);
    return new Vector3(...lerp(el.from, el.to, (1 - Math.cos(phase)) / 2));
  };
  return {
    id: el.id,
    state: () => bodyPose(mesh, body),
    beforeStep: (tick) => body.setTargetTransform(at(tick + 1), Quaternion.Identity()),
    dispose: () => mesh.dispose(),
  };
}

export function buildGate(el: ElementOf<'gate'>, ctx: BuildContext): MovingSolidEntity {
  const mesh = CreateBox(el.id, { width: el.size[0], height: el.size[1], depth: el.size[2] }, ctx.scene);
  mesh.parent = ctx.root;
  mesh.position.set(...el.position);
  mesh.material = ctx.looks.get(GATE_TINT, 1, 0.3, 0, 'gate');
  const marker = CreateBox(
    `${el.id}-trigger`,
    { width: el.trigger.size[0], height: 0.05, depth: el.trigger.size[2] },
    ctx.scene,
  );
  marker.parent = ctx.root;
  marker.position.set(
    el.trigger.position[0],
    el.trigger.position[1] - el.trigger.size[1] / 2 + 0.03,
    el.trigger.position[2],
  );
  // A tread plate painted amber for the ball, wood-brown for a crate: what is meant to press it.
  marker.material = ctx.looks.get(el.trigger.by === 'ball' ? PLATE_BALL : PLATE_BLOCK, 1, 0.1, 0.12, 'plate');
  const body = createBody(ctx.world, mesh, { motion: 'animated', shape: { kind: 'box', size: el.size } });
  const closed = new Vector3(...el.position);
  let open = false;
  let progress = 0;
  return {
    id: el.id,
    state: () => bodyPose(mesh, body),
    beforeStep: () => {
      if (open) progress = Math.min(1, progress + 1 / (GATE_OPEN_SECONDS * TICK_RATE));
      body.setTargetTransform(closed.add(new Vector3(0, -el.size[1] * progress, 0)), Quaternion.Identity());
    },
    afterRules: (rules: GameRules) => {
      open = rules.openGates.has(el.id);
    },
    reset: () => {
      open = false;
      progress = 0;
      teleport(ctx.world, body, closed, Quaternion.Identity());
    },
    dispose: () => {
      mesh.dispose();
      marker.dispose();
    },
  };
}

/**
 * Planks from → to. They are kinematic, so a collapse is scripted rather
 * than simulated: each plank drops under gravity after a delay growing from
 * the breaking point, which is deterministic and cheap.
 */
export function buildBridge(el: ElementOf<'bridge'>, ctx: BuildContext): LevelEntity {
  const pose = poseAlong(el.from, el.to);
  const pitch = pose.length / el.planks;
  const thickness = 0.2;
  const planks: { mesh: Mesh; body: PhysicsBody; home: Vector3 }[] = [];
  for (let i = 0; i < el.planks; i++) {
    const t = (i + 0.5) / el.planks;
    const home = new Vector3(...lerp(el.from, el.to, t)).subtract(pose.up.scale(thickness / 2));
    const mesh = CreateBox(
      `${el.id}-${i}`,
      { width: el.width, height: thickness, depth: pitch * 0.92 },
      ctx.scene,
    );
    mesh.parent = ctx.root;
    mesh.position.copyFrom(home);
    mesh.rotationQuaternion = pose.rotation.clone();
    mesh.material = ctx.looks.get(i % 2 === 0 ? SURFACE_COLORS.wood : [0.5, 0.34, 0.18]);
    const body = createBody(ctx.world, mesh, {
      motion: 'animated',
      shape: { kind: 'box', size: [el.width, thickness, pitch * 0.92] },
    });
    planks.push({ mesh, body, home });
  }
  let collapsedAt: number | null = null;
  let collapsed = false;
  const rebuild = () => {
    collapsedAt = null;
    collapsed = false;
    for (const plank of planks) teleport(ctx.world, plank.body, plank.home, pose.rotation);
  };
  return {
    beforeStep: (tick) => {
      planks.forEach((plank, i) => {
        let drop = 0;
        if (collapsedAt !== null) {
          const t = (tick + 1 - collapsedAt) / TICK_RATE - 0.04 * Math.abs(i - el.planks / 2);
          drop = t > 0 ? Math.min(40, 0.5 * GRAVITY * t * t) : 0;
        }
        plank.body.setTargetTransform(plank.home.add(new Vector3(0, -drop, 0)), pose.rotation);
      });
    },
    afterRules: (rules) => {
      const now = rules.collapsedBridges.has(el.id);
      if (now && !collapsed) collapsedAt = rules.tick;
      if (!now && collapsed) rebuild(); // the rules rebuild bridges on respawn
      collapsed = now;
    },
    reset: () => rebuild(),
    dispose: () => planks.forEach((p) => p.mesh.dispose()),
  };
}

/** A dynamic box the water couples: a push box or a floating plank. */
export interface FloatingBodyEntity {
  readonly id: string;
  position(): [number, number, number];
  /** Pose and velocities, as the fluid solver takes them. */
  state(): BodyPose;
  /** A force at the centre of mass and a torque, for the next Havok step (the water's push). */
  applyForceAndTorque(force: [number, number, number], torque: [number, number, number]): void;
  /** Raises the box's inertia by `kg` (the added-mass correction; 0 out of the water). */
  setExtraMass(kg: number): void;
  /** Scales its velocity and spin by `keep` (a pool settling with it in the water: PoolRelaxation). */
  damp(keep: number): void;
  /** Moves it to `position`, level and at rest (tests and tools: a body set down by hand). */
  place(position: [number, number, number]): void;
}

export type PushBoxEntity = LevelEntity & FloatingBodyEntity;

/** The water-coupling half of a FloatingBodyEntity for a Havok box of `mass` kg. */
export function floatingBody(
  world: PhysicsWorld,
  id: string,
  mesh: Mesh,
  body: PhysicsBody,
  mass: number,
): FloatingBodyEntity {
  const force = new Vector3();
  const torque = new Vector3();
  let extraMass = 0;
  return {
    id,
    position: () => [mesh.position.x, mesh.position.y, mesh.position.z],
    state: () => bodyPose(mesh, body),
    applyForceAndTorque: (f, t) => {
      body.applyForce(force.set(...f), mesh.position);
      body.applyTorque(torque.set(...t));
    },
    setExtraMass: (kg) => {
      if (Math.abs(kg - extraMass) <= 0.005 * (mass + extraMass)) return;
      extraMass = kg;
      body.setMassProperties({ mass: mass + kg });
    },
    damp: (keep) => {
      body.setLinearVelocity(body.getLinearVelocity().scaleInPlace(keep));
      body.setAngularVelocity(body.getAngularVelocity().scaleInPlace(keep));
    },
    place: (position) => teleport(world, body, new Vector3(...position), Quaternion.Identity()),
  };
}

export interface BodyPose {
  position: [number, number, number];
  orientation: [number, number, number, number];
  velocity: [number, number, number];
  angularVelocity: [number, number, number];
}

/** A Havok body's pose and velocities (its mesh holds the pose after each step). */
export function bodyPose(mesh: Mesh, body: PhysicsBody): BodyPose {
  const q = mesh.rotationQuaternion ?? Quaternion.Identity();
  const v = body.getLinearVelocity();
  const w = body.getAngularVelocity();
  return {
    position: [mesh.position.x, mesh.position.y, mesh.position.z],
    orientation: [q.x, q.y, q.z, q.w],
    velocity: [v.x, v.y, v.z],
    angularVelocity: [w.x, w.y, w.z],
  };
}

export function buildPushBox(el: ElementOf<'pushBox'>, ctx: BuildContext): PushBoxEntity {
  const mesh = CreateBox(el.id, { width: el.size[0], height: el.size[1], depth: el.size[2] }, ctx.scene);
  mesh.parent = ctx.root;
  mesh.position.set(...el.position);
  mesh.rotationQuaternion = Quaternion.Identity();
  mesh.material = ctx.looks.get([0.42, 0.3, 0.2], 1, 0.1, 0, 'crate');
  const body = createBody(ctx.world, mesh, {
    motion: 'dynamic',
    shape: { kind: 'box', size: el.size },
    mass: el.mass,
    friction: el.friction,
  });
  const home = new Vector3(...el.position);
  const goHome = () => teleport(ctx.world, body, home, Quaternion.Identity());
  return {
    ...floatingBody(ctx.world, el.id, mesh, body, el.mass),
    // A box pushed off the level or into a corner comes back when the ball respawns, unless it
    // has already opened its gate (then it has done its job and stays on the plate).
    respawned: (rules) => {
      const opened = elementsOfType(rules.level, 'gate').some(
        (g) => g.trigger.blockId === el.id && rules.openGates.has(g.id),
      );
      if (!opened) goHome();
    },
    reset: goHome,
    dispose: () => mesh.dispose(),
  };
}
