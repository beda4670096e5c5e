// The adaptive time step's inputs (CpuSolver.stableTimeStep): max |v|^2 and max |a|^2 over
// all particles, reduced per workgroup in shared memory, then one atomicMax per workgroup; and the
// largest density (stats[6]) for the pools' watchdog (a density error that keeps growing).
// Non-negative f32 values order like their bit patterns as u32, so atomicMax on the bits
// is a float max (Inf, from a blown-up state, wins). Read back asynchronously by the CPU.

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> sortedVelocities: array<vec4f>;
@group(0) @binding(2) var<storage, read> accelerations: array<vec4f>;
@group(0) @binding(3) var<storage, read_write> stats: array<atomic<u32>>;
@group(0) @binding(4) var<storage, read> densities: array<f32>;

// Bit patterns of |v|^2 and |a|^2: the reduction runs on u32, the order being the same.
var<workgroup> speeds: array<u32, WORKGROUP_SIZE>;
var<workgroup> accels: array<u32, WORKGROUP_SIZE>;
var<workgroup> rhos: array<u32, WORKGROUP_SIZE>;

const INF_BITS: u32 = 0x7f800000u;

// NaN would lose every comparison as a float; count it (and Inf) as Inf so the step limit notices.
fn orderedBits(x: f32) -> u32 {
  return select(bitcast<u32>(x), INF_BITS, isNonFinite(x));
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn stepStats(thread: Thread) {
  let i = threadIndex(thread);
  var v2 = 0u;
  var a2 = 0u;
  var rho = 0u;
  if (i < params.count) {
    let v = sortedVelocities[i].xyz;
    let a = accelerations[i].xyz;
    v2 = orderedBits(dot(v, v));
    a2 = orderedBits(dot(a, a));
    rho = orderedBits(max(densities[i], 0.0));
  }
  speeds[thread.lid] = v2;
  accels[thread.lid] = a2;
  rhos[thread.lid] = rho;
  workgroupBarrier();
  for (var stride = WORKGROUP_SIZE / 2u; stride > 0u; stride = stride >> 1u) {
    if (thread.lid < stride) {
      speeds[thread.lid] = max(speeds[thread.lid], speeds[thread.lid + stride]);
      accels[thread.lid] = max(accels[thread.lid], accels[thread.lid + stride]);
      rhos[thread.lid] = max(rhos[thread.lid], rhos[thread.lid + stride]);
    }
    workgroupBarrier();
  }
  if (thread.lid == 0u) {
    atomicMax(&stats[0], speeds[0]);
    atomicMax(&stats[1], accels[0]);
    atomicMax(&stats[6], rhos[0]);
  }
}
