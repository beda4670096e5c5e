// Symplectic Euler (v += a dt, then x += v dt) from the sorted state into positions and
// velocities, with the domain box as a damped safety net: a particle past a wall is put on
// it and its outward normal velocity reflected with restitution (CpuSolver.integrate).
// stats[2] counts particle-steps caught outside (the boundary failed there), stats[7] particles
// caught outside, each again only escapeRecountSeconds after it last counted (the time it did
// rides in velocity.w, 0: never; CpuSolver.integrate), stats[3]
// non-finite components, stats[4] particles recycled: out through an open face, a particle takes
// the next slot of the respawn lattice (the counter's old value) and falls back in (recycle.ts). Unlike the CPU, which rejects the whole step, a particle whose
// new state would be non-finite keeps its old state here; the count reports it.

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> sortedPositions: array<vec4f>;
@group(0) @binding(2) var<storage, read> sortedVelocities: array<vec4f>;
@group(0) @binding(3) var<storage, read> accelerations: array<vec4f>;
@group(0) @binding(4) var<storage, read_write> positions: array<vec4f>;
@group(0) @binding(5) var<storage, read_write> velocities: array<vec4f>;
@group(0) @binding(6) var<storage, read_write> stats: array<atomic<u32>>;

// Slot k of the respawn lattice (k modulo the slot count), as respawnSlot in recycle.ts.
fn respawnSlot(k: u32) -> vec3f {
  let dims = params.respawnDims;
  let slot = k % (dims.x * dims.y * dims.z);
  let index = vec3u(slot % dims.x, (slot / dims.x) % dims.y, slot / (dims.x * dims.y));
  return params.respawnMin + (vec3f(index) + 0.5) * params.spacing;
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn integrate(thread: Thread) {
  let i = threadIndex(thread);
  if (i >= params.count) {
    return;
  }
  let dt = params.timeStep;
  let x0 = sortedPositions[i];
  let v0 = sortedVelocities[i];
  var v = v0.xyz + accelerations[i].xyz * dt;
  var x = x0.xyz + v * dt;
  var bad = 0u;
  for (var a = 0u; a < 3u; a++) {
    bad += select(0u, 1u, isNonFinite(x[a]) || isNonFinite(v[a]));
  }
  if (bad > 0u) {
    atomicAdd(&stats[3], bad);
    positions[i] = x0;
    velocities[i] = v0;
    return;
  }
  var outside = false;
  var leaving = false;
  for (var a = 0u; a < 3u; a++) {
    if (x[a] < params.domainMin[a]) {
      leaving = leaving || (params.openFaces & (1u << (2u * a))) != 0u;
      x[a] = params.domainMin[a];
      v[a] = select(v[a], -v[a] * params.restitution, v[a] < 0.0);
      outside = true;
    } else if (x[a] > params.domainMax[a]) {
      leaving = leaving || (params.openFaces & (1u << (2u * a + 1u))) != 0u;
      x[a] = params.domainMax[a];
      v[a] = select(v[a], -v[a] * params.restitution, v[a] > 0.0);
      outside = true;
    }
  }
  if (leaving) {
    let k = atomicAdd(&stats[4], 1u);
    positions[i] = vec4f(respawnSlot(k), x0.w);
    velocities[i] = vec4f(params.respawnVelocity, v0.w);
    return;
  }
  var lastCounted = v0.w;
  if (outside) {
    atomicAdd(&stats[2], 1u);
    if (lastCounted == 0.0 || params.stepEndTime - lastCounted >= params.escapeRecountSeconds) {
      atomicAdd(&stats[7], 1u);
      lastCounted = params.stepEndTime;
    }
  }
  positions[i] = vec4f(x, x0.w);
  velocities[i] = vec4f(v, lastCounted);
}
