import type { Scene } from '@babylonjs/core/scene';
import type { Camera } from '@babylonjs/core/Cameras/camera';
import { DefaultRenderingPipeline } from '@babylonjs/core/PostProcesses/RenderPipeline/Pipelines/defaultRenderingPipeline';
import '@babylonjs/core/PostProcesses/RenderPipeline/postProcessRenderPipelineManagerSceneComponent';
import '@babylonjs/core/Rendering/depthRendererSceneComponent';
import { ImageProcessingConfiguration } from '@babylonjs/core/Materials/imageProcessingConfiguration';
import { Color4 } from '@babylonjs/core/Maths/math.color';
import type { Quality } from '../../core/quality';

export interface PostProcessOptions {
  /** Bloom, vignette and (at high quality) a soft depth of field; off leaves tone mapping only. */
  postProcess: boolean;
  quality: Quality;
}

/**
 * ACES tone mapping through the scene's image-processing configuration. Without a post-process
 * the built-in materials apply it in their own shaders (no extra pass: the haze, the fog and the
 * course are mapped alike); with one, the pipeline's last pass applies the same configuration.
 */
export function configureToneMapping(scene: Scene): ImageProcessingConfiguration {
  const image = scene.imageProcessingConfiguration;
  image.isEnabled = true;
  image.toneMappingEnabled = true;
  image.toneMappingType = ImageProcessingConfiguration.TONEMAPPING_ACES;
  image.exposure = 1.6;
  image.contrast = 1.08;
  return image;
}

/**
 * The restrained dream look, from Babylon's DefaultRenderingPipeline (Babylon 9 ships each of its
 * passes in WGSL): a soft bloom on the sun, bright clouds and highlights, a faint vignette, and at
 * high quality a shallow depth of field that softens the far course (the fog supplies the haze at
 * distance). Null when `postProcess` is off: then nothing is drawn twice. LDR targets: on a CPU
 * rasterizer half-float targets cost a frame's worth of time for no visible gain here.
 */
export function createPostProcess(
  scene: Scene,
  camera: Camera,
  options: PostProcessOptions,
): DefaultRenderingPipeline | null {
  configureToneMapping(scene);
  if (!options.postProcess) return null;
  const pipeline = new DefaultRenderingPipeline('look', false, scene, [camera]);
  pipeline.samples = 1;
  pipeline.fxaaEnabled = false;
  pipeline.imageProcessingEnabled = true;
  pipeline.bloomEnabled = true;
  pipeline.bloomThreshold = 0.75;
  pipeline.bloomWeight = 0.25;
  pipeline.bloomKernel = options.quality === 'low' ? 32 : 64;
  pipeline.bloomScale = 0.5;
  const image = pipeline.imageProcessing;
  image.vignetteEnabled = true;
  image.vignetteWeight = 1.2;
  image.vignetteColor = new Color4(0.1, 0.08, 0.12, 0);
  image.vignetteStretch = 0.3;
  if (options.quality === 'high') {
    pipeline.depthOfFieldEnabled = true;
    pipeline.depthOfField.focalLength = 20;
    pipeline.depthOfField.fStop = 5.6;
    pipeline.depthOfField.focusDistance = 9000; // millimetres: the ball is ~9 m away
    pipeline.depthOfFieldBlurLevel = 0; // low: a soft blur, cheap
  }
  return pipeline;
}
