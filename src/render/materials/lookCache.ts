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

/**
 * What a material is made of, beyond the level's four surfaces: the procedural look
 * CourseMaterials gives it (render/materials/textures.ts and elementTextures.ts).
 */
export type LookSurface =
  'stone' | 'wood' | 'grass' | 'metal' | 'crate' | 'gate' | 'plate' | 'grille' | 'pad';

/**
 * Built-in StandardMaterials shared by colour and alpha (no custom shaders anywhere). A material
 * asked for with a `surface` carries it in its metadata, and CourseMaterials textures it as that
 * surface with the colour as its tint; one without is matched by its colour (the level's surfaces).
 */
export class LookCache {
  private readonly cache = new Map<string, StandardMaterial>();

  constructor(private readonly scene: Scene) {}

  get(color: Rgb, alpha = 1, specular = 0.1, emissive = 0, surface?: LookSurface): StandardMaterial {
    const key = `${color.join(',')}|${alpha}|${specular}|${emissive}|${surface ?? ''}`;
    let material = this.cache.get(key);
    if (!material) {
      material = new StandardMaterial(`look-${this.cache.size}`, this.scene);
      material.diffuseColor = new Color3(...color);
      material.specularColor = new Color3(specular, specular, specular);
      material.emissiveColor = new Color3(color[0] * emissive, color[1] * emissive, color[2] * emissive);
      material.alpha = alpha;
      if (surface) material.metadata = { surface };
      this.cache.set(key, material);
    }
    return material;
  }

  dispose(): void {
    for (const material of this.cache.values()) material.dispose();
    this.cache.clear();
  }
}
