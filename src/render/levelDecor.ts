import type { Scene } from '@babylonjs/core/scene';
import type { Mesh } from '@babylonjs/core/Meshes/mesh';
import type { TransformNode } from '@babylonjs/core/Meshes/transformNode';
import type { DirectionalLight } from '@babylonjs/core/Lights/directionalLight';
import { ShadowGenerator } from '@babylonjs/core/Lights/Shadows/shadowGenerator';
import '@babylonjs/core/Lights/Shadows/shadowGeneratorSceneComponent';
import { CreateGround } from '@babylonjs/core/Meshes/Builders/groundBuilder';
import { StandardMaterial } from '@babylonjs/core/Materials/standardMaterial';
import { Color3 } from '@babylonjs/core/Maths/math.color';
import type { LevelData } from '../game/levels';

/**
 * A flat sheen on top of each placeholder water box (the analytic fallback), so the surface reads
 * as a surface and not only as tinted glass (built-in material, no shader).
 */
function addWaterSurfaces(scene: Scene, level: LevelData): void {
  const sheen = new StandardMaterial('waterSurface', scene);
  sheen.diffuseColor = new Color3(0.45, 0.7, 0.95);
  sheen.specularColor = new Color3(0.9, 0.95, 1);
  sheen.specularPower = 96;
  sheen.alpha = 0.35;
  sheen.backFaceCulling = false;
  for (const element of level.elements) {
    if (element.type !== 'water') continue;
    const [x, y, z] = element.position;
    const surface = CreateGround('waterSurface', { width: element.size[0], height: element.size[2] }, scene);
    surface.position.set(x, y + element.size[1] / 2 + 0.01, z);
    surface.material = sheen;
    surface.isPickable = false;
  }
}

/**
 * Visual help around the simulation's meshes: water surfaces, and the ball
 * casting a shadow on the level (the one cue that tells a player where a falling ball will land).
 * A small map and one caster keep it cheap, even on a CPU rasterizer.
 */
export function decorateLevel(
  scene: Scene,
  level: LevelData,
  levelRoot: TransformNode,
  ball: Mesh,
  sun: DirectionalLight,
  /** The pools run SPH and draw their own water: no placeholder surfaces. */
  fluidWater = false,
): { shadows: ShadowGenerator } {
  const shadows = new ShadowGenerator(1024, sun);
  shadows.usePercentageCloserFiltering = true;
  shadows.addShadowCaster(ball);
  for (const mesh of levelRoot.getChildMeshes(false)) {
    // Translucent meshes (water) would only darken oddly; solid ground receives.
    if ((mesh.material?.alpha ?? 1) >= 1) mesh.receiveShadows = true;
  }
  sun.autoCalcShadowZBounds = true;
  if (!fluidWater) addWaterSurfaces(scene, level);
  return { shadows };
}
