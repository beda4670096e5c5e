// Symplectic Euler (v += a dt, then x += v dt) from the sorted state into positions and
// velocities, with the domain box as a damped safety net: a particle past a wall is put on
// it and its outward normal velocity reflected with restitution (CpuSolver.integrate).
// stats[2] counts particle-steps caught outside (the boundary failed there), stats[3]
// non-finite components, stats[4] particles recycled: out through an open face, they re-enter
// at rest at a hashed point of the respawn box (recycle.ts, the same hash), never clamped. Unlike the CPU, which rejects the whole step, a particle whose
// new state would be non-finite keeps its old state here; the count reports it.

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> sortedPositions: array<vec4f>;
@group(0) @binding(2) var<storage, read> sortedVelocities: array<vec4f>;
@group(0) @binding(3) var<storage, read> accelerations: array<vec4f>;
@group(0) @binding(4) var<storage, read_write> positions: array<vec4f>;
@group(0) @binding(5) var<storage, read_write> velocities: array<vec4f>;
@group(0) @binding(6) var<storage, read_write> stats: array<atomic<u32>>;
@group(0) @binding(7) var<storage, read> sortedIds: array<u32>;

// pcg_hash (Jarzynski & Olano 2020), as recycleHash in recycle.ts.
fn recycleHash(value: u32) -> u32 {
  let state = value * 747796405u + 2891336453u;
  let word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

fn respawnPoint(id: u32) -> vec3f {
  var h = recycleHash(id ^ (params.stepIndex * 0x9e3779b9u));
  var p = vec3f(0.0);
  for (var a = 0u; a < 3u; a++) {
    h = recycleHash(h);
    let u = f32(h) / 4294967296.0;
    p[a] = params.respawnMin[a] + u * (params.respawnMax[a] - params.respawnMin[a]);
  }
  return p;
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn integrate(
  @builtin(workgroup_id) wid: vec3u,
  @builtin(num_workgroups) nwg: vec3u,
  @builtin(local_invocation_index) lid: u32,
) {
  let i = flatIndex(wid, nwg, lid, WORKGROUP_SIZE);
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
    atomicAdd(&stats[4], 1u);
    positions[i] = vec4f(respawnPoint(sortedIds[i]), x0.w);
    velocities[i] = vec4f(0.0, 0.0, 0.0, v0.w);
    return;
  }
  if (outside) {
    atomicAdd(&stats[2], 1u);
  }
  positions[i] = vec4f(x, x0.w);
  velocities[i] = vec4f(v, v0.w);
}
