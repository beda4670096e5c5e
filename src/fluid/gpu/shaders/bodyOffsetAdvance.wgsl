// The in-flight offsets after a game tick (InFlightOffsets.advance in game/water/coupling.ts),
// one thread per body, dispatched after the tick's last step: from the tick's fluid impulse
// (bodyForceReduce's sums since beginForceAverage: sum F dt, sum dt) and the force the owner
// applies in the same tick,
//   dv = (dv + (sum F dt - F_applied sum dt) / m) keep,   dx = (dx + dv sum dt) keep,
// with keep = exp(-sum dt / T). A body out of the fluid's reach starts again from zero.

@group(0) @binding(0) var<storage, read> bodyResults: array<vec4f>;
// Per body: (F_applied, 1/m), (T in s, reset when > 0.5, 0, 0).
@group(0) @binding(1) var<storage, read> bodyOffsetInputs: array<vec4f>;
@group(0) @binding(2) var<storage, read_write> bodyOffsets: array<vec4f>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn bodyOffsetAdvance(@builtin(global_invocation_id) gid: vec3u) {
  let k = gid.x;
  if (k >= arrayLength(&bodyOffsetInputs) / 2u) {
    return;
  }
  let applied = bodyOffsetInputs[2u * k];
  let control = bodyOffsetInputs[2u * k + 1u];
  if (control.y > 0.5) {
    bodyOffsets[2u * k] = vec4f(0.0);
    bodyOffsets[2u * k + 1u] = vec4f(0.0);
    return;
  }
  // bodyResults[0..1] are the step statistics; body k's impulses are its third vec4.
  let impulse = bodyResults[2u + 4u * k + 2u];
  let seconds = impulse.w;
  if (seconds <= 0.0) {
    return;
  }
  let keep = exp(-seconds / control.x);
  let dv = (bodyOffsets[2u * k + 1u].xyz + (impulse.xyz - applied.xyz * seconds) * applied.w) * keep;
  let dx = (bodyOffsets[2u * k].xyz + dv * seconds) * keep;
  bodyOffsets[2u * k] = vec4f(dx, 0.0);
  bodyOffsets[2u * k + 1u] = vec4f(dv, 0.0);
}
