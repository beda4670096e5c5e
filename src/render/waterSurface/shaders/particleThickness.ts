/**
 * Pass 2, particleThickness: additive sprites (no depth test) into RGBA16F. Each adds the length
 * of the view ray through its sphere (r, metres) and that length times its foam factor (g), so
 * g / r is the share of fast water along the ray.
 */
export const PARTICLE_THICKNESS_FRAGMENT = /* wgsl */ `
uniform radius : f32;
uniform thicknessScale : f32;
varying vCorner : vec2f;
varying vCentre : vec3f;
varying vFoam : f32;

@fragment
fn main(input : FragmentInputs) -> FragmentOutputs {
  let r2 = dot(fragmentInputs.vCorner, fragmentInputs.vCorner);
  if (r2 > 1.0) {
    discard;
  }
  let chord = 2.0 * sqrt(1.0 - r2) * uniforms.radius * uniforms.thicknessScale;
  fragmentOutputs.color = vec4f(chord, chord * fragmentInputs.vFoam, 0.0, 1.0);
}
`;
