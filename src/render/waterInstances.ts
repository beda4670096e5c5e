import { StandardMaterial } from '@babylonjs/core/Materials/standardMaterial';
import { Color3 } from '@babylonjs/core/Maths/math.color';
import { CreateIcoSphere } from '@babylonjs/core/Meshes/Builders/icoSphereBuilder';
import type { Mesh } from '@babylonjs/core/Meshes/mesh';
import '@babylonjs/core/Meshes/thinInstanceMesh';
import type { Scene } from '@babylonjs/core/scene';

/**
 * The WebGL2 fallback's water: one small sphere per particle as thin instances, moved each frame
 * from the positions the fluid worker transferred back (vec4 per particle). Built-in material only.
 */
export class WaterInstances {
  readonly mesh: Mesh;
  private readonly matrices: Float32Array;
  private readonly material: StandardMaterial;

  constructor(scene: Scene, count: number, spacing: number, name = 'water') {
    this.mesh = CreateIcoSphere(
      `${name}-instances`,
      { radius: 0.6 * spacing, subdivisions: 1, flat: false },
      scene,
    );
    this.material = new StandardMaterial(`${name}-instances`, scene);
    this.material.diffuseColor = new Color3(0.1, 0.38, 0.72);
    this.material.specularColor = new Color3(0.5, 0.6, 0.7);
    this.mesh.material = this.material;
    this.mesh.isPickable = false;
    this.mesh.alwaysSelectAsActiveMesh = true;
    this.matrices = new Float32Array(16 * count);
    for (let i = 0; i < count; i++) {
      this.matrices[16 * i] =
        this.matrices[16 * i + 5] =
        this.matrices[16 * i + 10] =
        this.matrices[16 * i + 15] =
          1;
      this.matrices[16 * i + 13] = -1e4; // out of sight until the first positions arrive
    }
    this.mesh.thinInstanceSetBuffer('matrix', this.matrices, 16, false);
  }

  /** Moves every instance to its particle (positions: vec4 per particle). */
  update(positions: Float32Array): void {
    const n = Math.min(positions.length / 4, this.matrices.length / 16);
    for (let i = 0; i < n; i++) {
      this.matrices[16 * i + 12] = positions[4 * i];
      this.matrices[16 * i + 13] = positions[4 * i + 1];
      this.matrices[16 * i + 14] = positions[4 * i + 2];
    }
    this.mesh.thinInstanceBufferUpdated('matrix');
  }

  dispose(): void {
    this.mesh.dispose();
    this.material.dispose();
  }
}
