import type { StorageBuffer } from '@babylonjs/core/Buffers/storageBuffer';
import type { WebGPUEngine } from '@babylonjs/core/Engines/webgpuEngine';
import { ShaderLanguage } from '@babylonjs/core/Materials/shaderLanguage';
import { ShaderMaterial } from '@babylonjs/core/Materials/shaderMaterial';
import { Mesh } from '@babylonjs/core/Meshes/mesh';
import { VertexData } from '@babylonjs/core/Meshes/mesh.vertexData';
import { WebGPUDataBuffer } from '@babylonjs/core/Meshes/WebGPU/webgpuDataBuffer';
import type { Scene } from '@babylonjs/core/scene';
import {
  PARTICLE_SPRITE_VARYINGS,
  PARTICLE_SPRITE_VERTEX,
  SPRITE_DISC_FRAGMENT_START,
} from './waterSurface/shaders/particleSprite';

/**
 * The pools' water drawn straight from the solver's GPU buffers: one camera-facing disc per
 * particle, its centre pulled from `positions` (vec4 per particle) by the vertex shader, its
 * colour from the speed in `velocities` (deep blue at rest, towards white foam where it moves
 * fast). Nothing is read back or copied through JavaScript per frame. Vertex pulling was 5–10×
 * faster than instancing on SwiftShader. The fallback of the water surface (waterSurface/), whose
 * sprite vertex stage it shares (same discs, same foam factor), with streaks off.
 */
/** Lit discs: shaded by vCorner, which stays on the screen's axes while a sprite is not drawn out. */
const FRAGMENT = /* wgsl */ `
${PARTICLE_SPRITE_VARYINGS}

@fragment
fn main(input : FragmentInputs) -> FragmentOutputs {
${SPRITE_DISC_FRAGMENT_START}
  // A sphere's normal across the disc, lit from above and behind the viewer.
  let normal = vec3f(fragmentInputs.vCorner, sqrt(1.0 - r2));
  let light = 0.45 + 0.55 * max(dot(normal, normalize(vec3f(0.25, 0.6, 0.75))), 0.0);
  let deep = vec3f(0.06, 0.32, 0.62);
  let foam = vec3f(0.85, 0.93, 1.0);
  fragmentOutputs.color = vec4f(mix(deep, foam, fragmentInputs.vFoam * fragmentInputs.vFoam) * light, 1.0);
}
`;

/** Quad corners of two triangles, (x, y) in [−1, 1]², repeated for every particle. */
export function cornerPositions(count: number): Float32Array {
  const quad = [-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1];
  const out = new Float32Array(count * 18);
  for (let i = 0; i < count; i++)
    for (let v = 0; v < 6; v++) {
      out[18 * i + 3 * v] = quad[2 * v];
      out[18 * i + 3 * v + 1] = quad[2 * v + 1];
    }
  return out;
}

/** A buffer of ours, in the shape ShaderMaterial.setStorageBuffer reads (it calls getBuffer()). */
export function externalStorage(buffer: GPUBuffer): StorageBuffer {
  const wrapped = new WebGPUDataBuffer(buffer, buffer.size);
  return { getBuffer: () => wrapped } as unknown as StorageBuffer;
}

export interface WaterParticlesSource {
  positions: GPUBuffer;
  velocities: GPUBuffer;
  count: number;
  /** Lattice spacing (m): each disc is drawn with this diameter. */
  spacing: number;
}

export class WaterParticles {
  readonly mesh: Mesh;
  private readonly material: ShaderMaterial;

  constructor(scene: Scene, source: WaterParticlesSource, name = 'water') {
    const engine = scene.getEngine() as WebGPUEngine;
    if (!engine.isWebGPU) throw new Error('WaterParticles needs the WebGPU engine');
    this.mesh = new Mesh(`${name}-particles`, scene);
    const data = new VertexData();
    data.positions = cornerPositions(source.count);
    data.applyToMesh(this.mesh, false);
    // Six vertices per particle and no index buffer: drawn as a plain triangle list.
    this.mesh.isUnIndexed = true;
    // The discs move on the GPU: the mesh's CPU bounds mean nothing, so never cull it.
    this.mesh.alwaysSelectAsActiveMesh = true;
    this.mesh.isPickable = false;
    this.material = new ShaderMaterial(
      `${name}-particles`,
      scene,
      { vertexSource: PARTICLE_SPRITE_VERTEX, fragmentSource: FRAGMENT },
      {
        attributes: ['position'],
        uniforms: ['radius', 'foamSpeed', 'streakSeconds', 'maxStretch'],
        uniformBuffers: ['Scene'],
        storageBuffers: ['particles', 'particleVelocities'],
        shaderLanguage: ShaderLanguage.WGSL,
      },
    );
    this.material.backFaceCulling = false;
    this.material.setFloat('radius', source.spacing * 0.6);
    this.material.setFloat('foamSpeed', 3);
    // Round discs, never drawn out along their motion.
    this.material.setFloat('streakSeconds', 0);
    this.material.setFloat('maxStretch', 1);
    this.material.setStorageBuffer('particles', externalStorage(source.positions));
    this.material.setStorageBuffer('particleVelocities', externalStorage(source.velocities));
    this.mesh.material = this.material;
  }

  /** The GPU buffers the material binds (tests check they are the solver's own). */
  boundBuffers(): GPUBuffer[] {
    const bound = (this.material as unknown as { _storageBuffers: Record<string, { getBuffer(): unknown }> })
      ._storageBuffers;
    return ['particles', 'particleVelocities'].map(
      (name) => (bound[name].getBuffer() as { underlyingResource: GPUBuffer }).underlyingResource,
    );
  }

  dispose(): void {
    this.mesh.dispose();
    this.material.dispose();
  }
}
