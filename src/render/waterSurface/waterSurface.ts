import { Constants } from '@babylonjs/core/Engines/constants';
import type { AbstractEngine } from '@babylonjs/core/Engines/abstractEngine';
import type { WebGPUEngine } from '@babylonjs/core/Engines/webgpuEngine';
import { ShaderStore } from '@babylonjs/core/Engines/shaderStore';
import type { Camera } from '@babylonjs/core/Cameras/camera';
import { DirectionalLight } from '@babylonjs/core/Lights/directionalLight';
import type { Effect } from '@babylonjs/core/Materials/effect';
import { EffectRenderer, EffectWrapper } from '@babylonjs/core/Materials/effectRenderer';
import { ShaderLanguage } from '@babylonjs/core/Materials/shaderLanguage';
import { ShaderMaterial } from '@babylonjs/core/Materials/shaderMaterial';
import { RenderTargetTexture } from '@babylonjs/core/Materials/Textures/renderTargetTexture';
import { Color3, Color4 } from '@babylonjs/core/Maths/math.color';
import { Matrix, Vector3 } from '@babylonjs/core/Maths/math.vector';
import { Mesh } from '@babylonjs/core/Meshes/mesh';
import { VertexData } from '@babylonjs/core/Meshes/mesh.vertexData';
import { PostProcess } from '@babylonjs/core/PostProcesses/postProcess';
import { DepthRenderer } from '@babylonjs/core/Rendering/depthRenderer';
import type { Scene } from '@babylonjs/core/scene';
import type { BaseTexture } from '@babylonjs/core/Materials/Textures/baseTexture';
import type { Observer } from '@babylonjs/core/Misc/observable';
import '@babylonjs/core/ShadersWGSL/postprocess.vertex';
import { cornerPositions, externalStorage, type WaterParticlesSource } from '../waterParticles';
import { PARTICLE_SPRITE_VERTEX } from './shaders/particleSprite';
import { PARTICLE_DEPTH_FRAGMENT } from './shaders/particleDepth';
import { PARTICLE_THICKNESS_FRAGMENT } from './shaders/particleThickness';
import { DEPTH_SMOOTH_FRAGMENT } from './shaders/depthSmooth';
import { COMPOSITE_FRAGMENT } from './shaders/composite';
import { DiffuseSprites, type DiffuseSpriteSource } from './diffuseSprites';

/** The meshes of the sprite passes live on this layer only: the camera's own pass never draws them. */
export const WATER_SURFACE_LAYER = 0x10000000;

/** The thickness sprites' radius, in particle radii (their Gaussian's σ is 0.6 d). */
const THICKNESS_SPREAD = 1.8;
const SMOOTH_SHADER = 'waterSurfaceDepthSmooth';
const COMPOSITE_SHADER = 'waterSurfaceComposite';
ShaderStore.ShadersStoreWGSL[`${SMOOTH_SHADER}PixelShader`] = DEPTH_SMOOTH_FRAGMENT;
ShaderStore.ShadersStoreWGSL[`${COMPOSITE_SHADER}PixelShader`] = COMPOSITE_FRAGMENT;

export interface WaterSurfaceOptions {
  /** Sphere radius of a particle in the depth pass, in lattice spacings (default 1). */
  radiusScale?: number;
  /**
   * Speed (m/s) at which a fluid particle counts as foam (default 6: whitening starts at a fifth of
   * it, full from 0.8 of it). Spray, foam and bubbles are their own particles (DiffuseSprites); this
   * is the aerated white of a jet's fast core, which was 3 m/s when it stood in for all of them. At 12
   * m/s (tried) a pool geyser's jet drew as clear water, barely seen against the sky.
   */
  foamSpeed?: number;
  /** A sprite is drawn out along its screen velocity by the way it moves in this time (s, default 1/60). */
  streakSeconds?: number;
  /** Longest streak, in sprite radii (default 3). */
  maxStretch?: number;
  /** The targets' size as a share of the render size (default 1). */
  resolution?: number;
  /** Smoothing iterations of the depth (x then y, default 2). */
  smoothIterations?: number;
  /** Most pixels the smoothing kernel reaches either side (default 16). */
  maxSmoothRadius?: number;
  /** The sun for the highlight; default the scene's first directional light. */
  sun?: DirectionalLight;
  /** Sky at the zenith and at the horizon, reflected by the surface (default from the clear colour). */
  skyZenith?: Color3;
  skyHorizon?: Color3;
  /** Colour the water scatters back, and its absorption per metre (r, g, b). */
  waterColour?: Color3;
  absorption?: Color3;
}

