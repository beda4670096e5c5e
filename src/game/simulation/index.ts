export * from './GameSimulation';
export { pushDirection } from '../rules/ballForces';
export type { GameEvent, GameEventType, GameStatus, Medal } from '../rules/events';
export type { BallMaterialName } from '../levels/ballMaterialNames';
export { BALL_MATERIALS } from '../rules/materials';
