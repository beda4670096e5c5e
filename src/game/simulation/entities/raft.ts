import { CreateBox } from '@babylonjs/core/Meshes/Builders/boxBuilder';
import { Quaternion, Vector3 } from '@babylonjs/core/Maths/math.vector';
import type { ElementOf } from '../../levels/levelSchema';
import { raftStart } from '../../levels/floatingBodies';
import { createBody, teleport } from '../../../physics/bodies';
import type { BuildContext, LevelEntity } from './levelEntity';
import { SURFACE_COLORS } from '../../../render/materials/lookCache';
import { floatingBody, type FloatingBodyEntity } from './movingElements';
import { TICK_RATE } from '../../../core/constants';

/** The cable's own period (s): how fast the raft follows the point it is pulled to. */
const CABLE_PERIOD = 1.5;
/** Critically damped: the raft closes on the cable's point without swinging past it. */
const CABLE_DAMPING_RATIO = 1;

export type RaftEntity = LevelEntity & FloatingBodyEntity;

/** Where the cable pulls the raft at `seconds`: from → to and back once per period, resting at each end (cosine). */
export function raftCablePoint(el: ElementOf<'raft'>, seconds: number): [number, number] {
  const s = (1 - Math.cos((2 * Math.PI * seconds) / el.period)) / 2;
  return [el.from[0] + s * (el.to[0] - el.from[0]), el.from[2] + s * (el.to[2] - el.from[2])];
}

/**
 * A cable ferry: a dynamic box that the water floats (coupled like a push box) and a cable pulls
 * across the surface only. Each tick the cable is a critically damped spring, horizontal, toward
 * its point on the ferry's schedule, with its own mass as the scale (a load rides along and lags a
 * little), and a spring on yaw keeps the raft square to its course. Vertical force, roll and pitch
 * are all the water's: a load that is too heavy sinks the raft under it.
 */
export function buildRaft(el: ElementOf<'raft'>, ctx: BuildContext): RaftEntity {
  const start = raftStart(el);
  const mesh = CreateBox(el.id, { width: el.size[0], height: el.size[1], depth: el.size[2] }, ctx.scene);
  mesh.parent = ctx.root;
  mesh.position.set(...start.position);
  mesh.rotationQuaternion = Quaternion.Identity();
  mesh.material = ctx.looks.get(SURFACE_COLORS.wood);
  const body = createBody(ctx.world, mesh, {
    motion: 'dynamic',
    shape: { kind: 'box', size: el.size },
    mass: start.mass,
  });
  const omega = (2 * Math.PI) / CABLE_PERIOD;
  const stiffness = start.mass * omega * omega;
  const damping = 2 * CABLE_DAMPING_RATIO * start.mass * omega;
  const [w, , l] = el.size;
  const yawInertia = (start.mass * (w * w + l * l)) / 12;
  const force = new Vector3();
  const torque = new Vector3();
  const home = new Vector3(...start.position);
  return {
    ...floatingBody(ctx.world, el.id, mesh, body, start.mass),
    beforeStep: (tick) => {
      const t = tick / TICK_RATE;
      const [px, pz] = raftCablePoint(el, t);
      // The point's own velocity, so the spring damps the raft's motion relative to the cable, not to the shore.
      const [ax, az] = raftCablePoint(el, t + 1 / TICK_RATE);
      const v = body.getLinearVelocity();
      force.set(
        stiffness * (px - mesh.position.x) - damping * (v.x - (ax - px) * TICK_RATE),
        0,
        stiffness * (pz - mesh.position.z) - damping * (v.z - (az - pz) * TICK_RATE),
      );
      body.applyForce(force, mesh.position);
      const q = mesh.rotationQuaternion!;
      const yaw = Math.atan2(2 * (q.w * q.y + q.x * q.z), 1 - 2 * (q.y * q.y + q.x * q.x));
      const spin = body.getAngularVelocity().y;
      body.applyTorque(torque.set(0, yawInertia * (-omega * omega * yaw - 2 * omega * spin), 0));
    },
    reset: () => teleport(ctx.world, body, home, Quaternion.Identity()),
    dispose: () => mesh.dispose(),
  };
}
