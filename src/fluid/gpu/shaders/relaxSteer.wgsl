// FIRE relaxation, 3 of 3 (FireRelaxation.steer): each particle's velocity becomes
// keep v + toward a, as the relaxState pass decided, before integrate takes the step.

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> accelerations: array<vec4f>;
@group(0) @binding(2) var<storage, read> fireState: RelaxState;
@group(0) @binding(3) var<storage, read_write> sortedVelocities: array<vec4f>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn relaxSteer(thread: Thread) {
  let i = threadIndex(thread);
  if (i >= params.count) {
    return;
  }
  let v = sortedVelocities[i];
  sortedVelocities[i] = vec4f(fireState.keep * v.xyz + fireState.toward * accelerations[i].xyz, v.w);
}
