import { readFileSync } from 'node:fs';
import { NullEngine } from '@babylonjs/core/Engines/nullEngine';
import { StandardMaterial } from '@babylonjs/core/Materials/standardMaterial';
import { Scene } from '@babylonjs/core/scene';
import type { PhysicsEngine } from '@babylonjs/core/Physics/v2/physicsEngine';
import { describe, expect, it } from 'vitest';
import { ELEMENT_FACTORIES } from '../../../src/game/simulation/entities/buildLevel';
import { parseLevel } from '../../../src/game/levels/parseLevel';
import { levelElementSchema } from '../../../src/game/levels/levelSchema';
import { GameSimulation } from '../../../src/game/simulation/GameSimulation';
import { loadHavokNode } from '../../../src/physics/havokNode';
import { levelJson } from '../game/testLevels';
import { shippedLevelIds } from '../../../testing/shippedLevels';

describe('building the shipped levels', () => {
  for (const id of shippedLevelIds()) {
    it(`${id}: meshes under levelRoot with built-in StandardMaterials only; dispose leaves an empty scene`, async () => {
      const level = parseLevel(readFileSync(`levels/${id}.json`, 'utf8'), `levels/${id}.json`);
      const engine = new NullEngine();
      const scene = new Scene(engine);
      const sim = await GameSimulation.create({ scene, havok: await loadHavokNode(), level });
      const levelMeshes = sim.levelRoot.getChildMeshes();
      // Tree decorations build no mesh: the procedural nature (src/render/nature) draws the trees.
      const built = level.elements.filter((e) => !(e.type === 'decoration' && e.kind === 'tree'));
      expect(levelMeshes.length).toBeGreaterThan(built.length);
      for (const mesh of scene.meshes) {
        expect(mesh.material, mesh.name).toBeInstanceOf(StandardMaterial);
        expect(mesh === sim.ballMesh || levelMeshes.includes(mesh), mesh.name).toBe(true);
      }
      // The ball mesh is scaled to its material's radius and starts at the spawn.
      expect(sim.ballMesh.scaling.x).toBeCloseTo(2 * sim.snapshot().ball.radius, 12);
      expect(sim.snapshot().ball.position).toEqual(level.spawn.position);
      expect((scene.getPhysicsEngine() as PhysicsEngine).getBodies().length).toBeGreaterThan(3);
      sim.dispose();
      expect(scene.meshes).toHaveLength(0);
      expect(scene.materials).toHaveLength(0);
      expect(scene.getPhysicsEngine()).toBeFalsy();
      scene.dispose();
      engine.dispose();
    });
  }

  it('fans and bounce pads: StandardMaterials, a collider each, the fan streaks unpickable; dispose leaves an empty scene', async () => {
    const level = parseLevel(
      levelJson([
        { type: 'box', position: [0, -0.5, 0], size: [10, 1, 10] },
        { type: 'fan', position: [3, 1, 0], direction: '-x', width: 2 },
        { type: 'fan', position: [0, 0.5, 3], period: 2 },
        { type: 'bouncePad', position: [-3, 0.2, 0] },
      ]),
      'fans.json',
    );
    const engine = new NullEngine();
    const scene = new Scene(engine);
    const sim = await GameSimulation.create({ scene, havok: await loadHavokNode(), level });
    // The floor, two fan housings, the pad's frame and the ball.
    expect((scene.getPhysicsEngine() as PhysicsEngine).getBodies().length).toBe(5);
    for (const mesh of scene.meshes) expect(mesh.material, mesh.name).toBeInstanceOf(StandardMaterial);
    const air = scene.meshes.filter((m) => m.name === 'fan-air');
    expect(air.length).toBeGreaterThan(0);
    expect(air.every((m) => !m.isPickable)).toBe(true);
    sim.dispose();
    expect(scene.meshes).toHaveLength(0);
    expect(scene.materials).toHaveLength(0);
    scene.dispose();
    engine.dispose();
  });

  it('the factory has an entry for every element type in the schema, and no other', () => {
    const schemaTypes = levelElementSchema.options.map((o) => o.shape.type.value);
    expect(schemaTypes.length).toBe(18);
    expect(Object.keys(ELEMENT_FACTORIES).sort()).toEqual([...schemaTypes].sort());
  });
});
