import type { Scene } from '@babylonjs/core/scene';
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
 * Placeholder water surfaces where no fluid runs (the analytic fallback). Sun shadows are the
 * environment's (Environment.dress), switched by the shadows setting.
 */
export function decorateLevel(
  scene: Scene,
  level: LevelData,
  /** The pools run SPH and draw their own water: no placeholder surfaces. */
  fluidWater = false,
): void {
  if (!fluidWater) addWaterSurfaces(scene, level);
}
