import { Constants } from '@babylonjs/core/Engines/constants';
import type { Camera } from '@babylonjs/core/Cameras/camera';
import { ShaderLanguage } from '@babylonjs/core/Materials/shaderLanguage';
import { ShaderMaterial } from '@babylonjs/core/Materials/shaderMaterial';
import { RenderTargetTexture } from '@babylonjs/core/Materials/Textures/renderTargetTexture';
import { Color4 } from '@babylonjs/core/Maths/math.color';
import { Vector2 } from '@babylonjs/core/Maths/math.vector';
import { Mesh } from '@babylonjs/core/Meshes/mesh';
import { VertexData } from '@babylonjs/core/Meshes/mesh.vertexData';
import type { Scene } from '@babylonjs/core/scene';
import { cornerPositions, externalStorage } from '../waterParticles';
import { DIFFUSE_SPRITE_FRAGMENT, DIFFUSE_SPRITE_VERTEX } from './shaders/diffuseSprite';

/** A pool's spray, foam and bubbles as GpuDiffuse holds them on the GPU. */
export interface DiffuseSpriteSource {
  /** vec4 per ring slot: (x, y, z, lifetime left in s). */
  positions: GPUBuffer;
  /** vec4 per ring slot: (vx, vy, vz, kind; 0 = empty). */
  velocities: GPUBuffer;
  /** Ring slots. */
  capacity: number;
  /** Lattice spacing d (m): a sprite is 0.3·d across. */
  spacing: number;
}

/** A sprite's width in lattice spacings: foam flecks much smaller than the water's particles. */
export const DIFFUSE_SIZE_PER_SPACING = 0.3;
/** Seconds over which a particle fades before its lifetime ends. */
const FADE_SECONDS = 0.5;
/** Coverage of one sprite's centre (several overlapping read as white). */
const OPACITY = 0.6;

/**
 * The diffuse pass of WaterSurface: every pool's ring of diffuse particles as small camera-facing
 * discs, white, read straight from the GPU buffers (no read-back), drawn additively into an
 * RGBA16F target the size of the water's: r the coverage in front of the water's front surface,
 * g under it (shaders/diffuseSprite.ts). The composite whitens the frame with r over everything
 * and the water's body with g. Its meshes live on the water's own layer, out of the camera's pass.
 */
export class DiffuseSprites {
  readonly target: RenderTargetTexture;
  private readonly meshes: Mesh[] = [];
  private readonly materials: ShaderMaterial[] = [];

  constructor(
    scene: Scene,
    camera: Camera,
    sources: readonly DiffuseSpriteSource[],
    size: { width: number; height: number },
    inputs: { fluidDepth: RenderTargetTexture; sceneDepth: RenderTargetTexture; layerMask: number },
    name: string,
  ) {
    this.target = new RenderTargetTexture(`${name}-diffuse`, size, scene, {
      type: Constants.TEXTURETYPE_HALF_FLOAT,
      format: Constants.TEXTUREFORMAT_RGBA,
      generateMipMaps: false,
      generateDepthBuffer: false,
      samplingMode: Constants.TEXTURE_BILINEAR_SAMPLINGMODE,
    });
    this.target.activeCamera = camera;
    this.target.clearColor = new Color4(0, 0, 0, 0);
    this.target.renderParticles = false;
    this.target.renderSprites = false;
    for (const [i, source] of sources.entries()) {
      const mesh = new Mesh(`${name}-diffuse-${i}`, scene);
      const data = new VertexData();
      data.positions = cornerPositions(source.capacity);
      data.applyToMesh(mesh, false);
      mesh.isUnIndexed = true;
      mesh.alwaysSelectAsActiveMesh = true;
      mesh.isPickable = false;
      mesh.layerMask = inputs.layerMask;
      const material = new ShaderMaterial(
        `${name}-diffuse-${i}`,
        scene,
        { vertexSource: DIFFUSE_SPRITE_VERTEX, fragmentSource: DIFFUSE_SPRITE_FRAGMENT },
        {
          attributes: ['position'],
          uniforms: ['radius', 'fadeSeconds', 'texelSize', 'opacity'],
          uniformBuffers: ['Scene'],
          storageBuffers: ['diffusePositions', 'diffuseVelocities'],
          samplers: ['fluidDepthSampler', 'sceneDepthSampler'],
          shaderLanguage: ShaderLanguage.WGSL,
          needAlphaBlending: true,
        },
      );
      material.backFaceCulling = false;
      material.alphaMode = Constants.ALPHA_ONEONE;
      material.disableDepthWrite = true;
      material.setFloat('radius', (DIFFUSE_SIZE_PER_SPACING * source.spacing) / 2);
      material.setFloat('fadeSeconds', FADE_SECONDS);
      material.setFloat('opacity', OPACITY);
      material.setTexture('fluidDepthSampler', inputs.fluidDepth);
      material.setTexture('sceneDepthSampler', inputs.sceneDepth);
      material.setStorageBuffer('diffusePositions', externalStorage(source.positions));
      material.setStorageBuffer('diffuseVelocities', externalStorage(source.velocities));
      mesh.material = material;
      this.meshes.push(mesh);
      this.materials.push(material);
    }
    this.target.renderList = this.meshes;
    this.resize(size);
  }

  /** The GPU buffers the materials bind (tests check they are the diffuse systems' own). */
  boundBuffers(): GPUBuffer[] {
    const out: GPUBuffer[] = [];
    for (const material of this.materials) {
      const bound = (material as unknown as { _storageBuffers: Record<string, { getBuffer(): unknown }> })
        ._storageBuffers;
      for (const name of ['diffusePositions', 'diffuseVelocities'])
        out.push((bound[name].getBuffer() as { underlyingResource: GPUBuffer }).underlyingResource);
    }
    return out;
  }

  resize(size: { width: number; height: number }): void {
    this.target.resize(size);
    const texel = new Vector2(1 / size.width, 1 / size.height);
    for (const material of this.materials) material.setVector2('texelSize', texel);
  }

  dispose(): void {
    for (const mesh of this.meshes) mesh.dispose();
    for (const material of this.materials) material.dispose();
    this.target.dispose();
  }
}
