import type { AbstractEngine } from '@babylonjs/core/Engines/abstractEngine';
import { Scene } from '@babylonjs/core/scene';
import { ArcRotateCamera } from '@babylonjs/core/Cameras/arcRotateCamera';
import { HemisphericLight } from '@babylonjs/core/Lights/hemisphericLight';
import { DirectionalLight } from '@babylonjs/core/Lights/directionalLight';
import { Vector3 } from '@babylonjs/core/Maths/math.vector';
import { Color3, Color4 } from '@babylonjs/core/Maths/math.color';
import { CreateBox } from '@babylonjs/core/Meshes/Builders/boxBuilder';
import { CreateSphere } from '@babylonjs/core/Meshes/Builders/sphereBuilder';
import { CreateCylinder } from '@babylonjs/core/Meshes/Builders/cylinderBuilder';
import { StandardMaterial } from '@babylonjs/core/Materials/standardMaterial';
import { BALL_MATERIALS, BALL_MATERIAL_NAMES } from '../game/rules';

function look(scene: Scene, name: string, color: Color3, alpha = 1): StandardMaterial {
  const material = new StandardMaterial(name, scene);
  material.diffuseColor = color;
  material.specularColor = new Color3(0.1, 0.1, 0.1);
  material.alpha = alpha;
  return material;
}

/**
 * Behind the title and the menus: a floating stone walkway over water, the
 * four ball materials resting on it, and a camera slowly circling. No physics.
 */
export function createTitleBackdrop(engine: AbstractEngine): Scene {
  const scene = new Scene(engine);
  scene.clearColor = new Color4(0.55, 0.72, 0.9, 1);
  const camera = new ArcRotateCamera(
    'titleCamera',
    -Math.PI / 2.4,
    Math.PI / 2.8,
    10,
    new Vector3(-2.2, -0.3, 0),
    scene,
  );
  new HemisphericLight('sky', new Vector3(0, 1, 0), scene).intensity = 0.6;
  const sun = new DirectionalLight('sun', new Vector3(-0.5, -1, -0.3), scene);
  sun.intensity = 0.8;

  const stone = look(scene, 'stone', new Color3(0.58, 0.6, 0.56));
  const platform = CreateBox('platform', { width: 8, depth: 3, height: 0.4 }, scene);
  platform.position.y = -0.7;
  platform.material = stone;
  for (const x of [-3.5, 3.5]) {
    const pillar = CreateCylinder('pillar', { diameter: 0.5, height: 1.6 }, scene);
    pillar.position.set(x, 0.1, 1.2);
    pillar.material = stone;
  }

  BALL_MATERIAL_NAMES.forEach((name, i) => {
    const ball = CreateSphere(`ball-${name}`, { diameter: 1, segments: 24 }, scene);
    ball.position.set(-2.4 + i * 1.6, 0, 0);
    ball.material = look(scene, name, new Color3(...BALL_MATERIALS[name].look.color));
  });

  const water = CreateBox('water', { width: 30, depth: 30, height: 0.2 }, scene);
  water.position.y = -1.6;
  water.material = look(scene, 'water', new Color3(0.15, 0.4, 0.8), 0.7);

  scene.onBeforeRenderObservable.add(() => {
    camera.alpha += Math.min(engine.getDeltaTime(), 100) * 0.00006;
  });
  return scene;
}
