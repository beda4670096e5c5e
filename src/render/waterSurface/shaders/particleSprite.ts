/**
 * The vertex stage of both sprite passes (depth and thickness): six vertices per particle, no
 * index buffer; the particle's centre is pulled from the solver's `positions` buffer (vec4 per
 * particle) and its speed from `velocities`, so nothing goes through JavaScript. The quad faces
 * the camera in view space; the fragment stages turn it into a sphere of radius `radius`.
 */
export const PARTICLE_SPRITE_VERTEX = /* wgsl */ `
#include<sceneUboDeclaration>
attribute position : vec3f;
uniform radius : f32;
uniform foamSpeed : f32;
var<storage, read> particles : array<vec4f>;
var<storage, read> particleVelocities : array<vec4f>;
varying vCorner : vec2f;
varying vCentre : vec3f;
varying vFoam : f32;

@vertex
fn main(input : VertexInputs) -> FragmentInputs {
  let index = vertexInputs.vertexIndex / 6u;
  let centre = (scene.view * vec4f(particles[index].xyz, 1.0)).xyz;
  let corner = vertexInputs.position.xy;
  vertexOutputs.position = scene.projection * vec4f(centre + vec3f(corner * uniforms.radius, 0.0), 1.0);
  vertexOutputs.vCorner = corner;
  vertexOutputs.vCentre = centre;
  // 0 below a fifth of foamSpeed, 1 from 0.8 foamSpeed up: fast water turns to foam.
  vertexOutputs.vFoam = smoothstep(0.2, 0.8, length(particleVelocities[index].xyz) / uniforms.foamSpeed);
}
`;
