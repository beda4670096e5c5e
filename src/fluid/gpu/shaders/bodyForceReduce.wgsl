// The fluid's force and torque on each body: one workgroup per body adds the bodyForces pass's
// per-workgroup partials (strided, then a tree in shared memory) and writes them after the step
// statistics (force.w: the particles that touched the body), so one read-back ring brings both (at most two steps old, never awaited in a frame).

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> bodyPartials: array<vec4f>;
@group(0) @binding(2) var<storage, read_write> bodyResults: array<vec4f>;

var<workgroup> sharedForces: array<vec4f, WORKGROUP_SIZE>;
var<workgroup> sharedTorques: array<vec3f, WORKGROUP_SIZE>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn bodyForceReduce(@builtin(workgroup_id) wid: vec3u, @builtin(local_invocation_index) lid: u32) {
  let k = wid.x;
  var force = vec4f(0.0);
  var torque = vec3f(0.0);
  for (var g = lid; g < params.bodyPartialCount; g += WORKGROUP_SIZE) {
    force += bodyPartials[2u * (g * params.bodyCount + k)];
    torque += bodyPartials[2u * (g * params.bodyCount + k) + 1u].xyz;
  }
  sharedForces[lid] = force;
  sharedTorques[lid] = torque;
  workgroupBarrier();
  for (var stride = WORKGROUP_SIZE / 2u; stride > 0u; stride = stride >> 1u) {
    if (lid < stride) {
      sharedForces[lid] += sharedForces[lid + stride];
      sharedTorques[lid] += sharedTorques[lid + stride];
    }
    workgroupBarrier();
  }
  if (lid == 0u) {
    // bodyResults[0..1] are the 32 bytes of step statistics; body k follows as (force, contacts),
    // (torque, 0), then its impulses since the solver's beginForceAverage(): (Σ F dt, Σ dt), (Σ τ dt, 0).
    let base = 2u + 4u * k;
    let dt = params.timeStep;
    bodyResults[base] = sharedForces[0];
    bodyResults[base + 1u] = vec4f(sharedTorques[0], 0.0);
    bodyResults[base + 2u] += vec4f(sharedForces[0].xyz * dt, dt);
    bodyResults[base + 3u] += vec4f(sharedTorques[0] * dt, 0.0);
  }
}
