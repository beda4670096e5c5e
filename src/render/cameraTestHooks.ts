import type { Scene } from '@babylonjs/core/scene';
import type { AbstractMesh } from '@babylonjs/core/Meshes/abstractMesh';
import { CreateBox } from '@babylonjs/core/Meshes/Builders/boxBuilder';
import { StandardMaterial } from '@babylonjs/core/Materials/standardMaterial';
import { Color3 } from '@babylonjs/core/Maths/math.color';
import { Matrix, Vector3 } from '@babylonjs/core/Maths/math.vector';

/**
 * Test hooks for the follow camera (`window.eoe.camera*`, docs/test-api.md): an opaque box put
 * between the camera and the ball, the ball drawn in flat magenta so its pixels can be counted,
 * and the ball's place on screen.
 */

/** A grey, opaque, pickable box of `size` m centred at `fraction` of the way from `from` to `to`. */
export function addOccluder(
  scene: Scene,
  from: Vector3,
  to: Vector3,
  size: number,
  fraction = 0.5,
): AbstractMesh {
  const box = CreateBox('testOccluder', { size }, scene);
  box.position.copyFrom(Vector3.Lerp(from, to, fraction));
  const material = new StandardMaterial('testOccluder', scene);
  material.diffuseColor = new Color3(0.45, 0.45, 0.45);
  box.material = material;
  box.isPickable = true;
  return box;
}

/** An unlit magenta (1, 0, 1) for the ball, so a test can find its pixels (LevelSession.highlightBall). */
export function highlightMaterial(scene: Scene): StandardMaterial {
  const material = new StandardMaterial('testBallHighlight', scene);
  material.disableLighting = true;
  material.emissiveColor = new Color3(1, 0, 1);
  material.diffuseColor = new Color3(0, 0, 0);
  material.specularColor = new Color3(0, 0, 0);
  material.fogEnabled = false;
  return material;
}

/** The ball's centre and radius on screen, in CSS pixels of the canvas (top left origin). */
export function ballOnScreen(
  scene: Scene,
  centre: Vector3,
  radius: number,
): { x: number; y: number; radius: number } {
  const engine = scene.getEngine();
  const camera = scene.activeCamera;
  const width = engine.getRenderWidth();
  const height = engine.getRenderHeight();
  const canvas = engine.getRenderingCanvas() as HTMLCanvasElement | null;
  const cssScale = canvas && canvas.clientWidth ? canvas.clientWidth / width : 1;
  if (!camera) return { x: 0, y: 0, radius: 0 };
  const transform = camera.getViewMatrix().multiply(camera.getProjectionMatrix());
  const viewport = camera.viewport.toGlobal(width, height);
  const c = Vector3.Project(centre, Matrix.IdentityReadOnly, transform, viewport);
  const up = camera.getDirection(Vector3.Up());
  const edge = Vector3.Project(centre.add(up.scale(radius)), Matrix.IdentityReadOnly, transform, viewport);
  return {
    x: c.x * cssScale,
    y: c.y * cssScale,
    radius: Math.hypot(edge.x - c.x, edge.y - c.y) * cssScale,
  };
}
