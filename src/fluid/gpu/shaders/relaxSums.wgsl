// FIRE relaxation, 1 of 3 (relaxation.ts): per workgroup, the sums the step's decision needs,
// (sum a.v, sum |v|^2, sum |a|^2) over its particles, reduced in shared memory; one vec4 per
// workgroup of the particle grid (surplus workgroups of a 2D grid write zeros). Dispatched only
// while a pool relaxes.

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> sortedVelocities: array<vec4f>;
@group(0) @binding(2) var<storage, read> accelerations: array<vec4f>;
@group(0) @binding(3) var<storage, read_write> relaxPartials: array<vec4f>;

var<workgroup> sums: array<vec3f, WORKGROUP_SIZE>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn relaxSums(thread: Thread) {
  let i = threadIndex(thread);
  var s = vec3f(0.0);
  if (i < params.count) {
    let v = sortedVelocities[i].xyz;
    let a = accelerations[i].xyz;
    s = vec3f(dot(a, v), dot(v, v), dot(a, a));
  }
  sums[thread.lid] = s;
  workgroupBarrier();
  for (var stride = WORKGROUP_SIZE / 2u; stride > 0u; stride = stride >> 1u) {
    if (thread.lid < stride) {
      sums[thread.lid] += sums[thread.lid + stride];
    }
    workgroupBarrier();
  }
  let group = workgroupIndex(thread);
  if (thread.lid == 0u && group < arrayLength(&relaxPartials)) {
    relaxPartials[group] = vec4f(sums[0], 0.0);
  }
}
