import type { Scene } from '@babylonjs/core/scene';
import type { Camera } from '@babylonjs/core/Cameras/camera';
import type { Mesh } from '@babylonjs/core/Meshes/mesh';
import type { TransformNode } from '@babylonjs/core/Meshes/transformNode';
import type { DefaultRenderingPipeline } from '@babylonjs/core/PostProcesses/RenderPipeline/Pipelines/defaultRenderingPipeline';
import { HemisphericLight } from '@babylonjs/core/Lights/hemisphericLight';
import { DirectionalLight } from '@babylonjs/core/Lights/directionalLight';
import { ShadowGenerator } from '@babylonjs/core/Lights/Shadows/shadowGenerator';
import '@babylonjs/core/Lights/Shadows/shadowGeneratorSceneComponent';
import { Vector3 } from '@babylonjs/core/Maths/math.vector';
import { Color3, Color4 } from '@babylonjs/core/Maths/math.color';
import { daylightAt, type Daylight } from './sky/daylight';
import { createSkyDome, type SkyDome } from './sky/skyDome';
import { createSkyProbe, type SkyProbe } from './sky/skyProbe';
import { createPostProcess } from './sky/postProcess';
import { CourseMaterials } from './materials/courseMaterials';
import type { Quality } from '../core/quality';

/** What the player's settings say about the look (settings: shadows, postProcess, reducedMotion, graphicsQuality). */
export interface EnvironmentOptions {
  shadows?: boolean;
  postProcess?: boolean;
  reducedMotion?: boolean;
  quality?: Quality;
}

export const DEFAULT_ENVIRONMENT_OPTIONS: Required<EnvironmentOptions> = {
  shadows: true,
  postProcess: true,
  reducedMotion: false,
  quality: 'medium',
};

const TEXTURE_SIZE: Record<Quality, number> = { low: 128, medium: 256, high: 512 };
const SHADOW_MAP: Record<Quality, number> = { low: 1024, medium: 1024, high: 2048 };

function color3([r, g, b]: readonly [number, number, number]): Color3 {
  return new Color3(r, g, b);
}

/**
 * A level's light and sky at its time of day (the game spans one day, level 1 in the morning to
 * the last at night): the sun (or the moon), a physically based sky with clouds, fog in the horizon's colour, a
 * hemispheric ambient light whose sky and ground colours are the sky's own at that hour (read from
 * the same model the sky draws), the environment light from the sky's image (SkyProbe: the
 * rendered sky as a cube map that the course reflects), sun shadows, procedural course materials,
 * and tone mapping with a soft post-process.
 */
export class Environment {
  readonly daylight: Daylight;
  readonly options: Required<EnvironmentOptions>;
  readonly sun: DirectionalLight;
  readonly ambient: HemisphericLight;
  private readonly sky: SkyDome;
  /** The sky rendered once into a cube map: the environment light (null at low quality). */
  readonly skyProbe: SkyProbe | null;
  private readonly materials: CourseMaterials;
  private pipeline: DefaultRenderingPipeline | null = null;

  constructor(
    private readonly scene: Scene,
    timeOfDay: number,
    options: EnvironmentOptions = {},
  ) {
    this.options = { ...DEFAULT_ENVIRONMENT_OPTIONS, ...options };
    const day = daylightAt(timeOfDay);
    this.daylight = day;
    const horizon = color3(day.haze);
    scene.clearColor = new Color4(horizon.r, horizon.g, horizon.b, 1);
    scene.ambientColor = color3(day.ambientGround).scale(0.5);
    scene.fogMode = 2; // Scene.FOGMODE_EXP2 (a number keeps the scene module out)
    scene.fogDensity = 0.0065;
    scene.fogColor = horizon;

    this.ambient = new HemisphericLight('skyLight', new Vector3(0, 1, 0), scene);
    this.ambient.diffuse = color3(day.ambientSky);
    this.ambient.groundColor = color3(day.ambientGround);
    this.ambient.specular = Color3.Black();
    this.ambient.intensity = day.ambientIntensity;

    const [x, y, z] = day.light.direction;
    // A light shines from the sun (or at night the moon) toward the scene. It never grazes lower
    // than ~20° (a sun that low would leave every top face black at dusk) and never comes from beneath.
    this.sun = new DirectionalLight('sun', new Vector3(-x, -Math.max(0.35, y), -z).normalize(), scene);
    this.sun.diffuse = color3(day.light.color);
    this.sun.specular = color3(day.light.color);
    this.sun.intensity = day.light.intensity;
    this.sun.position = new Vector3(x, Math.max(0.35, y), z).scale(60);

    this.sky = createSkyDome(scene, day, this.options.quality === 'low' ? 0 : 256);
    this.skyProbe = createSkyProbe(scene, this.sky, this.options.quality);
    this.materials = new CourseMaterials(
      scene,
      TEXTURE_SIZE[this.options.quality],
      this.skyProbe?.texture ?? null,
    );
  }

  /**
   * Once the level's meshes and camera exist: textures the course, lets the course cast sun
   * shadows (or switches shadows off), and puts the post-process on the camera.
   */
  dress(parts: { camera: Camera; levelRoot: TransformNode; ball: Mesh }): void {
    this.materials.dress(parts.levelRoot);
    if (this.options.shadows) {
      const shadows =
        (this.sun.getShadowGenerator() as ShadowGenerator | null) ??
        new ShadowGenerator(SHADOW_MAP[this.options.quality], this.sun);
      shadows.usePercentageCloserFiltering = true;
      shadows.bias = 0.002;
      shadows.normalBias = 0.02;
      shadows.addShadowCaster(parts.ball);
      for (const mesh of parts.levelRoot.getChildMeshes(false)) {
        if ((mesh.material?.alpha ?? 1) < 1) continue;
        shadows.addShadowCaster(mesh, false);
        mesh.receiveShadows = true;
      }
      this.sun.autoCalcShadowZBounds = true;
    } else {
      this.sun.shadowEnabled = false;
    }
    this.pipeline?.dispose();
    this.pipeline = createPostProcess(this.scene, parts.camera, this.options);
  }

  dispose(): void {
    this.pipeline?.dispose();
    this.skyProbe?.dispose();
    this.sky.dispose();
    this.materials.dispose();
  }
}

export function createEnvironment(
  scene: Scene,
  timeOfDay: number,
  options: EnvironmentOptions = {},
): Environment {
  return new Environment(scene, timeOfDay, options);
}
