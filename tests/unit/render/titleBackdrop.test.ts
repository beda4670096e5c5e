import { NullEngine } from '@babylonjs/core/Engines/nullEngine';
import { StandardMaterial } from '@babylonjs/core/Materials/standardMaterial';
import { describe, expect, it } from 'vitest';
import { createTitleBackdrop } from '../../../src/render/titleBackdrop';
import { BALL_MATERIAL_NAMES } from '../../../src/game/levels/ballMaterialNames';

/** The title's backdrop is dressed like a level: the game's sky and light, ball looks, trees around. */
describe('the title backdrop', () => {
  it('has the sky dome and sun of its hour, each ball in its own textured look, a textured walkway and trees', () => {
    const scene = createTitleBackdrop(new NullEngine(), { quality: 'low' });
    try {
      expect(scene.lights.map((l) => l.name)).toEqual(expect.arrayContaining(['sun', 'skyLight']));
      expect(scene.fogMode).not.toBe(0);
      for (const name of BALL_MATERIAL_NAMES) {
        const material = scene.getMeshByName(`titleBall-${name}`)?.material as StandardMaterial;
        expect(material?.name, name).toBe(`ball-${name}`);
        expect(material.diffuseTexture, name).not.toBeNull();
      }
      const walkway = scene.getMeshByName('titleWalkway')?.material as StandardMaterial;
      expect(walkway.diffuseTexture).not.toBeNull();
      const trees = scene.meshes.filter((m) => m.name.startsWith('nature.') && m.name !== 'nature.ground');
      expect(trees.length).toBeGreaterThanOrEqual(3);
    } finally {
      scene.dispose();
    }
  });
});
