import { SPRITE_DISC_FRAGMENT_START } from './particleSprite';

/**
 * The diffuse pass (spray, foam and bubbles: fluid/gpu/gpuDiffuse.ts): six vertices per ring slot,
 * no index buffer; the slot's centre and lifetime are pulled from `diffusePositions` (x, y, z,
 * lifetime) and its kind from `diffuseVelocities`' w (0: empty, 1 spray, 2 foam, 3 bubble). An
 * empty slot's quad collapses to a point outside the clip volume, so it costs no fragment.
 */
export const DIFFUSE_SPRITE_VERTEX = /* wgsl */ `
#include<sceneUboDeclaration>
attribute position : vec3f;
uniform radius : f32;
uniform fadeSeconds : f32;
var<storage, read> diffusePositions : array<vec4f>;
var<storage, read> diffuseVelocities : array<vec4f>;
varying vCorner : vec2f;
varying vDepth : f32;
varying vAlpha : f32;
varying vKind : f32;

@vertex
fn main(input : VertexInputs) -> FragmentInputs {
  let index = vertexInputs.vertexIndex / 6u;
  let state = diffusePositions[index];
  let kind = diffuseVelocities[index].w;
  let centre = (scene.view * vec4f(state.xyz, 1.0)).xyz;
  let corner = vertexInputs.position.xy;
  vertexOutputs.position = scene.projection * vec4f(centre + vec3f(corner * uniforms.radius, 0.0), 1.0);
  if (kind < 0.5) {
    vertexOutputs.position = vec4f(2.0, 2.0, 2.0, 1.0);
  }
  vertexOutputs.vCorner = corner;
  vertexOutputs.vDepth = centre.z;
  // Fades out over the last fadeSeconds of its lifetime (only foam ages: spray and bubbles stay lit).
  vertexOutputs.vAlpha = clamp(state.w / uniforms.fadeSeconds, 0.0, 1.0);
  vertexOutputs.vKind = kind;
}
`;

/**
 * Additive into RGBA16F at the water targets' size: r gathers the coverage of particles in front
 * of the water's front surface (or where there is no water: spray in the air), g of those behind
 * it (foam just under the surface, bubbles). Bubbles in front of the surface are not drawn: a
 * bubble is only seen under water. Particles behind the opaque scene are discarded.
 */
export const DIFFUSE_SPRITE_FRAGMENT = /* wgsl */ `
var fluidDepthSampler : texture_2d<f32>;
var sceneDepthSampler : texture_2d<f32>;
uniform texelSize : vec2f;
uniform opacity : f32;
varying vCorner : vec2f;
varying vDepth : f32;
varying vAlpha : f32;
varying vKind : f32;

@fragment
fn main(input : FragmentInputs) -> FragmentOutputs {
${SPRITE_DISC_FRAGMENT_START}
  let pixel = fragmentInputs.position.xy;
  let sceneSize = vec2f(textureDimensions(sceneDepthSampler));
  let opaque = textureLoad(sceneDepthSampler, vec2u(pixel * uniforms.texelSize * sceneSize), 0).r;
  if (opaque > 0.0 && fragmentInputs.vDepth > opaque) {
    discard;
  }
  let water = textureLoad(fluidDepthSampler, vec2u(pixel), 0).r;
  let underWater = water > 0.0 && fragmentInputs.vDepth > water;
  if (fragmentInputs.vKind > 2.5 && !underWater) {
    discard;
  }
  let coverage = (1.0 - r2) * fragmentInputs.vAlpha * uniforms.opacity;
  fragmentOutputs.color = select(vec4f(coverage, 0.0, 0.0, 1.0), vec4f(0.0, coverage, 0.0, 1.0), underWater);
}
`;
