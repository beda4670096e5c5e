import { CreateBox } from '@babylonjs/core/Meshes/Builders/boxBuilder';
import { Quaternion, Vector3 } from '@babylonjs/core/Maths/math.vector';
import { Physics6DoFConstraint, PhysicsConstraint } from '@babylonjs/core/Physics/v2/physicsConstraint';
import {
  PhysicsConstraintAxis,
  PhysicsConstraintType,
} from '@babylonjs/core/Physics/v2/IPhysicsEnginePlugin';
import type { ElementOf } from '../../levels/levelSchema';
import { floatingBridgePlanks } from '../../levels/floatingBodies';
import { createBody, teleport } from '../../../physics/bodies';
import type { BuildContext, LevelEntity } from './levelEntity';
import { SURFACE_COLORS } from '../../../render/materials/lookCache';
import { floatingBody, type FloatingBodyEntity } from './movingElements';

/** How far each end plank may drift from its shore anchor, m: mooring lines, not rigid hinges. */
const MOORING_SLACK = 0.25;

export interface FloatingBridgeEntity extends LevelEntity {
  /** One coupled body per plank, from `from` to `to`. */
  readonly planks: FloatingBodyEntity[];
}

/**
 * Planks that float on a pool by the water's pressure: neighbours are hinged across the gap between
 * them, so the deck bends under a load; the end planks are moored to the shores with some slack, so
 * the chain can sag without fighting its constraints.
 */
export function buildFloatingBridge(
  el: ElementOf<'floatingBridge'>,
  ctx: BuildContext,
): FloatingBridgeEntity {
  const layout = floatingBridgePlanks(el);
  const scene = ctx.world.scene;
  const turn = Quaternion.RotationAxis(Vector3.Up(), (layout[0].yaw * Math.PI) / 180);
  const material = ctx.looks.get(SURFACE_COLORS.wood);
  const planks = layout.map((p, i) => {
    const mesh = CreateBox(
      `${el.id}-${i}`,
      { width: p.size[0], height: p.size[1], depth: p.size[2] },
      ctx.scene,
    );
    mesh.parent = ctx.root;
    mesh.position.set(...p.position);
    mesh.rotationQuaternion = turn.clone();
    mesh.material = material;
    const body = createBody(ctx.world, mesh, {
      motion: 'dynamic',
      shape: { kind: 'box', size: p.size },
      mass: p.mass,
    });
    return {
      mesh,
      body,
      home: new Vector3(...p.position),
      coupled: floatingBody(ctx.world, `${el.id}-${i}`, mesh, body, p.mass),
    };
  });
  const halfPitch = (layout[0].size[2] + el.gap) / 2;
  const across = new Vector3(1, 0, 0);
  for (let i = 0; i + 1 < planks.length; i++) {
    const hinge = new PhysicsConstraint(
      PhysicsConstraintType.HINGE,
      {
        pivotA: new Vector3(0, 0, halfPitch),
        pivotB: new Vector3(0, 0, -halfPitch),
        axisA: across,
        axisB: across,
        collision: false,
      },
      scene,
    );
    planks[i].body.addConstraint(planks[i + 1].body, hinge);
  }
  // Static anchors at the two shores, each tied to its end plank's outer edge.
  const anchors = [
    { at: el.from, plank: planks[0], pivot: new Vector3(0, 0, -layout[0].size[2] / 2) },
    { at: el.to, plank: planks[planks.length - 1], pivot: new Vector3(0, 0, layout[0].size[2] / 2) },
  ].map(({ at, plank, pivot }, k) => {
    const mesh = CreateBox(`${el.id}-anchor-${k}`, { size: 0.05 }, ctx.scene);
    mesh.parent = ctx.root;
    mesh.position.set(...at);
    mesh.isVisible = false;
    mesh.material = material;
    const body = createBody(ctx.world, mesh, {
      motion: 'static',
      shape: { kind: 'box', size: [0.05, 0.05, 0.05] },
    });
    // A line, slack up to its length: Babylon's DISTANCE constraint would hold the distance fixed
    // (its min and max limits are both maxDistance), a rod that shoved the end planks 0.25 m at the
    // first tick and buckled the chain (4–5 m/s kicks along a 12-plank deck).
    const line = new Physics6DoFConstraint(
      { pivotA: Vector3.Zero(), pivotB: pivot, collision: false },
      [{ axis: PhysicsConstraintAxis.LINEAR_DISTANCE, minLimit: 0, maxLimit: MOORING_SLACK + el.gap }],
      scene,
    );
    body.addConstraint(plank.body, line);
    return mesh;
  });
  const goHome = () => planks.forEach((p) => teleport(ctx.world, p.body, p.home, turn));
  return {
    planks: planks.map((p) => p.coupled),
    reset: goHome,
    dispose: () => [...planks.map((p) => p.mesh), ...anchors].forEach((m) => m.dispose()),
  };
}
