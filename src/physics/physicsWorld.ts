import type { Scene } from '@babylonjs/core/scene';
import { Vector3 } from '@babylonjs/core/Maths/math.vector';
import { HavokPlugin } from '@babylonjs/core/Physics/v2/Plugins/havokPlugin';
import type { PhysicsEngine } from '@babylonjs/core/Physics/v2/physicsEngine';
// Side effects: Scene.enablePhysics / getPhysicsEngine for Physics V2.
import '@babylonjs/core/Physics/v2/physicsEngineComponent';
import '@babylonjs/core/Physics/joinedPhysicsEngineComponent';

/** The world's constants, given by the game (physics knows no game rules). */
export interface PhysicsWorldOptions {
  /** Magnitude of gravity along −y (m/s²). */
  gravity: number;
  /** The one fixed step Havok takes per step() (s). */
  stepSeconds: number;
}

/**
 * Havok on a scene, stepped by us at a fixed step (the game's TICK_RATE: see
 * game/rules/tickRate.ts for why 120 Hz). `useDeltaForWorldStep = false` makes Havok always integrate
 * exactly one fixed step, and `scene.physicsEnabled = false` stops
 * `scene.render()` from stepping it with the frame time: rendering stays
 * decoupled from physics and replays are independent of the frame rate.
 */
export class PhysicsWorld {
  readonly plugin: HavokPlugin;
  readonly engine: PhysicsEngine;

  constructor(
    readonly scene: Scene,
    havok: unknown,
    readonly options: PhysicsWorldOptions,
  ) {
    this.plugin = new HavokPlugin(false, havok);
    scene.enablePhysics(new Vector3(0, -options.gravity, 0), this.plugin);
    scene.physicsEnabled = false;
    this.engine = scene.getPhysicsEngine() as PhysicsEngine;
    this.engine.setTimeStep(options.stepSeconds);
  }

  /** Exactly one fixed step. */
  step(): void {
    this.scene.onBeforePhysicsObservable.notifyObservers(this.scene);
    this.plugin.executeStep(this.options.stepSeconds, this.engine.getBodies());
    this.scene.onAfterPhysicsObservable.notifyObservers(this.scene);
  }

  dispose(): void {
    this.scene.disablePhysicsEngine();
  }
}
