// FIRE relaxation, 2 of 3 (relaxation.ts fireMix): one workgroup sums relaxSums' partials and
// makes the step's decision. While the forces do work (P = sum a.v > 0) the velocities turn
// toward the accelerations, v <- (1 - alpha) v + alpha |v| a/|a|, and alpha shrinks after
// FIRE_DELAY_STEPS such steps; past a minimum (P <= 0) every particle stops and alpha restarts.

@group(0) @binding(0) var<storage, read> relaxPartials: array<vec4f>;
@group(0) @binding(1) var<storage, read_write> fireState: RelaxState;

const FIRE_ALPHA_START: f32 = 0.1;
const FIRE_ALPHA_SHRINK: f32 = 0.99;
const FIRE_DELAY_STEPS: u32 = 5u;

var<workgroup> sums: array<vec3f, WORKGROUP_SIZE>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn relaxState(@builtin(local_invocation_index) lid: u32) {
  var s = vec3f(0.0);
  for (var k = lid; k < arrayLength(&relaxPartials); k += WORKGROUP_SIZE) {
    s += relaxPartials[k].xyz;
  }
  sums[lid] = s;
  workgroupBarrier();
  for (var stride = WORKGROUP_SIZE / 2u; stride > 0u; stride = stride >> 1u) {
    if (lid < stride) {
      sums[lid] += sums[lid + stride];
    }
    workgroupBarrier();
  }
  if (lid != 0u) {
    return;
  }
  let power = sums[0].x;
  if (!(power > 0.0)) {
    fireState.alpha = FIRE_ALPHA_START;
    fireState.stepsSinceStop = 0u;
    fireState.stops += 1u;
    fireState.keep = 0.0;
    fireState.toward = 0.0;
    return;
  }
  let alpha = fireState.alpha;
  fireState.stepsSinceStop += 1u;
  if (fireState.stepsSinceStop > FIRE_DELAY_STEPS) {
    fireState.alpha = alpha * FIRE_ALPHA_SHRINK;
  }
  fireState.keep = 1.0 - alpha;
  fireState.toward = select(0.0, alpha * sqrt(sums[0].y) / sqrt(sums[0].z), sums[0].z > 0.0);
}
