import type { Scene } from '@babylonjs/core/scene';
import { Vector3 } from '@babylonjs/core/Maths/math.vector';
import { HavokPlugin } from '@babylonjs/core/Physics/v2/Plugins/havokPlugin';
import type { PhysicsEngine } from '@babylonjs/core/Physics/v2/physicsEngine';
// Side effects: Scene.enablePhysics / getPhysicsEngine for Physics V2.
import '@babylonjs/core/Physics/v2/physicsEngineComponent';
import '@babylonjs/core/Physics/joinedPhysicsEngineComponent';
import { GRAVITY } from '../game/rules/materials';
import { TICK_SECONDS } from '../game/rules/tickRate';

/**
 * Havok on a scene, stepped by us at the fixed TICK_RATE (see tickRate.ts for
 * why 120 Hz). `useDeltaForWorldStep = false` makes Havok always integrate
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
  ) {
    this.plugin = new HavokPlugin(false, havok);
    scene.enablePhysics(new Vector3(0, -GRAVITY, 0), this.plugin);
    scene.physicsEnabled = false;
    this.engine = scene.getPhysicsEngine() as PhysicsEngine;
    this.engine.setTimeStep(TICK_SECONDS);
  }

  /** Exactly one fixed step. */
  step(): void {
    this.scene.onBeforePhysicsObservable.notifyObservers(this.scene);
    this.plugin.executeStep(TICK_SECONDS, this.engine.getBodies());
    this.scene.onAfterPhysicsObservable.notifyObservers(this.scene);
  }

  dispose(): void {
    this.scene.disablePhysicsEngine();
  }
}
