import { PARTICLE_SPRITE_VARYINGS, SPRITE_DISC_FRAGMENT_START } from './particleSprite';

/**
 * Pass 2, particleThickness: additive sprites (no depth test) into RGBA16F. Each adds its share of
 * water along the view ray (r, metres) and that share times its foam factor (g), so g / r is the
 * share of fast water along the ray. The share is a Gaussian across the disc, e^(−4.5 r²) (σ a
 * third of the sprite's radius, which is 1.8 particle radii: σ = 0.6 d), scaled so that it holds
 * one lattice cell's volume d³: a lattice of them sums flat to 0.2 %, where spheres' chords would
 * leave the lattice's stripes in the absorption. A sprite drawn out along its velocity spreads it
 * over its longer disc.
 */
export const PARTICLE_THICKNESS_FRAGMENT = /* wgsl */ `
uniform radius : f32;
uniform thicknessScale : f32;
${PARTICLE_SPRITE_VARYINGS}

@fragment
fn main(input : FragmentInputs) -> FragmentOutputs {
${SPRITE_DISC_FRAGMENT_START}
  // A streaked sprite spreads the same volume over a disc vStretch times longer.
  let chord = exp(-4.5 * r2) * uniforms.thicknessScale / fragmentInputs.vStretch;
  fragmentOutputs.color = vec4f(chord, chord * fragmentInputs.vFoam, 0.0, 1.0);
}
`;
