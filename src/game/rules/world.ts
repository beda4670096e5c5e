import { TICK_SECONDS, GRAVITY } from '../../core/constants';

/** The game's physical world as physics/ takes it (PhysicsWorldOptions): the rules' gravity, one Havok step per tick. */
export const GAME_WORLD = { gravity: GRAVITY, stepSeconds: TICK_SECONDS } as const;
