import type { Scene } from '@babylonjs/core/scene';
import type { TransformNode } from '@babylonjs/core/Meshes/transformNode';
import type { PhysicsWorld } from '../../../physics/physicsWorld';
import type { GameRules } from '../../rules/gameRules';
import type { LookCache } from '../../../render/materials/lookCache';

/** What every entity factory gets: where to build, and with what. */
export interface BuildContext {
  scene: Scene;
  world: PhysicsWorld;
  root: TransformNode;
  looks: LookCache;
  /**
   * Elements the fluid draws and simulates itself (pools, and geysers standing in them): they get
   * no placeholder mesh. Empty under the analytic fallback.
   */
  fluidElements: ReadonlySet<object>;
}

/** Per-tick hooks of a built level element; all optional. */
export interface LevelEntity {
  /** Before the physics step: move kinematic bodies to where they must be at `tick + 1`. */
  beforeStep?(tick: number): void;
  /** After the rules step: react to rule state (a checkpoint lit, a gate opened). */
  afterRules?(rules: GameRules): void;
  /** The ball respawned (a life lost, or restart at the checkpoint); the rules have already reacted. */
  respawned?(rules: GameRules): void;
  /** The level restarted after game over: back to the initial state. */
  reset?(): void;
  dispose(): void;
}
