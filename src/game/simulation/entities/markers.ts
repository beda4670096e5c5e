import { CreateBox } from '@babylonjs/core/Meshes/Builders/boxBuilder';
import { CreateCylinder } from '@babylonjs/core/Meshes/Builders/cylinderBuilder';
import { CreateSphere } from '@babylonjs/core/Meshes/Builders/sphereBuilder';
import { CreateTorus } from '@babylonjs/core/Meshes/Builders/torusBuilder';
import type { Mesh } from '@babylonjs/core/Meshes/mesh';
import type { ElementOf, LevelData } from '../../levels/levelSchema';
import { BALL_MATERIALS } from '../../rules/materials';
import type { BuildContext, LevelEntity } from './levelEntity';
import type { Rgb } from '../../../render/materials/lookCache';

/**
 * Elements without colliders: trigger markers the rules test geometrically,
 * placeholder water and geysers, and decorations.
 */
function owned(ctx: BuildContext, ...meshes: Mesh[]): () => void {
  for (const mesh of meshes) {
    mesh.parent = ctx.root;
    mesh.isPickable = false;
  }
  return () => meshes.forEach((m) => m.dispose());
}

const CHECKPOINT_STEEL: Rgb = [0.62, 0.64, 0.68];
const CHECKPOINT_IDLE: Rgb = [0.55, 0.55, 0.6];
const CHECKPOINT_ACTIVE: Rgb = [0.3, 0.95, 0.45];

/** A standing steel ring with a lamp ring inside it, lit green once activated. */
export function buildCheckpoint(el: ElementOf<'checkpoint'>, ctx: BuildContext): LevelEntity {
  const ring = CreateTorus(el.id, { diameter: el.radius * 2, thickness: 0.12, tessellation: 32 }, ctx.scene);
  ring.position.set(...el.position);
  ring.rotation.x = Math.PI / 2;
  ring.material = ctx.looks.get(CHECKPOINT_STEEL, 1, 0.3, 0, 'metal');
  // The lamp swaps its plain material; the steel keeps the texture CourseMaterials gave it at load.
  const lamp = CreateTorus(
    `${el.id}-lamp`,
    { diameter: el.radius * 2 - 0.16, thickness: 0.05, tessellation: 32 },
    ctx.scene,
  );
  lamp.position.set(...el.position);
  lamp.rotation.x = Math.PI / 2;
  lamp.material = ctx.looks.get(CHECKPOINT_IDLE, 1, 0.3);
  let lit = false;
  return {
    afterRules: (rules) => {
      const now = rules.activatedCheckpoints.has(el.id);
      if (now !== lit)
        lamp.material = ctx.looks.get(now ? CHECKPOINT_ACTIVE : CHECKPOINT_IDLE, 1, 0.3, now ? 0.6 : 0);
      lit = now;
    },
    dispose: owned(ctx, ring, lamp),
  };
}

/** A translucent bubble in the colour of the material it gives. */
export function buildSwitcher(el: ElementOf<'switcher'>, ctx: BuildContext): LevelEntity {
  const color = BALL_MATERIALS[el.material].look.color;
  const shell = CreateSphere(`switcher-${el.material}`, { diameter: el.radius * 2, segments: 16 }, ctx.scene);
  shell.position.set(...el.position);
  shell.material = ctx.looks.get(color, 0.35, 0.4, 0.4);
  const core = CreateSphere('switcher-core', { diameter: el.radius * 0.6, segments: 12 }, ctx.scene);
  core.position.set(...el.position);
  core.material = ctx.looks.get(color, 1, 0.4, 0.3);
  return { dispose: owned(ctx, shell, core) };
}

export function buildExtraLife(el: ElementOf<'extraLife'>, ctx: BuildContext): LevelEntity {
  const orb = CreateSphere(el.id, { diameter: el.radius * 2, segments: 12 }, ctx.scene);
  orb.position.set(...el.position);
  orb.material = ctx.looks.get([1, 0.82, 0.2], 1, 0.8, 0.5, 'metal');
  return {
    afterRules: (rules) => orb.setEnabled(!rules.collectedLives.has(el.id)),
    dispose: owned(ctx, orb),
  };
}

export function buildGoal(goal: LevelData['goal'], ctx: BuildContext): LevelEntity {
  const zone = CreateBox(
    'goal',
    { width: goal.size[0], height: goal.size[1], depth: goal.size[2] },
    ctx.scene,
  );
  zone.position.set(...goal.position);
  zone.material = ctx.looks.get([1, 0.85, 0.3], 0.3, 0.2, 0.6);
  return { dispose: owned(ctx, zone) };
}

/** The analytic fallback's translucent box (an SPH pool draws its own particles). */
export function buildWater(el: ElementOf<'water'>, ctx: BuildContext): LevelEntity {
  if (ctx.fluidElements.has(el)) return { dispose: () => undefined };
  const box = CreateBox('water', { width: el.size[0], height: el.size[1], depth: el.size[2] }, ctx.scene);
  box.position.set(...el.position);
  box.material = ctx.looks.get([0.15, 0.42, 0.8], 0.55, 0.6);
  return { dispose: owned(ctx, box) };
}

export function buildGeyser(el: ElementOf<'geyser'>, ctx: BuildContext): LevelEntity {
  if (ctx.fluidElements.has(el)) return { dispose: () => undefined };
  const column = CreateCylinder(
    'geyser',
    { diameter: el.radius * 2, height: el.height, tessellation: 24 },
    ctx.scene,
  );
  column.position.set(el.position[0], el.position[1] + el.height / 2, el.position[2]);
  column.material = ctx.looks.get([0.85, 0.92, 1], 0.25, 0.2, 0.4);
  // Where the renderer can, it hides this stand-in and draws the jet as water (render/waterSurface/jetStreams).
  column.metadata = { dryGeyser: el };
  return { dispose: owned(ctx, column) };
}

export function buildDecoration(el: ElementOf<'decoration'>, ctx: BuildContext): LevelEntity {
  const s = el.scale;
  const [x, y, z] = el.position;
  const meshes: Mesh[] = [];
  // Trees come from the procedural nature around the course (src/render/nature), kept clear of it.
  if (el.kind === 'tree') return { dispose: () => undefined };
  if (el.kind === 'bush') {
    const bush = CreateSphere('bush', { diameter: 1.2 * s, segments: 8 }, ctx.scene);
    bush.position.set(x, y + 0.4 * s, z);
    bush.material = ctx.looks.get(el.color ?? [0.28, 0.52, 0.26], 1, 0.1, 0, 'grass');
    meshes.push(bush);
  } else if (el.kind === 'rock') {
    const rock = CreateSphere('rock', { diameter: 1 * s, segments: 4 }, ctx.scene);
    rock.position.set(x, y + 0.3 * s, z);
    rock.scaling.y = 0.6;
    rock.material = ctx.looks.get(el.color ?? [0.5, 0.5, 0.48], 1, 0.1, 0, 'stone');
    meshes.push(rock);
  } else {
    const pillar = CreateCylinder(
      'pillar',
      { diameter: 0.8 * s, height: 4 * s, tessellation: 12 },
      ctx.scene,
    );
    pillar.position.set(x, y + 2 * s, z);
    pillar.material = ctx.looks.get(el.color ?? [0.8, 0.78, 0.72], 1, 0.1, 0, 'stone');
    meshes.push(pillar);
  }
  return { dispose: owned(ctx, ...meshes) };
}
