/**
 * What the sprite vertex stage hands its fragment stages, declared once for both sides: the
 * corner in [−1, 1]² across the sprite, its view-space centre, its foam factor and stretch.
 */
export const PARTICLE_SPRITE_VARYINGS = /* wgsl */ `varying vCorner : vec2f;
varying vCentre : vec3f;
varying vFoam : f32;
varying vStretch : f32;`;

/**
 * The first lines of every sprite fragment stage (the particles' and the diffuse ones'): r2, the
 * squared distance from the sprite's centre in radii; corners of the quad outside the disc are dropped.
 */
export const SPRITE_DISC_FRAGMENT_START = /* wgsl */ `  let r2 = dot(fragmentInputs.vCorner, fragmentInputs.vCorner);
  if (r2 > 1.0) {
    discard;
  }`;

/**
 * The vertex stage of both sprite passes (depth and thickness) and of the fallback's lit discs
 * (render/waterParticles.ts, with maxStretch 1): six vertices per particle, no
 * index buffer; the particle's centre is pulled from the solver's `positions` buffer (vec4 per
 * particle) and its speed from `velocities`, so nothing goes through JavaScript. The quad faces
 * the camera in view space; the fragment stages turn it into a sphere of radius `radius`, drawn out
 * along the particle's velocity across the screen into an ellipsoid as long as the way it moves in
 * `streakSeconds` (at most `maxStretch` times longer): the particles of a jet, a spacing or more
 * apart, then overlap into one column instead of a string of beads. `vStretch` carries the factor,
 * so the thickness pass keeps each particle's volume. Only a drawn-out sprite turns along its
 * motion: an unstretched one keeps its corners on the screen's axes, which the lit discs shade by.
 */
export const PARTICLE_SPRITE_VERTEX = /* wgsl */ `
#include<sceneUboDeclaration>
attribute position : vec3f;
uniform radius : f32;
uniform foamSpeed : f32;
uniform streakSeconds : f32;
uniform maxStretch : f32;
var<storage, read> particles : array<vec4f>;
var<storage, read> particleVelocities : array<vec4f>;
${PARTICLE_SPRITE_VARYINGS}

@vertex
fn main(input : VertexInputs) -> FragmentInputs {
  let index = vertexInputs.vertexIndex / 6u;
  let centre = (scene.view * vec4f(particles[index].xyz, 1.0)).xyz;
  let corner = vertexInputs.position.xy;
  let velocity = particleVelocities[index].xyz;
  let across = (scene.view * vec4f(velocity, 0.0)).xy;
  let speed = length(across);
  let stretch = 1.0 + min(speed * uniforms.streakSeconds / uniforms.radius, uniforms.maxStretch - 1.0);
  let along = select(vec2f(1.0, 0.0), across / max(speed, 1e-6), speed > 1e-4 && stretch > 1.0);
  let offset = (along * (corner.x * stretch) + vec2f(-along.y, along.x) * corner.y) * uniforms.radius;
  vertexOutputs.position = scene.projection * vec4f(centre + vec3f(offset, 0.0), 1.0);
  vertexOutputs.vCorner = corner;
  vertexOutputs.vStretch = stretch;
  vertexOutputs.vCentre = centre;
  // 0 below a fifth of foamSpeed, 1 from 0.8 foamSpeed up: fast water turns to foam, while the
  // solver's small jitter in calm water stays clear, and the ramp has no edge to show as a band.
  vertexOutputs.vFoam = smoothstep(0.2, 0.8, length(velocity) / uniforms.foamSpeed);
}
`;