/** A pool as the surface draws it: its particles, and its spray, foam and bubbles where it has them. */
export interface WaterSurfaceSource extends WaterParticlesSource {
  diffuse?: DiffuseSpriteSource | null;
}

interface SpritePass {
  target: RenderTargetTexture;
  meshes: Mesh[];
  materials: ShaderMaterial[];
}

/**
 * Screen-space fluid rendering (van der Laan, Green and Sainz 2009) of every GPU pool, fed straight
 * from the solvers' `positions` and `velocities` buffers (bound as storage buffers; nothing is
 * read back or copied through JavaScript). Passes, each in WGSL (shaders/):
 * 1. particleDepth: spheres' eye depth (and foam) into RG32F, nearest wins;
 * 2. particleThickness: additive chords into RGBA16F (thickness and foam along the ray);
 * 3. depthSmooth: a separable bilateral filter of the depth, x and y, `smoothIterations` times;
 * 4.–5. composite: a camera post-process: normals from the smoothed depth, refraction with
 *    absorption, Fresnel sky reflection, sun specular, foam, over the frame where the water lies in
 *    front of the opaque scene (its camera-space depth from a DepthRenderer of our own).
 * One instance serves every pool of the scene (one set of passes, one mesh per pool per pass).
 * Its sprite meshes hold only quad corners (the positions come from the solver): shadow generators
 * and other depth passes must leave out meshes on WATER_SURFACE_LAYER.
 */
export class WaterSurface {
  private readonly engine: WebGPUEngine;
  private readonly camera: Camera;
  private readonly depth: SpritePass;
  private readonly thickness: SpritePass;
  private readonly smoothed: [RenderTargetTexture, RenderTargetTexture];
  private readonly smoother: EffectWrapper;
  private readonly effects: EffectRenderer;
  private readonly sceneDepth: DepthRenderer;
  private readonly composite: PostProcess;
  /** The pools' diffuse particles (null when none has them). */
  private readonly diffuse: DiffuseSprites | null = null;
  private readonly resizeObserver: Observer<AbstractEngine>;
  private readonly smoothObserver: Observer<RenderTargetTexture>;
  private readonly environmentObserver: Observer<Scene>;
  /** Whether the composite reflects the scene's environment cube (else the sky gradient). */
  private environment: BaseTexture | null = null;
  private readonly options: Required<Omit<WaterSurfaceOptions, 'sun' | 'skyZenith' | 'skyHorizon'>> &
    WaterSurfaceOptions;
  private readonly radius: number;
  private smoothedResult: RenderTargetTexture;
  private readonly inverseView = new Matrix();

