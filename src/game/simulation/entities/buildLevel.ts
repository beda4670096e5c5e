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
  type PushBoxEntity,
} from './movingElements';
import { buildBox, buildCylinder, buildRail, buildRamp } from './staticGeometry';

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
  switcher: buildSwitcher,
  checkpoint: buildCheckpoint,
  extraLife: buildExtraLife,
  water: buildWater,
  geyser: buildGeyser,
  decoration: buildDecoration,
};

export interface BuiltLevel {
  entities: LevelEntity[];
  pushBoxes: PushBoxEntity[];
}

export function buildLevel(level: LevelData, ctx: BuildContext): BuiltLevel {
  const entities: LevelEntity[] = [buildGoal(level.goal, ctx)];
  const pushBoxes: PushBoxEntity[] = [];
  for (const element of level.elements) {
    const factory = ELEMENT_FACTORIES[element.type] as Factory<typeof element.type>;
    const entity = factory(element, ctx);
    entities.push(entity);
    if (element.type === 'pushBox') pushBoxes.push(entity as PushBoxEntity);
  }
  return { entities, pushBoxes };
}
