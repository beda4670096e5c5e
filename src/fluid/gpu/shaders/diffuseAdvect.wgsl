// Diffuse material, pass 3 of 3 (DiffuseParticles.advect): each live ring slot is classified by
// its fluid neighbours within h (spray: fewer than sprayMaxNeighbours, bubble: more than
// bubbleMinNeighbours, foam between) and moved: spray ballistically (x + v dt + g dt^2 / 2, exact
// for constant g), foam with the fluid's poly6-averaged velocity, a bubble by buoyancy -k_b g and
// drag toward that velocity. Only foam ages. A slot whose lifetime ran out or that left the domain
// is emptied (kind 0 in velocity.w). Live slots are counted by kind into diffuseCounters[1..3].

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<uniform> diffuse: DiffuseParams;
@group(0) @binding(2) var<storage, read> positions: array<vec4f>;
@group(0) @binding(3) var<storage, read> velocities: array<vec4f>;
@group(0) @binding(4) var<storage, read> cellStarts: array<u32>;
@group(0) @binding(5) var<storage, read_write> diffusePositions: array<vec4f>;
@group(0) @binding(6) var<storage, read_write> diffuseVelocities: array<vec4f>;
@group(0) @binding(7) var<storage, read_write> diffuseCounters: array<atomic<u32>>;

const NONE: u32 = 0u;
const SPRAY: u32 = 1u;
const FOAM: u32 = 2u;
const BUBBLE: u32 = 3u;

var<workgroup> kindCounts: array<atomic<u32>, 4>;

#include neighbourWalk.wgsl

// The slot's position, and its fluid neighbours within h (visitRow adds to the sums).
var<private> x: vec3f;
var<private> neighbours: u32;
var<private> weights: f32;
var<private> average: vec3f;

@compute @workgroup_size(WORKGROUP_SIZE)
fn diffuseAdvect(thread: Thread) {
  let p = threadIndex(thread);
  if (thread.lid < 4u) {
    atomicStore(&kindCounts[thread.lid], 0u);
  }
  workgroupBarrier();
  var kind = NONE;
  if (p < diffuse.capacity && u32(diffuseVelocities[p].w) != NONE) {
    let state = diffusePositions[p];
    x = state.xyz;
    walkNeighbourRows(x);
    kind = select(select(FOAM, BUBBLE, neighbours > diffuse.bubbleMinNeighbours), SPRAY,
      neighbours < diffuse.sprayMaxNeighbours);
    if (weights > 0.0) {
      average /= weights;
    }
    let dt = diffuse.timeStep;
    let g = params.gravity;
    var v = diffuseVelocities[p].xyz;
    var moved = x;
    var lifetime = state.w;
    if (kind == SPRAY) {
      moved = x + v * dt + 0.5 * g * dt * dt;
      v += g * dt;
    } else if (kind == FOAM) {
      v = average;
      moved = x + v * dt;
      lifetime -= dt;
    } else {
      v += -diffuse.buoyancy * g * dt + diffuse.dragShare * (average - v);
      moved = x + v * dt;
    }
    let inside = lifetime > 0.0 && all(moved >= params.domainMin) && all(moved <= params.domainMax);
    kind = select(NONE, kind, inside);
    diffusePositions[p] = vec4f(moved, lifetime);
    diffuseVelocities[p] = vec4f(v, f32(kind));
    atomicAdd(&kindCounts[kind], 1u);
  }
  workgroupBarrier();
  if (thread.lid > 0u && thread.lid < 4u) {
    atomicAdd(&diffuseCounters[thread.lid], atomicLoad(&kindCounts[thread.lid]));
  }
}

// One x-row of cells: the poly6 weights (h^2 - r^2)^3 of its fluid neighbours within h.
fn visitRow(first: u32, end: u32) {
  for (var j = cellStarts[first]; j < cellStarts[end]; j++) {
    let d = x - positions[j].xyz;
    let q = params.h2 - dot(d, d);
    if (q > 0.0) {
      let w = q * q * q;
      neighbours++;
      weights += w;
      average += w * velocities[j].xyz;
    }
  }
}