  constructor(
    private readonly scene: Scene,
    readonly sources: readonly WaterSurfaceSource[],
    options: WaterSurfaceOptions = {},
    name = 'water',
  ) {
    this.engine = scene.getEngine() as WebGPUEngine;
    if (!this.engine.isWebGPU) throw new Error('WaterSurface needs the WebGPU engine');
    const camera = scene.activeCamera;
    if (!camera) throw new Error('WaterSurface needs the scene’s camera');
    this.camera = camera;
    this.options = {
      radiusScale: 1,
      foamSpeed: 6,
      streakSeconds: 1 / 60,
      maxStretch: 3,
      resolution: 1,
      smoothIterations: 2,
      maxSmoothRadius: 16,
      waterColour: new Color3(0.03, 0.18, 0.42),
      absorption: new Color3(2, 0.9, 0.35),
      ...options,
    };
    // The finest water sets the smoothing's reach; coarser sources (the jets) are drawn with their own radius.
    const spacing = Math.min(...sources.map((s) => s.spacing));
    this.radius = spacing * this.options.radiusScale;
    const size = this.targetSize();

    this.depth = this.spritePass(`${name}-surfaceDepth`, PARTICLE_DEPTH_FRAGMENT, size, {
      type: Constants.TEXTURETYPE_FLOAT,
      format: Constants.TEXTUREFORMAT_RG,
      depthBuffer: true,
      additive: false,
    });
    this.thickness = this.spritePass(`${name}-surfaceThickness`, PARTICLE_THICKNESS_FRAGMENT, size, {
      type: Constants.TEXTURETYPE_HALF_FLOAT,
      format: Constants.TEXTUREFORMAT_RGBA,
      depthBuffer: false,
      additive: true,
    });
    this.smoothed = [0, 1].map(
      (i) =>
        new RenderTargetTexture(`${name}-surfaceSmoothed${i}`, size, scene, {
          type: Constants.TEXTURETYPE_FLOAT,
          format: Constants.TEXTUREFORMAT_RG,
          generateMipMaps: false,
          generateDepthBuffer: false,
          samplingMode: Constants.TEXTURE_NEAREST_SAMPLINGMODE,
        }),
    ) as [RenderTargetTexture, RenderTargetTexture];
    this.smoothedResult = this.depth.target;
    this.effects = new EffectRenderer(this.engine);
    this.smoother = new EffectWrapper({
      engine: this.engine,
      name: `${name}-surfaceSmooth`,
      fragmentShader: SMOOTH_SHADER,
      useShaderStore: true,
      uniforms: ['texelStep', 'radiusScale', 'maxRadius', 'depthFalloff'],
      samplers: ['depthSampler'],
      shaderLanguage: ShaderLanguage.WGSL,
    });
    // The smoothing runs once the depth target is drawn (before the thickness pass and the camera).
    this.smoothObserver = this.depth.target.onAfterUnbindObservable.add(() => this.smooth());

    // The opaque scene's camera-space depth, for what hides the water and what lies under it.
    this.sceneDepth = new DepthRenderer(
      scene,
      Constants.TEXTURETYPE_FLOAT,
      camera,
      false,
      Constants.TEXTURE_NEAREST_SAMPLINGMODE,
      true,
      `${name}-sceneDepth`,
    );
    scene.customRenderTargets.push(this.sceneDepth.getDepthMap(), this.depth.target, this.thickness.target);
    const diffuseSources = sources.flatMap((s) => (s.diffuse ? [s.diffuse] : []));
    if (diffuseSources.length > 0) {
      this.diffuse = new DiffuseSprites(
        scene,
        camera,
        diffuseSources,
        size,
        {
          fluidDepth: this.depth.target,
          sceneDepth: this.sceneDepth.getDepthMap(),
          layerMask: WATER_SURFACE_LAYER,
        },
        name,
      );
      // After the water's depth, which its fragments compare against.
      scene.customRenderTargets.push(this.diffuse.target);
    }

    const environment = scene.environmentTexture;
    this.environment = environment?.isCube ? environment : null;
    this.composite = new PostProcess(name + '-surface', COMPOSITE_SHADER, {
      defines: this.compositeDefines(),
      uniforms: [
        'projectionScale',
        'texelSize',
        'inverseView',
        'sunDirection',
        'sunColour',
        'skyZenith',
        'skyHorizon',
        'groundColour',
        'waterColour',
        'absorption',
        'foamColour',
        'refractionStrength',
        'minThickness',
      ],
      samplers: [
        'fluidDepthSampler',
        'thicknessSampler',
        'sceneDepthSampler',
        'environmentSampler',
        'diffuseSampler',
      ],
      size: 1,
      camera: null,
      engine: this.engine,
      samplingMode: Constants.TEXTURE_BILINEAR_SAMPLINGMODE,
      shaderLanguage: ShaderLanguage.WGSL,
    });
    // First on the camera: bloom, tone mapping and the rest see the water like any other surface.
    camera.attachPostProcess(this.composite, 0);
    this.composite.onApplyObservable.add((effect) => this.bindComposite(effect));
    this.resizeObserver = this.engine.onResizeObservable.add(() => this.resize());
    this.environmentObserver = scene.onBeforeRenderObservable.add(() => this.followEnvironment());
  }

  /** The composite's defines: the environment cube, the diffuse pass. */
  private compositeDefines(): string | null {
    const defines = [this.environment ? '#define ENVIRONMENT' : '', this.diffuse ? '#define DIFFUSE' : ''];
    return defines.filter(Boolean).join('\n') || null;
  }

  /** The diffuse systems' GPU buffers the diffuse pass binds (empty without one). */
  boundDiffuseBuffers(): GPUBuffer[] {
    return this.diffuse?.boundBuffers() ?? [];
  }

  /** The solvers' GPU buffers the sprite passes bind (tests check they are the solvers' own). */
  boundBuffers(): GPUBuffer[] {
    const out: GPUBuffer[] = [];
    for (const material of [...this.depth.materials, ...this.thickness.materials]) {
      const bound = (material as unknown as { _storageBuffers: Record<string, { getBuffer(): unknown }> })
        ._storageBuffers;
      for (const name of ['particles', 'particleVelocities'])
        out.push((bound[name].getBuffer() as { underlyingResource: GPUBuffer }).underlyingResource);
    }
    return out;
  }

