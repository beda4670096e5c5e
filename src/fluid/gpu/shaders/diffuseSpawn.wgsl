// Diffuse material, pass 2 of 3 (diffuse/potentials.ts expectedSpawns, DiffuseParticles.emit):
// each fluid slot's expected spawns n = I_k (k_ta I_ta + k_wc I_wc) dt from its clamp-mapped
// kinetic energy, trapped air (v_diff) and wave crest (curvature of the surface neighbours below
// it, where it moves outwards) potentials; floor(n + u) particles, u a draw of the same hash as the
// CPU's (diffuseRandom.ts). They take ring slots from an atomicAdd on diffuseCounters[0], oldest
// replaced, in a cylinder of radius r_V around the fluid particle's velocity, one step long.
// (The u32 head wraps after 4e9 spawns, days at a game's rates; the slot order then jumps once.)

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<uniform> diffuse: DiffuseParams;
@group(0) @binding(2) var<storage, read> positions: array<vec4f>;
@group(0) @binding(3) var<storage, read> velocities: array<vec4f>;
@group(0) @binding(4) var<storage, read> ids: array<u32>;
@group(0) @binding(5) var<storage, read> cellStarts: array<u32>;
@group(0) @binding(6) var<storage, read> diffuseNormals: array<vec4f>;
@group(0) @binding(7) var<storage, read_write> diffuseCounters: array<atomic<u32>>;
@group(0) @binding(8) var<storage, read_write> diffusePositions: array<vec4f>;
@group(0) @binding(9) var<storage, read_write> diffuseVelocities: array<vec4f>;

const PI: f32 = 3.14159265358979;
const SPRAY: f32 = 1.0;

fn pcgHash(v: u32) -> u32 {
  let state = v * 747796405u + 2891336453u;
  let word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

fn draw(id: u32, n: u32) -> f32 {
  let h = pcgHash(id + pcgHash(n + pcgHash(diffuse.step + pcgHash(diffuse.seed))));
  return f32(h >> 8u) / 16777216.0;
}

fn clampMap(value: f32, lo: f32, hi: f32) -> f32 {
  return (min(value, hi) - min(value, lo)) / (hi - lo);
}

#include neighbourWalk.wgsl

// Fluid slot i, what its neighbours are weighed against, and their sums (visitRow adds to them).
var<private> xi: vec3f;
var<private> vi: vec3f;
var<private> nHat: vec3f;
var<private> crest: bool;
var<private> velocityDifference: f32;
var<private> curvature: f32;

@compute @workgroup_size(WORKGROUP_SIZE)
fn diffuseSpawn(thread: Thread) {
  let i = threadIndex(thread);
  if (i >= params.count) {
    return;
  }
  vi = velocities[i].xyz;
  let speed2 = dot(vi, vi);
  let kinetic = clampMap(0.5 * speed2, diffuse.kineticMin, diffuse.kineticMax);
  if (kinetic <= 0.0) {
    return;
  }
  xi = positions[i].xyz;
  let speed = sqrt(speed2);
  let ni = diffuseNormals[i];
  let onSurface = ni.w >= diffuse.surfaceThreshold;
  nHat = select(vec3f(0.0), ni.xyz / max(length(ni.xyz), 1e-30), onSurface);
  crest = onSurface && dot(vi, nHat) / speed >= diffuse.crestAlignment;
  walkNeighbourRows(xi);
  let trappedAir = clampMap(velocityDifference, diffuse.trappedAirMin, diffuse.trappedAirMax);
  let waveCrest = clampMap(curvature, diffuse.waveCrestMin, diffuse.waveCrestMax);
  let expected =
    kinetic * (diffuse.trappedAirRate * trappedAir + diffuse.waveCrestRate * waveCrest) * diffuse.timeStep;
  let id = ids[i];
  let spawns = u32(floor(expected + draw(id, 0u)));
  if (spawns == 0u) {
    return;
  }
  let first = atomicAdd(&diffuseCounters[0], spawns);
  let axis = vi / speed;
  let helper = select(vec3f(1.0, 0.0, 0.0), vec3f(0.0, 1.0, 0.0), abs(axis.y) < 0.9);
  let e1 = normalize(cross(axis, helper));
  let e2 = cross(axis, e1);
  for (var k = 0u; k < spawns; k++) {
    let radius = diffuse.spawnRadius * sqrt(draw(id, 1u + 4u * k));
    let angle = 2.0 * PI * draw(id, 2u + 4u * k);
    let along = draw(id, 3u + 4u * k) * speed * diffuse.timeStep;
    let lifetime = diffuse.lifetimeMin + (diffuse.lifetimeMax - diffuse.lifetimeMin) * draw(id, 4u + 4u * k);
    let radial = radius * cos(angle) * e1 + radius * sin(angle) * e2;
    let slot = (first + k) % diffuse.capacity;
    diffusePositions[slot] = vec4f(xi + radial + along * axis, lifetime);
    // As the paper: the radial offset also spreads the velocity (by r_V per second at most).
    diffuseVelocities[slot] = vec4f(vi + radial, SPRAY);
  }
}

// One x-row of cells: its fluid neighbours' trapped-air and wave-crest terms.
fn visitRow(first: u32, end: u32) {
  let h = params.h;
  for (var j = cellStarts[first]; j < cellStarts[end]; j++) {
    let d = xi - positions[j].xyz;
    let r2 = dot(d, d);
    if (r2 >= params.h2 || r2 == 0.0) {
      continue;
    }
    let r = sqrt(r2);
    let weight = 1.0 - r / h;
    let dv = vi - velocities[j].xyz;
    let relative = length(dv);
    if (relative > 0.0) {
      velocityDifference += (relative - dot(dv, d) / r) * weight;
    }
    // Wave crests: surface neighbours below i's surface; those inside the fluid count as aligned.
    let nj = diffuseNormals[j];
    if (crest && dot(d, nHat) > 0.0 && nj.w >= diffuse.surfaceThreshold) {
      curvature += (1.0 - dot(nHat, nj.xyz) / (nj.w / h)) * weight;
    }
  }
}
