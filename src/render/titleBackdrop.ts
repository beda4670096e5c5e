import type { AbstractEngine } from '@babylonjs/core/Engines/abstractEngine';
import { Scene } from '@babylonjs/core/scene';
import { ArcRotateCamera } from '@babylonjs/core/Cameras/arcRotateCamera';
import { TransformNode } from '@babylonjs/core/Meshes/transformNode';
import { Vector3 } from '@babylonjs/core/Maths/math.vector';
import { Color3 } from '@babylonjs/core/Maths/math.color';
import { CreateBox } from '@babylonjs/core/Meshes/Builders/boxBuilder';
import { CreateSphere } from '@babylonjs/core/Meshes/Builders/sphereBuilder';
import { CreateCylinder } from '@babylonjs/core/Meshes/Builders/cylinderBuilder';
import { StandardMaterial } from '@babylonjs/core/Materials/standardMaterial';
import { parseLevel } from '../game/levels/parseLevel';
import { LookCache, SURFACE_COLORS } from './materials/lookCache';
import { BallLook } from './ballLook';
import { createEnvironment } from './environment';
import { NatureLayer } from './nature/natureLayer';
import type { Quality } from '../core/quality';
import { BALL_MATERIAL_NAMES } from '../game/levels/ballMaterialNames';

/** The title is the day's first light: before level 1's morning. */
export const TITLE_HOUR = 6.5;

/** The walkway as a level, so that the nature layer places its trees and islands around it. */
const TITLE_COURSE = parseLevel(
  {
    schemaVersion: 2,
    id: 'title',
    name: 'Title',
    timeOfDay: TITLE_HOUR,
    spawn: { position: [-2.4, 0, 0] },
    goal: { position: [2.4, 0, 0], size: [1, 1, 1] },
    killHeight: -10,
    medals: { gold: 1, silver: 2, bronze: 3 },
    elements: [
      { type: 'box', position: [0, -0.7, 0], size: [8, 0.4, 3], surface: 'stone' },
      { type: 'box', position: [5.5, -0.75, 0], size: [3, 0.3, 1.6], surface: 'wood' },
    ],
  },
  'title',
);

/**
 * Behind the title and the menus: a floating stone walkway over still water at dawn, the four
 * ball materials resting on it in their own looks, trees and islands around, under the game's sky
 * and light (the same Environment and NatureLayer as the levels), and a camera slowly circling.
 * No physics. `quality` low skips the shadows, the post-process and the sky's cube map.
 */
export function createTitleBackdrop(
  engine: AbstractEngine,
  options: { quality?: Quality; reducedMotion?: boolean } = {},
): Scene {
  const quality = options.quality ?? 'medium';
  const scene = new Scene(engine);
  const environment = createEnvironment(scene, TITLE_HOUR, {
    quality,
    shadows: quality !== 'low',
    postProcess: quality !== 'low',
    reducedMotion: options.reducedMotion ?? false,
  });
  const camera = new ArcRotateCamera(
    'titleCamera',
    -Math.PI / 2.4,
    // Low over the walkway, so the dawn sky shows above the trees.
    Math.PI / 2.25,
    11,
    new Vector3(-2.2, 0.6, 0),
    scene,
  );
  scene.activeCamera = camera;

  const course = new TransformNode('titleCourse', scene);
  // The levels' course materials (the colours CourseMaterials textures), disposed with the scene.
  const looks = new LookCache(scene);
  const stone = looks.get(SURFACE_COLORS.stone);
  for (const element of TITLE_COURSE.elements) {
    if (element.type !== 'box') continue;
    const [width, height, depth] = element.size;
    const box = CreateBox('titleWalkway', { width, height, depth }, scene);
    box.position.set(...element.position);
    box.material = looks.get(SURFACE_COLORS[element.surface]);
    box.parent = course;
  }
  for (const x of [-3.5, 3.5]) {
    const pillar = CreateCylinder('titlePillar', { diameter: 0.5, height: 1.6 }, scene);
    pillar.position.set(x, 0.1, 1.2);
    pillar.material = stone;
    pillar.parent = course;
  }

  const balls = BALL_MATERIAL_NAMES.map((name, i) => {
    const ball = CreateSphere(`titleBall-${name}`, { diameter: 1, segments: 24 }, scene);
    ball.position.set(-2.4 + i * 1.6, 0, 0);
    ball.rotation.y = i * 1.3; // each shows a different side of its grain
    new BallLook(scene, ball, name, { reducedMotion: true, textureSize: quality === 'low' ? 128 : 256 });
    return ball;
  });

  const water = CreateBox('titleWater', { width: 60, depth: 60, height: 0.2 }, scene);
  water.position.y = -1.6;
  const waterLook = new StandardMaterial('titleWater', scene);
  waterLook.diffuseColor = new Color3(0.1, 0.3, 0.45);
  waterLook.specularColor = new Color3(0.6, 0.6, 0.6);
  waterLook.specularPower = 96;
  waterLook.alpha = 0.8;
  if (environment.skyProbe) {
    waterLook.reflectionTexture = environment.skyProbe.texture;
    waterLook.reflectionTexture.level = 0.6;
  }
  water.material = waterLook;

  environment.dress({ camera, levelRoot: course, ball: balls[0] });
  new NatureLayer(scene, TITLE_COURSE, { trees: quality === 'low' ? 'few' : 'full' }); // disposed with the scene

  if (!options.reducedMotion)
    scene.onBeforeRenderObservable.add(() => {
      camera.alpha += Math.min(engine.getDeltaTime(), 100) * 0.00006;
    });
  return scene;
}
