import { CreateBox } from '@babylonjs/core/Meshes/Builders/boxBuilder';
import { CreateCylinder } from '@babylonjs/core/Meshes/Builders/cylinderBuilder';
import { TransformNode } from '@babylonjs/core/Meshes/transformNode';
import type { Mesh } from '@babylonjs/core/Meshes/mesh';
import { Quaternion, Vector3 } from '@babylonjs/core/Maths/math.vector';
import type { ElementOf } from '../../levels/levelSchema';
import { fanColumn, fanHousing, fanOn } from '../../rules/airFlow';
import { createBody } from '../../../physics/bodies';
import type { BuildContext, LevelEntity } from './levelEntity';
import { mulberry32 } from '../../../core/random';
import type { Vec3 } from '../../../core/vec';
import { TICK_RATE } from '../../../core/constants';

const STREAKS = 12;
/** The streaks drift at this share of the air speed: the real 60 m/s would be a blur. */
const STREAK_SPEED_SHARE = 0.08;
const HOUSING_TINT: [number, number, number] = [0.42, 0.47, 0.52];
const GRILLE_TINT: [number, number, number] = [0.62, 0.64, 0.66];

/** The rotation that turns local +y onto the world axis. */
function turnOnto(axis: Vec3): Quaternion {
  if (axis[1] < -0.5) return Quaternion.RotationAxis(Vector3.Right(), Math.PI);
  const q = new Quaternion();
  Quaternion.FromUnitVectorsToRef(Vector3.Up(), new Vector3(...axis), q);
  return q;
}

/**
 * A fan: a solid metal housing behind the grille (the collider), the grille and a spinning rotor
 * on its face, and faint streaks of air drifting along the column while it blows. The push itself
 * is the rules' (airFlow.ts, through ballForces); this is what it looks like.
 */
export function buildFan(el: ElementOf<'fan'>, ctx: BuildContext): LevelEntity {
  const column = fanColumn(el);
  const axis = column.axis;
  const { center, size } = fanHousing(el);
  const housing = CreateBox('fan-housing', { width: size[0], height: size[1], depth: size[2] }, ctx.scene);
  housing.position.set(...center);
  housing.material = ctx.looks.get(HOUSING_TINT, 1, 0.3, 0, 'metal');
  createBody(ctx.world, housing, { motion: 'static', shape: { kind: 'box', size } });
  housing.parent = ctx.root;

  // The face, in a frame whose +y is the axis and whose origin is the grille's centre.
  const face = new TransformNode('fan-face', ctx.scene);
  face.parent = ctx.root;
  face.position.set(...column.origin);
  face.rotationQuaternion = turnOnto(axis);
  const grille = CreateBox(
    'fan-grille',
    { width: el.width * 0.9, height: 0.02, depth: el.width * 0.9 },
    ctx.scene,
  );
  grille.position.y = 0.01;
  grille.material = ctx.looks.get(GRILLE_TINT, 1, 0.3, 0, 'grille');
  const rotor = new TransformNode('fan-rotor', ctx.scene);
  rotor.parent = face;
  rotor.position.y = 0.03;
  const hub = CreateCylinder(
    'fan-hub',
    { diameter: el.width * 0.14, height: 0.05, tessellation: 16 },
    ctx.scene,
  );
  hub.material = ctx.looks.get([0.25, 0.27, 0.3], 1, 0.5);
  hub.parent = rotor;
  const blades: Mesh[] = [];
  for (let i = 0; i < 3; i++) {
    const blade = CreateBox(
      'fan-blade',
      { width: el.width * 0.4, height: 0.015, depth: el.width * 0.1 },
      ctx.scene,
    );
    const angle = (2 * Math.PI * i) / 3;
    blade.position.set(Math.cos(angle) * el.width * 0.22, 0, Math.sin(angle) * el.width * 0.22);
    blade.rotation.set(0.35, -angle, 0);
    blade.material = ctx.looks.get([0.72, 0.74, 0.78], 1, 0.5);
    blade.parent = rotor;
    blades.push(blade);
  }
  grille.parent = face;

  const random = mulberry32(
    Math.round(column.origin[0] * 131 + column.origin[2] * 17 + column.origin[1] * 7),
  );
  const streakLength = Math.min(1.2, el.length * 0.2);
  const streakLook = ctx.looks.get([0.92, 0.96, 1], 0.22, 0, 0.8);
  const streaks = Array.from({ length: STREAKS }, () => {
    const mesh = CreateBox('fan-air', { width: 0.03, height: streakLength, depth: 0.03 }, ctx.scene);
    mesh.material = streakLook;
    mesh.parent = face;
    mesh.isPickable = false;
    return {
      mesh,
      x: (random() - 0.5) * el.width * 0.8,
      z: (random() - 0.5) * el.width * 0.8,
      start: random(),
    };
  });
  for (const part of [grille, hub, ...blades]) part.isPickable = false;

  let spin = 0;
  const show = (tick: number) => {
    const seconds = tick / TICK_RATE;
    const on = fanOn(column, seconds);
    // A few turns a second (faster would strobe against the frame rate).
    if (on) spin = (spin + Math.min(0.2, (column.airSpeed / el.width) * 0.004)) % (2 * Math.PI);
    rotor.rotation.y = spin;
    const travel = seconds * column.airSpeed * STREAK_SPEED_SHARE;
    for (const streak of streaks) {
      const s = ((streak.start * el.length + travel) % el.length) / el.length;
      streak.mesh.position.set(streak.x, s * el.length + streakLength / 2, streak.z);
      // Fading in off the grille and out toward the column's end, as the jet's pressure falls.
      streak.mesh.visibility = on ? Math.min(1, s * 6) * (1 - s) : 0;
      streak.mesh.setEnabled(on);
    }
  };
  show(0);
  return {
    beforeStep: (tick) => show(tick + 1),
    dispose: () => {
      housing.dispose();
      face.dispose();
    },
  };
}