  private targetSize(): { width: number; height: number } {
    const scale = this.options.resolution;
    return {
      width: Math.max(1, Math.round(this.engine.getRenderWidth() * scale)),
      height: Math.max(1, Math.round(this.engine.getRenderHeight() * scale)),
    };
  }

  private spritePass(
    name: string,
    fragment: string,
    size: { width: number; height: number },
    kind: { type: number; format: number; depthBuffer: boolean; additive: boolean },
  ): SpritePass {
    const target = new RenderTargetTexture(name, size, this.scene, {
      type: kind.type,
      format: kind.format,
      generateMipMaps: false,
      generateDepthBuffer: kind.depthBuffer,
      samplingMode: Constants.TEXTURE_NEAREST_SAMPLINGMODE,
    });
    target.activeCamera = this.camera;
    target.clearColor = new Color4(0, 0, 0, 0);
    target.renderParticles = false;
    target.renderSprites = false;
    const meshes: Mesh[] = [];
    const materials: ShaderMaterial[] = [];
    for (const [i, source] of this.sources.entries()) {
      const spacing = source.spacing;
      const mesh = new Mesh(`${name}-${i}`, this.scene);
      const data = new VertexData();
      data.positions = cornerPositions(source.count);
      data.applyToMesh(mesh, false);
      mesh.isUnIndexed = true;
      mesh.alwaysSelectAsActiveMesh = true;
      mesh.isPickable = false;
      mesh.layerMask = WATER_SURFACE_LAYER;
      const material = new ShaderMaterial(
        `${name}-${i}`,
        this.scene,
        { vertexSource: PARTICLE_SPRITE_VERTEX, fragmentSource: fragment },
        {
          attributes: ['position'],
          uniforms: ['radius', 'foamSpeed', 'streakSeconds', 'maxStretch', 'thicknessScale'],
          uniformBuffers: ['Scene'],
          storageBuffers: ['particles', 'particleVelocities'],
          shaderLanguage: ShaderLanguage.WGSL,
          needAlphaBlending: kind.additive,
        },
      );
      material.backFaceCulling = false;
      // The thickness splats reach farther (a wide Gaussian sums flat over the lattice).
      const radius = (kind.additive ? THICKNESS_SPREAD : 1) * spacing * this.options.radiusScale;
      material.setFloat('radius', radius);
      material.setFloat('foamSpeed', this.options.foamSpeed);
      material.setFloat('streakSeconds', this.options.streakSeconds);
      material.setFloat('maxStretch', this.options.maxStretch);
      // e^(−4.5 r²) over the disc integrates to π R² (1 − e^−4.5) / 4.5: scaled to hold d³ of water.
      material.setFloat(
        'thicknessScale',
        spacing ** 3 / ((Math.PI * radius ** 2 * (1 - Math.exp(-4.5))) / 4.5),
      );
      material.setStorageBuffer('particles', externalStorage(source.positions));
      material.setStorageBuffer('particleVelocities', externalStorage(source.velocities));
      if (kind.additive) {
        material.alphaMode = Constants.ALPHA_ONEONE;
        material.disableDepthWrite = true;
      }
      mesh.material = material;
      meshes.push(mesh);
      materials.push(material);
    }
    target.renderList = meshes;
    return { target, meshes, materials };
  }

  /** Pass 3: x, y, x, y … between the two smoothed targets; the last one written feeds the composite. */
  private smooth(): void {
    if (!this.smoother.effect.isReady()) {
      this.smoothedResult = this.depth.target;
      return;
    }
    const { width, height } = this.depth.target.getSize();
    const projection = this.camera.getProjectionMatrix().m;
    // A particle's radius on screen, in pixels, is radiusScale / depth.
    const radiusScale = (this.radius * projection[5] * height) / 2;
    this.engine.setAlphaMode(Constants.ALPHA_DISABLE);
    let input: RenderTargetTexture = this.depth.target;
    let pass = 0;
    for (let i = 0; i < this.options.smoothIterations; i++)
      for (const step of [
        [1 / width, 0],
        [0, 1 / height],
      ]) {
        const output = this.smoothed[pass++ % 2];
        const source = input;
        const observer = this.smoother.onApplyObservable.add(() => {
          const effect = this.smoother.effect;
          effect.setTexture('depthSampler', source);
          effect.setFloat2('texelStep', step[0], step[1]);
          effect.setFloat('radiusScale', radiusScale);
          effect.setFloat('maxRadius', this.options.maxSmoothRadius);
          effect.setFloat('depthFalloff', this.radius * 2);
        });
        this.effects.render(this.smoother, output);
        this.smoother.onApplyObservable.remove(observer);
        input = output;
      }
    this.smoothedResult = input;
  }

