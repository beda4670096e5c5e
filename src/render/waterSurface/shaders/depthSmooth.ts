/**
 * Pass 3, depthSmooth: one direction of a separable bilateral filter of the particle depth
 * (van der Laan et al. 2009 smooth the same target; a bilateral filter keeps the silhouette).
 * The kernel's σ is one particle radius on screen (`radiusScale / depth` pixels), cut at 2σ (at
 * most `maxRadius`); samples farther in depth than `depthFalloff` from the centre weigh little, so
 * the water in front does not bleed into the water behind. Background (depth 0) stays background
 * and never contributes. Run x, y, x, y.
 */
export const DEPTH_SMOOTH_FRAGMENT = /* wgsl */ `
var depthSamplerSampler : sampler;
var depthSampler : texture_2d<f32>;
uniform texelStep : vec2f;
uniform radiusScale : f32;
uniform maxRadius : f32;
uniform depthFalloff : f32;
varying vUV : vec2f;

@fragment
fn main(input : FragmentInputs) -> FragmentOutputs {
  let centre = textureSampleLevel(depthSampler, depthSamplerSampler, fragmentInputs.vUV, 0.0).rg;
  if (centre.r <= 0.0) {
    fragmentOutputs.color = vec4f(0.0, 0.0, 0.0, 1.0);
    return fragmentOutputs;
  }
  // A Gaussian of σ = one particle radius on screen, cut at 2σ.
  let sigma = clamp(uniforms.radiusScale / centre.r, 0.5, 0.5 * uniforms.maxRadius);
  let taps = i32(ceil(2.0 * sigma));
  let spatial = 1.0 / (2.0 * sigma * sigma);
  var sum = vec2f(0.0);
  var weights = 0.0;
  for (var i = -taps; i <= taps; i++) {
    let s = textureSampleLevel(depthSampler, depthSamplerSampler,
      fragmentInputs.vUV + f32(i) * uniforms.texelStep, 0.0).rg;
    if (s.r <= 0.0) {
      continue;
    }
    let dz = (s.r - centre.r) / uniforms.depthFalloff;
    let w = exp(-f32(i * i) * spatial - dz * dz);
    sum += s * w;
    weights += w;
  }
  fragmentOutputs.color = vec4f(sum / weights, 0.0, 1.0);
}
`;
