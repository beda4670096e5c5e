// FIRE relaxation, 3 of 3 (FireRelaxation.steer): each particle's velocity becomes
// keep v + toward a, as the relaxState pass decided, before integrate takes the step.

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> accelerations: array<vec4f>;
@group(0) @binding(2) var<storage, read> fireState: RelaxState;
@group(0) @binding(3) var<storage, read_write> sortedVelocities: array<vec4f>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn relaxSteer(
  @builtin(workgroup_id) wid: vec3u,
  @builtin(num_workgroups) nwg: vec3u,
  @builtin(local_invocation_index) lid: u32,
) {
  let i = flatIndex(wid, nwg, lid, WORKGROUP_SIZE);
  if (i >= params.count) {
    return;
  }
  let v = sortedVelocities[i];
  sortedVelocities[i] = vec4f(fireState.keep * v.xyz + fireState.toward * accelerations[i].xyz, v.w);
}
