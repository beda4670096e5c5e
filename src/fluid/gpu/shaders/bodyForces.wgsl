// Rigid bodies (CpuSolver.bodyAcceleration): each fluid particle's acceleration from the body
// samples around it, added to what the forces pass wrote, and the reaction -m a_ib of every pair
// summed per body as a force and a torque about the body's centre. WGSL has no float atomics, so
// each workgroup reduces its threads' sums in shared memory and writes one partial per body;
// bodyForceReduce adds the partials. A partial's force.w counts the particles that touched the body
// (the game's paper dissolves on contact), in the same pass. Per pair (samples hold x, Psi; v + w x r, body; r):
//   a_ib = -beta C (p_i/rho_i^2) Psi (h - r)^2 r/|r|                      boundary pressure
//        + A/m Psi v_ib.r_ib (h - r)^2 / (|r| (r^2 + 0.01 h^2) (rho_i + rho0)) r   approaching only
//        + (mu / rho_i) C_visc Psi (v_b - v_i) (h - r) / rho0             physical viscosity

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> sortedPositions: array<vec4f>;
@group(0) @binding(2) var<storage, read> sortedVelocities: array<vec4f>;
@group(0) @binding(3) var<storage, read> densities: array<f32>;
@group(0) @binding(4) var<storage, read> pressures: array<f32>;
@group(0) @binding(5) var<storage, read> bodySamples: array<vec4f>;
@group(0) @binding(6) var<storage, read> bodyCellStarts: array<u32>;
@group(0) @binding(7) var<storage, read_write> accelerations: array<vec4f>;
@group(0) @binding(8) var<storage, read_write> bodyPartials: array<vec4f>;
// Each body's centre and reach (its extent + h), written every step: particles beyond every body's
// reach skip the neighbourhood scan (on SwiftShader it took 31% of a step in a pool with one ball).
@group(0) @binding(9) var<uniform> bodyBounds: array<vec4f, MAX_BODIES>;

const MAX_BODIES: u32 = 16u;

var<workgroup> sharedForces: array<vec4f, WORKGROUP_SIZE>;
// Whether any thread of the workgroup is near a body: far workgroups skip the reduction's barriers.
var<workgroup> anyNear: atomic<u32>;
var<workgroup> groupNear: u32;
var<workgroup> sharedTorques: array<vec3f, WORKGROUP_SIZE>;

#include neighbourWalk.wgsl

// Particle i, and its sums over the body samples around it (visitRow adds to them).
var<private> xi: vec3f;
var<private> vi: vec3f;
var<private> rhoi: f32;
var<private> pressureScale: f32;
var<private> physical: f32;
var<private> acceleration: vec3f;
var<private> forces: array<vec3f, MAX_BODIES>;
var<private> torques: array<vec3f, MAX_BODIES>;
// Bit k: this particle has a sample of body k within h.
var<private> touched: u32;

@compute @workgroup_size(WORKGROUP_SIZE)
fn bodyForces(thread: Thread) {
  let i = threadIndex(thread);
  // No early return: the reduction below needs every thread at its barriers.
  var near = false;
  if (i < params.count) {
    let p = sortedPositions[i].xyz;
    for (var k = 0u; k < params.bodyCount; k++) {
      let bound = bodyBounds[k];
      let offset = p - bound.xyz;
      near = near || dot(offset, offset) < bound.w * bound.w;
    }
  }
  if (near) {
    xi = sortedPositions[i].xyz;
    vi = sortedVelocities[i].xyz;
    rhoi = densities[i];
    pressureScale = params.bodyPressureCoefficient * pressures[i] / (rhoi * rhoi);
    physical = params.viscosity / rhoi * params.viscosityLaplacianCoefficient / params.restDensity;
    walkNeighbourRows(xi);
    accelerations[i] = vec4f(accelerations[i].xyz + acceleration, 0.0);
  }
  let group = workgroupIndex(thread);
  if (thread.lid == 0u) {
    atomicStore(&anyNear, 0u);
  }
  workgroupBarrier();
  if (near) {
    atomicOr(&anyNear, 1u);
  }
  workgroupBarrier();
  if (thread.lid == 0u) {
    groupNear = atomicLoad(&anyNear);
  }
  if (workgroupUniformLoad(&groupNear) == 0u) {
    if (thread.lid == 0u) {
      for (var k = 0u; k < params.bodyCount; k++) {
        bodyPartials[2u * (group * params.bodyCount + k)] = vec4f(0.0);
        bodyPartials[2u * (group * params.bodyCount + k) + 1u] = vec4f(0.0);
      }
    }
    return;
  }
  for (var k = 0u; k < params.bodyCount; k++) {
    sharedForces[thread.lid] = vec4f(forces[k], f32((touched >> k) & 1u));
    sharedTorques[thread.lid] = torques[k];
    workgroupBarrier();
    for (var stride = WORKGROUP_SIZE / 2u; stride > 0u; stride = stride >> 1u) {
      if (thread.lid < stride) {
        sharedForces[thread.lid] += sharedForces[thread.lid + stride];
        sharedTorques[thread.lid] += sharedTorques[thread.lid + stride];
      }
      workgroupBarrier();
    }
    if (thread.lid == 0u) {
      bodyPartials[2u * (group * params.bodyCount + k)] = sharedForces[0];
      bodyPartials[2u * (group * params.bodyCount + k) + 1u] = vec4f(sharedTorques[0], 0.0);
    }
    workgroupBarrier();
  }
}

// One x-row of cells: each body sample within h, its pair's acceleration and reaction.
fn visitRow(first: u32, end: u32) {
  let h = params.h;
  let epsilonH2 = 0.01 * params.h2;
  let artificialPerMass = params.artificialViscosityFactor / params.particleMass;
  for (var b = bodyCellStarts[first]; b < bodyCellStarts[end]; b++) {
    let sample = bodySamples[3u * b];
    let d = xi - sample.xyz;
    let r2 = dot(d, d);
    if (r2 >= params.h2 || r2 == 0.0) {
      continue;
    }
    let dist = sqrt(r2);
    let q = h - dist;
    let psi = sample.w;
    let gradient = q * q / dist;
    let motion = bodySamples[3u * b + 1u];
    let dv = motion.xyz - vi;
    var radial = -pressureScale * psi * gradient;
    let approach = -dot(dv, d);
    if (approach < 0.0) {
      radial += artificialPerMass * psi * approach * gradient / ((r2 + epsilonH2) * (rhoi + params.restDensity));
    }
    let pair = radial * d + (physical * psi * q) * dv;
    acceleration += pair;
    let k = min(u32(motion.w), MAX_BODIES - 1u);
    let f = -params.particleMass * pair;
    forces[k] += f;
    touched |= 1u << k;
    torques[k] += cross(bodySamples[3u * b + 2u].xyz, f);
  }
}
