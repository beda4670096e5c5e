/**
 * Pass 2, particleThickness: additive sprites (no depth test) into RGBA16F. Each adds its share of
 * water along the view ray (r, metres) and that share times its foam factor (g), so g / r is the
 * share of fast water along the ray. The share is a Gaussian across the disc holding the sphere's
 * volume (4.21 R e^(−3 r²) integrates to 4/3 π R³ over the disc): a lattice of them sums smoothly,
 * where spheres' chords would leave the lattice's stripes.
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
  let chord = 4.21 * uniforms.radius * exp(-3.0 * r2) * uniforms.thicknessScale;
  fragmentOutputs.color = vec4f(chord, chord * fragmentInputs.vFoam, 0.0, 1.0);
}
`;