  private bindComposite(effect: Effect): void {
    const projection = this.camera.getProjectionMatrix().m;
    const view = this.camera.getViewMatrix();
    view.invertToRef(this.inverseView);
    const { width, height } = this.smoothedResult.getSize();
    effect.setTexture('fluidDepthSampler', this.smoothedResult);
    effect.setTexture('thicknessSampler', this.thickness.target);
    effect.setTexture('sceneDepthSampler', this.sceneDepth.getDepthMap());
    if (this.environment) effect.setTexture('environmentSampler', this.environment);
    if (this.diffuse) effect.setTexture('diffuseSampler', this.diffuse.target);
    effect.setFloat2('projectionScale', projection[0], projection[5]);
    effect.setFloat2('texelSize', 1 / width, 1 / height);
    effect.setMatrix('inverseView', this.inverseView);
    const sun =
      this.options.sun ??
      (this.scene.lights.find((l) => l instanceof DirectionalLight) as DirectionalLight | undefined);
    const towardsSun = sun ? sun.direction.scale(-1).normalize() : new Vector3(0.3, 1, 0.2).normalize();
    const sunView = Vector3.TransformNormal(towardsSun, view).normalize();
    effect.setFloat3('sunDirection', sunView.x, sunView.y, sunView.z);
    const sunColour = sun ? sun.diffuse.scale(sun.intensity) : new Color3(1, 1, 1);
    effect.setColor3('sunColour', sunColour);
    const clear = this.scene.clearColor;
    const horizon = this.options.skyHorizon ?? new Color3(clear.r, clear.g, clear.b);
    const zenith = this.options.skyZenith ?? horizon.scale(0.75).add(new Color3(0.02, 0.06, 0.18));
    effect.setColor3('skyHorizon', horizon);
    effect.setColor3('skyZenith', zenith);
    effect.setColor3('groundColour', horizon.scale(0.35));
    effect.setColor3('waterColour', this.options.waterColour);
    effect.setColor3('absorption', this.options.absorption);
    effect.setColor3('foamColour', new Color3(0.92, 0.96, 1));
    effect.setFloat('refractionStrength', 0.03);
    effect.setFloat('minThickness', 0.002);
  }

  /** Reflect the scene's environment cube (image-based light from the sky) once it has one. */
  private followEnvironment(): void {
    const texture = this.scene.environmentTexture;
    const wanted = texture?.isCube ? texture : null;
    if ((wanted === null) === (this.environment === null)) {
      this.environment = wanted;
      return;
    }
    this.environment = wanted;
    this.composite.updateEffect(this.compositeDefines());
  }

  private resize(): void {
    const size = this.targetSize();
    for (const target of [this.depth.target, this.thickness.target, ...this.smoothed]) target.resize(size);
    this.diffuse?.resize(size);
    this.sceneDepth
      .getDepthMap()
      .resize({ width: this.engine.getRenderWidth(), height: this.engine.getRenderHeight() });
  }

  dispose(): void {
    this.engine.onResizeObservable.remove(this.resizeObserver);
    this.scene.onBeforeRenderObservable.remove(this.environmentObserver);
    this.depth.target.onAfterUnbindObservable.remove(this.smoothObserver);
    const targets = [this.sceneDepth.getDepthMap(), this.depth.target, this.thickness.target];
    if (this.diffuse) targets.push(this.diffuse.target);
    for (const target of targets) {
      const at = this.scene.customRenderTargets.indexOf(target);
      if (at >= 0) this.scene.customRenderTargets.splice(at, 1);
    }
    this.camera.detachPostProcess(this.composite);
    this.composite.dispose(this.camera);
    this.smoother.dispose();
    this.effects.dispose();
    this.sceneDepth.dispose();
    for (const pass of [this.depth, this.thickness]) {
      for (const mesh of pass.meshes) mesh.dispose();
      for (const material of pass.materials) material.dispose();
      pass.target.dispose();
    }
    for (const target of this.smoothed) target.dispose();
    this.diffuse?.dispose();
  }
}
