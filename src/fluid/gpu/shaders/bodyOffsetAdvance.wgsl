// The in-flight offsets after a game tick (InFlightOffsets.advance in game/water/coupling.ts),
// one thread per body, dispatched after the tick's last step: from the tick's fluid impulse
// (bodyForceReduce's sums since beginForceAverage: sum F dt, sum tau dt, sum dt) and the force and
// torque the owner applies in the same tick,
//   dv = (dv + (sum F dt - F_applied sum dt) / m) keep,   dx = (dx + dv sum dt) keep,
// and, for a body whose spin is in flight too (a box), through its world inverse inertia,
//   domega = (domega + Iinv (sum tau dt - tau_applied sum dt)) keep,   dtheta = (dtheta + domega sum dt) keep,
// with keep = exp(-sum dt / T). A body out of the fluid's reach starts again from zero.

@group(0) @binding(0) var<storage, read> bodyResults: array<vec4f>;
// Per body: (F_applied, 1/m), (T in s, reset when > 0.5, spin when > 0.5, 0), (tau_applied, 0),
// then the world inverse inertia's three rows (row, 0).
@group(0) @binding(1) var<storage, read> bodyOffsetInputs: array<vec4f>;
// Per body: (dx, 0), (dv, 0), (dtheta, 0), (domega, 0).
@group(0) @binding(2) var<storage, read_write> bodyOffsets: array<vec4f>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn bodyOffsetAdvance(@builtin(global_invocation_id) gid: vec3u) {
  let k = gid.x;
  if (k >= arrayLength(&bodyOffsetInputs) / 6u) {
    return;
  }
  let applied = bodyOffsetInputs[6u * k];
  let control = bodyOffsetInputs[6u * k + 1u];
  if (control.y > 0.5) {
    for (var i = 0u; i < 4u; i++) {
      bodyOffsets[4u * k + i] = vec4f(0.0);
    }
    return;
  }
  // bodyResults[0..1] are the step statistics; body k's impulses are its third and fourth vec4.
  let impulse = bodyResults[2u + 4u * k + 2u];
  let seconds = impulse.w;
  if (seconds <= 0.0) {
    return;
  }
  let keep = exp(-seconds / control.x);
  let dv = (bodyOffsets[4u * k + 1u].xyz + (impulse.xyz - applied.xyz * seconds) * applied.w) * keep;
  let dx = (bodyOffsets[4u * k].xyz + dv * seconds) * keep;
  bodyOffsets[4u * k] = vec4f(dx, 0.0);
  bodyOffsets[4u * k + 1u] = vec4f(dv, 0.0);
  if (control.z < 0.5) {
    return;
  }
  let angular = bodyResults[2u + 4u * k + 3u].xyz - bodyOffsetInputs[6u * k + 2u].xyz * seconds;
  let spin = vec3f(
    dot(bodyOffsetInputs[6u * k + 3u].xyz, angular),
    dot(bodyOffsetInputs[6u * k + 4u].xyz, angular),
    dot(bodyOffsetInputs[6u * k + 5u].xyz, angular),
  );
  let domega = (bodyOffsets[4u * k + 3u].xyz + spin) * keep;
  let dtheta = (bodyOffsets[4u * k + 2u].xyz + domega * seconds) * keep;
  bodyOffsets[4u * k + 2u] = vec4f(dtheta, 0.0);
  bodyOffsets[4u * k + 3u] = vec4f(domega, 0.0);
}
