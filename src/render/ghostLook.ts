import { StandardMaterial } from '@babylonjs/core/Materials/standardMaterial';
import { Color3 } from '@babylonjs/core/Maths/math.color';
import { CreateSphere } from '@babylonjs/core/Meshes/Builders/sphereBuilder';
import type { Mesh } from '@babylonjs/core/Meshes/mesh';
import type { Scene } from '@babylonjs/core/scene';
import { ghostPosition, type GhostTrack } from '../game/replay/ghost';

/** The best run's ball, translucent and pale, where it was at the same level time. */
export class GhostLook {
  readonly mesh: Mesh;
  private readonly material: StandardMaterial;

  constructor(
    scene: Scene,
    private readonly track: GhostTrack,
    radius: number,
  ) {
    this.mesh = CreateSphere('ghost', { diameter: 2 * radius, segments: 16 }, scene);
    this.material = new StandardMaterial('ghost', scene);
    this.material.diffuseColor = new Color3(0.85, 0.92, 1);
    this.material.emissiveColor = new Color3(0.25, 0.3, 0.4);
    this.material.alpha = 0.35;
    this.mesh.material = this.material;
    this.mesh.isPickable = false;
    this.mesh.setEnabled(false);
  }

  /** Puts the ghost where the best run was at level tick `tick` (hidden before and after it). */
  update(tick: number): [number, number, number] | null {
    const p = ghostPosition(this.track, tick);
    this.mesh.setEnabled(p !== null);
    if (p) this.mesh.position.set(p[0], p[1], p[2]);
    return p;
  }

  dispose(): void {
    this.mesh.dispose();
    this.material.dispose();
  }
}
