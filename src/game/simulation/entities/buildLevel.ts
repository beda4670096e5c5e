import type { ElementOf, LevelData, LevelElementType } from '../../levels/levelSchema';
import type { BuildContext, LevelEntity } from './levelEntity';
import {
  buildCheckpoint,
  buildDecoration,
  buildExtraLife,
  buildGeyser,
  buildGoal,
  buildSwitcher,
  buildWater,
} from './markers';
import {
  buildBridge,
  buildGate,
  buildMovingPlatform,
  buildPushBox,
  type FloatingBodyEntity,
  type MovingSolidEntity,
  type PushBoxEntity,
} from './movingElements';
import { buildFloatingBridge, type FloatingBridgeEntity } from './floatingBridge';
import { buildRaft, type RaftEntity } from './raft';
import { buildBox, buildCylinder, buildRail, buildRamp } from './staticGeometry';
import { buildFan } from './fan';
import { buildBouncePad, type BouncePadEntity } from './bouncePad';

type Factory<T extends LevelElementType> = (element: ElementOf<T>, ctx: BuildContext) => LevelEntity;

/** The one place that maps a level element's type to the entity built for it. */
export const ELEMENT_FACTORIES: { [T in LevelElementType]: Factory<T> } = {
  box: buildBox,
  ramp: buildRamp,
  cylinder: buildCylinder,
  rail: buildRail,
  bridge: buildBridge,
  gate: buildGate,
  movingPlatform: buildMovingPlatform,
  pushBox: buildPushBox,
  floatingBridge: buildFloatingBridge,
  raft: buildRaft,
  switcher: buildSwitcher,
  checkpoint: buildCheckpoint,
  extraLife: buildExtraLife,
  water: buildWater,
  geyser: buildGeyser,
  fan: buildFan,
  bouncePad: buildBouncePad,
  decoration: buildDecoration,
};

export interface BuiltLevel {
  entities: LevelEntity[];
  pushBoxes: PushBoxEntity[];
  /** The bodies the water couples besides the ball, in the order of floatingBodies(level). */
  floaters: FloatingBodyEntity[];
  /** Moving platforms and gates, in the order of movingSolids(level). */
  solids: MovingSolidEntity[];
  /** Bounce pads, in level order (elementsOfType(level, 'bouncePad')). */
  pads: BouncePadEntity[];
}

export function buildLevel(level: LevelData, ctx: BuildContext): BuiltLevel {
  const entities: LevelEntity[] = [buildGoal(level.goal, ctx)];
  const pushBoxes: PushBoxEntity[] = [];
  const floaters: FloatingBodyEntity[] = [];
  const solids: MovingSolidEntity[] = [];
  const pads: BouncePadEntity[] = [];
  for (const element of level.elements) {
    const factory = ELEMENT_FACTORIES[element.type] as Factory<typeof element.type>;
    const entity = factory(element, ctx);
    entities.push(entity);
    if (element.type === 'pushBox') {
      pushBoxes.push(entity as PushBoxEntity);
      floaters.push(entity as PushBoxEntity);
    }
    if (element.type === 'floatingBridge') floaters.push(...(entity as FloatingBridgeEntity).planks);
    if (element.type === 'raft') floaters.push(entity as RaftEntity);
    if (element.type === 'movingPlatform' || element.type === 'gate')
      solids.push(entity as MovingSolidEntity);
    if (element.type === 'bouncePad') pads.push(entity as BouncePadEntity);
  }
  return { entities, pushBoxes, floaters, solids, pads };
}
