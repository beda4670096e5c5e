import { PARTICLE_SPRITE_VARYINGS, SPRITE_DISC_FRAGMENT_START } from './particleSprite';

/**
 * Pass 1, particleDepth: each particle a sphere; the nearest sphere's front surface wins the depth
 * test (its true depth is written as frag_depth), and the colour target (RG32F) keeps its
 * eye-space depth in metres (r; 0 = no water) and its foam factor (g).
 */
export const PARTICLE_DEPTH_FRAGMENT = /* wgsl */ `
#include<sceneUboDeclaration>
uniform radius : f32;
${PARTICLE_SPRITE_VARYINGS}

@fragment
fn main(input : FragmentInputs) -> FragmentOutputs {
${SPRITE_DISC_FRAGMENT_START}
  // The sphere's front surface (view space is left-handed: +z looks away from the camera).
  let surface = fragmentInputs.vCentre +
    vec3f(fragmentInputs.vCorner * uniforms.radius, -sqrt(1.0 - r2) * uniforms.radius);
  let clip = scene.projection * vec4f(surface, 1.0);
  fragmentOutputs.fragDepth = clip.z / clip.w;
  fragmentOutputs.color = vec4f(surface.z, fragmentInputs.vFoam, 0.0, 1.0);
}
`;
