import type { Scene } from '@babylonjs/core/scene';
import type { Mesh } from '@babylonjs/core/Meshes/mesh';
import type { TransformNode } from '@babylonjs/core/Meshes/transformNode';
import type { DirectionalLight } from '@babylonjs/core/Lights/directionalLight';
import { ShadowGenerator } from '@babylonjs/core/Lights/Shadows/shadowGenerator';
import '@babylonjs/core/Lights/Shadows/shadowGeneratorSceneComponent';
import type { LevelData } from '../game/levels';

/**
 * Visual help around the simulation's meshes: the ball casts a shadow on the
 * level (the one cue that tells a player where a falling ball will land).
 * A small map and one caster keep it cheap, even on a CPU rasterizer.
 */
export function decorateLevel(
  _scene: Scene,
  _level: LevelData,
  levelRoot: TransformNode,
  ball: Mesh,
  sun: DirectionalLight,
): { shadows: ShadowGenerator } {
  const shadows = new ShadowGenerator(1024, sun);
  shadows.usePercentageCloserFiltering = true;
  shadows.addShadowCaster(ball);
  for (const mesh of levelRoot.getChildMeshes(false)) {
    // Translucent meshes (water) would only darken oddly; solid ground receives.
    if ((mesh.material?.alpha ?? 1) >= 1) mesh.receiveShadows = true;
  }
  sun.autoCalcShadowZBounds = true;
  return { shadows };
}
