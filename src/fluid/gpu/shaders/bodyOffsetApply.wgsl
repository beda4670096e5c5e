// Each body's samples, uploaded at the pose the body's owner (the game's Havok) gave, moved by the
// body's in-flight offset: the motion that the fluid's impulses not yet applied by the owner add
// (game/water/coupling.ts, InFlightOffsets). Positions move by dx and turn by dtheta about the
// body's centre (to first order: dtheta x r, r the sample's arm), velocities by dv + domega x r.
// Runs after every upload, before density. The samples stay in the cells the CPU sorted them into:
// an offset is millimetres, against cells of h.

@group(0) @binding(0) var<storage, read_write> bodySamples: array<vec4f>;
// Per body: (dx, 0), (dv, 0), (dtheta, 0), (domega, 0).
@group(0) @binding(1) var<storage, read> bodyOffsets: array<vec4f>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn bodyOffsetApply(thread: Thread) {
  let s = threadIndex(thread);
  if (s >= arrayLength(&bodySamples) / 3u) {
    return;
  }
  let sample = bodySamples[3u * s];
  let motion = bodySamples[3u * s + 1u];
  let arm = bodySamples[3u * s + 2u];
  let k = u32(motion.w);
  let turn = cross(bodyOffsets[4u * k + 2u].xyz, arm.xyz);
  bodySamples[3u * s] = vec4f(sample.xyz + bodyOffsets[4u * k].xyz + turn, sample.w);
  bodySamples[3u * s + 1u] = vec4f(
    motion.xyz + bodyOffsets[4u * k + 1u].xyz + cross(bodyOffsets[4u * k + 3u].xyz, arm.xyz),
    motion.w,
  );
  bodySamples[3u * s + 2u] = vec4f(arm.xyz + turn, arm.w);
}
