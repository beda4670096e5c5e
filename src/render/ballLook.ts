import type { Scene } from '@babylonjs/core/scene';
import type { Mesh } from '@babylonjs/core/Meshes/mesh';
import { CreateSphere } from '@babylonjs/core/Meshes/Builders/sphereBuilder';
import { StandardMaterial } from '@babylonjs/core/Materials/standardMaterial';
import { Color3 } from '@babylonjs/core/Maths/math.color';
import { BALL_MATERIALS, type BallMaterialName } from '../game/rules';

const BURST_SECONDS = 0.6;

/**
 * What the player sees of the ball beyond its mesh: a glowing shell that
 * bursts outward when the material changes (so a switch is seen, not only
 * heard), and the fade of a dissolving paper ball. Purely visual: nothing
 * here touches physics, so replays are unaffected.
 */
export class BallLook {
  private readonly shell: Mesh;
  private readonly shellMaterial: StandardMaterial;
  /** performance.now() when the last burst began: wall time, so it also fades in test mode. */
  private burstStart = -Infinity;

  constructor(
    scene: Scene,
    private readonly ball: Mesh,
    material: BallMaterialName,
  ) {
    this.shellMaterial = new StandardMaterial('ballBurst', scene);
    this.shellMaterial.disableLighting = true;
    this.shellMaterial.alpha = 0;
    this.shell = CreateSphere('ballBurst', { diameter: 1, segments: 16 }, scene);
    this.shell.material = this.shellMaterial;
    this.shell.isPickable = false;
    this.shell.isVisible = false;
    this.setMaterial(material, false);
  }

  setMaterial(material: BallMaterialName, animate: boolean): void {
    const [r, g, b] = BALL_MATERIALS[material].look.color;
    this.shellMaterial.emissiveColor = new Color3(
      Math.min(1, r + 0.3),
      Math.min(1, g + 0.3),
      Math.min(1, b + 0.3),
    );
    if (animate) this.burstStart = performance.now();
  }

  /** `opacity` is the simulation's (1, or fading while paper dissolves). */
  update(opacity: number): void {
    this.ball.visibility = opacity;
    const t = (performance.now() - this.burstStart) / 1000 / BURST_SECONDS; // 0 → 1 over the burst
    this.shell.isVisible = t >= 0 && t < 1;
    if (!this.shell.isVisible) return;
    const radius = this.ball.getBoundingInfo().boundingSphere.radius || 0.5;
    this.shell.position.copyFrom(this.ball.getAbsolutePosition());
    this.shell.scaling.setAll(radius * 2 * (1 + 1.5 * t));
    this.shellMaterial.alpha = 0.6 * (1 - t);
  }

  dispose(): void {
    this.shell.dispose();
    this.shellMaterial.dispose();
  }
}
