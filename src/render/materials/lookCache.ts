import type { Scene } from '@babylonjs/core/scene';
import { StandardMaterial } from '@babylonjs/core/Materials/standardMaterial';
import { Color3 } from '@babylonjs/core/Maths/math.color';

export type Rgb = [number, number, number];

/** Colours of the solid surfaces a level can use. */
export const SURFACE_COLORS: Record<'stone' | 'wood' | 'grass' | 'metal', Rgb> = {
  stone: [0.58, 0.6, 0.56],
  wood: [0.55, 0.38, 0.2],
  grass: [0.36, 0.56, 0.28],
  metal: [0.7, 0.72, 0.76],
};

/** Built-in StandardMaterials shared by colour and alpha (no custom shaders anywhere). */
export class LookCache {
  private readonly cache = new Map<string, StandardMaterial>();

  constructor(private readonly scene: Scene) {}

  get(color: Rgb, alpha = 1, specular = 0.1, emissive = 0): StandardMaterial {
    const key = `${color.join(',')}|${alpha}|${specular}|${emissive}`;
    let material = this.cache.get(key);
    if (!material) {
      material = new StandardMaterial(`look-${this.cache.size}`, this.scene);
      material.diffuseColor = new Color3(...color);
      material.specularColor = new Color3(specular, specular, specular);
      material.emissiveColor = new Color3(color[0] * emissive, color[1] * emissive, color[2] * emissive);
      material.alpha = alpha;
      this.cache.set(key, material);
    }
    return material;
  }

  dispose(): void {
    for (const material of this.cache.values()) material.dispose();
    this.cache.clear();
  }
}
