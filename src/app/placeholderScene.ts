import type { AbstractEngine } from '@babylonjs/core/Engines/abstractEngine';
import { Scene } from '@babylonjs/core/scene';
import { ArcRotateCamera } from '@babylonjs/core/Cameras/arcRotateCamera';
import { HemisphericLight } from '@babylonjs/core/Lights/hemisphericLight';
import { DirectionalLight } from '@babylonjs/core/Lights/directionalLight';
import { Vector3 } from '@babylonjs/core/Maths/math.vector';
import { Color3, Color4 } from '@babylonjs/core/Maths/math.color';
import { CreateBox } from '@babylonjs/core/Meshes/Builders/boxBuilder';
import { CreateSphere } from '@babylonjs/core/Meshes/Builders/sphereBuilder';
import { StandardMaterial } from '@babylonjs/core/Materials/standardMaterial';

/** A floating platform with a wooden ball: stands in until the game scene exists. */
export function createPlaceholderScene(engine: AbstractEngine, canvas: HTMLCanvasElement): Scene {
  const scene = new Scene(engine);
  scene.clearColor = new Color4(0.55, 0.72, 0.9, 1);
  const camera = new ArcRotateCamera('camera', -Math.PI / 3, Math.PI / 3, 9, Vector3.Zero(), scene);
  camera.attachControl(canvas, true);
  new HemisphericLight('sky', new Vector3(0, 1, 0), scene).intensity = 0.6;
  const sun = new DirectionalLight('sun', new Vector3(-0.5, -1, -0.3), scene);
  sun.intensity = 0.8;

  const platform = CreateBox('platform', { width: 6, depth: 3, height: 0.4 }, scene);
  platform.position.y = -0.7;
  const stone = new StandardMaterial('stone', scene);
  stone.diffuseColor = new Color3(0.52, 0.55, 0.5);
  platform.material = stone;

  const ball = CreateSphere('ball', { diameter: 1, segments: 24 }, scene);
  const wood = new StandardMaterial('wood', scene);
  wood.diffuseColor = new Color3(0.62, 0.42, 0.22);
  ball.material = wood;

  const water = CreateBox('water', { width: 3, depth: 3, height: 0.3 }, scene);
  water.position.set(4.5, -0.75, 0);
  const waterMat = new StandardMaterial('water', scene);
  waterMat.diffuseColor = new Color3(0.15, 0.4, 0.8);
  waterMat.alpha = 0.6;
  water.material = waterMat;

  scene.onBeforeRenderObservable.add(() => {
    ball.rotation.z -= engine.getDeltaTime() * 0.001;
  });
  return scene;
}
