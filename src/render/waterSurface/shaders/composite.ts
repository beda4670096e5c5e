/**
 * Pass 5, composite (a post-process on the camera): where the smoothed particle depth lies in
 * front of the opaque scene, the water's surface is drawn over the frame:
 * - normals (pass 4) from the smoothed depth, with the one-sided difference that stays on the
 *   surface at silhouettes;
 * - refraction: the frame behind, sampled with an offset of normal × thickness, absorbed per
 *   channel along the thickness (Beer–Lambert) and replaced by the water's own scattered colour;
 * - Fresnel (Schlick, F0 = 0.02) reflection of the sky (the scene's environment cube when it has
 *   one, else a gradient from the horizon to the zenith, the ground below the horizon) and the
 *   sun's specular highlight;
 * - foam: fast water at the front (the smoothed depth's second channel) or along the ray
 *   whitens the surface;
 * - diffuse particles (DIFFUSE, diffuseSprites.ts): those under the surface whiten the water's
 *   body, those in front of it (and spray in the air) the frame over everything.
 * Thickness is capped by the distance to the opaque scene behind (the ball, the floor).
 */
export const COMPOSITE_FRAGMENT = /* wgsl */ `
var textureSamplerSampler : sampler;
var textureSampler : texture_2d<f32>;
var fluidDepthSamplerSampler : sampler;
var fluidDepthSampler : texture_2d<f32>;
var thicknessSamplerSampler : sampler;
var thicknessSampler : texture_2d<f32>;
var sceneDepthSamplerSampler : sampler;
var sceneDepthSampler : texture_2d<f32>;
#ifdef ENVIRONMENT
var environmentSamplerSampler : sampler;
var environmentSampler : texture_cube<f32>;
#endif
#ifdef DIFFUSE
var diffuseSamplerSampler : sampler;
var diffuseSampler : texture_2d<f32>;
#endif
uniform projectionScale : vec2f;
uniform texelSize : vec2f;
uniform inverseView : mat4x4f;
uniform sunDirection : vec3f;
uniform sunColour : vec3f;
uniform skyZenith : vec3f;
uniform skyHorizon : vec3f;
uniform groundColour : vec3f;
uniform waterColour : vec3f;
uniform absorption : vec3f;
uniform foamColour : vec3f;
uniform refractionStrength : f32;
uniform minThickness : f32;
varying vUV : vec2f;

fn viewPosition(uv : vec2f, depth : f32) -> vec3f {
  return vec3f((uv * 2.0 - 1.0) / uniforms.projectionScale * depth, depth);
}

fn fluidDepthAt(uv : vec2f) -> f32 {
  return textureSampleLevel(fluidDepthSampler, fluidDepthSamplerSampler, uv, 0.0).r;
}

fn opaqueDepthAt(uv : vec2f) -> f32 {
  let z = textureSampleLevel(sceneDepthSampler, sceneDepthSamplerSampler, uv, 0.0).r;
  return select(1.0e6, z, z > 0.0);
}

/** The neighbour's offset on the surface, or the other side's when that one leaves the water. */
fn surfaceDelta(uv : vec2f, centre : vec3f, step : vec2f) -> vec3f {
  let zf = fluidDepthAt(uv + step);
  let zb = fluidDepthAt(uv - step);
  let forward = viewPosition(uv + step, zf) - centre;
  let backward = centre - viewPosition(uv - step, zb);
  if (zf <= 0.0) {
    return backward;
  }
  if (zb <= 0.0 || abs(forward.z) < abs(backward.z)) {
    return forward;
  }
  return backward;
}

fn skyColour(direction : vec3f) -> vec3f {
#ifdef ENVIRONMENT
  return textureSampleLevel(environmentSampler, environmentSamplerSampler, direction, 0.0).rgb;
#endif
  if (direction.y < 0.0) {
    return mix(uniforms.skyHorizon, uniforms.groundColour, clamp(-direction.y * 4.0, 0.0, 1.0));
  }
  return mix(uniforms.skyHorizon, uniforms.skyZenith, pow(clamp(direction.y, 0.0, 1.0), 0.6));
}

@fragment
fn main(input : FragmentInputs) -> FragmentOutputs {
  let uv = fragmentInputs.vUV;
  let behind = textureSampleLevel(textureSampler, textureSamplerSampler, uv, 0.0);
  let front = textureSampleLevel(fluidDepthSampler, fluidDepthSamplerSampler, uv, 0.0).rg;
  let depth = front.r;
  let opaque = opaqueDepthAt(uv);
  let layers = textureSampleLevel(thicknessSampler, thicknessSamplerSampler, uv, 0.0).rg;
  // Coverage of diffuse particles in front of the water (r) and under its surface (g).
  var diffuse = vec2f(0.0);
#ifdef DIFFUSE
  diffuse = clamp(textureSampleLevel(diffuseSampler, diffuseSamplerSampler, uv, 0.0).rg, vec2f(0.0), vec2f(1.0));
#endif
  if (depth <= 0.0 || opaque < depth || layers.r < uniforms.minThickness) {
    fragmentOutputs.color = vec4f(mix(behind.rgb, uniforms.foamColour, diffuse.r), behind.a);
    return fragmentOutputs;
  }
  let thickness = min(layers.r, opaque - depth);
  // Foam: the smoothed foam of the front layer, or the share of fast water along the ray.
  let foam = clamp(max(front.g, layers.g / max(layers.r, 1.0e-4)), 0.0, 1.0);

  let position = viewPosition(uv, depth);
  let dx = surfaceDelta(uv, position, vec2f(uniforms.texelSize.x, 0.0));
  let dy = surfaceDelta(uv, position, vec2f(0.0, uniforms.texelSize.y));
  var normal = normalize(cross(dy, dx));
  if (normal.z > 0.0) {
    normal = -normal;
  }
  let toEye = -normalize(position);

  // Refraction: what lies behind, shifted along the normal; never what lies in front of the water.
  let shift = normal.xy * min(thickness, 0.5) * uniforms.refractionStrength;
  var refractedUv = clamp(uv + shift, vec2f(0.0), vec2f(1.0));
  if (opaqueDepthAt(refractedUv) < depth) {
    refractedUv = uv;
  }
  let refracted = textureSampleLevel(textureSampler, textureSamplerSampler, refractedUv, 0.0).rgb;
  let transmitted = exp(-uniforms.absorption * thickness);
  // Bubbles and sunken foam: seen through the water above them, so dimmer than foam on top.
  let body = mix(
    refracted * transmitted + uniforms.waterColour * (1.0 - transmitted),
    uniforms.foamColour * 0.8,
    0.7 * diffuse.g,
  );

  // Reflection of the sky (in world space, for its gradient) with Schlick's Fresnel term.
  let reflected = (uniforms.inverseView * vec4f(reflect(-toEye, normal), 0.0)).xyz;
  let cosine = clamp(dot(normal, toEye), 0.0, 1.0);
  let fresnel = 0.02 + 0.98 * pow(1.0 - cosine, 5.0);
  let halfway = normalize(uniforms.sunDirection + toEye);
  let specular = pow(max(dot(normal, halfway), 0.0), 120.0) * 1.5 * uniforms.sunColour;
  var colour = mix(body, skyColour(normalize(reflected)), fresnel) + specular;

  let lit = 0.55 + 0.45 * max(dot(normal, uniforms.sunDirection), 0.0);
  colour = mix(colour, uniforms.foamColour * lit, max(foam, diffuse.r));
  fragmentOutputs.color = vec4f(colour, behind.a);
}
`;
