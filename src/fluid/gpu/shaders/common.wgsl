// Helpers shared by every pass (no entry point). The structs (SimParams, ScanLevel,
// BitonicStage) are generated from layout.ts and prepended before this file.

// Threads per workgroup of the per-particle passes; dispatch.ts uses the same number.
const WORKGROUP_SIZE: u32 = 64u;

// The builtins a pass's entry point takes, as its one parameter `thread: Thread`, so that
// each pass does not list them again.
struct Thread {
  @builtin(workgroup_id) wid: vec3u,
  @builtin(num_workgroups) nwg: vec3u,
  @builtin(local_invocation_index) lid: u32,
}

// Workgroup counts above maxComputeWorkgroupsPerDimension (65,535) are dispatched as a
// 2D grid (x, y); this flattens it back to one workgroup index.
fn workgroupIndex(t: Thread) -> u32 {
  return t.wid.x + t.wid.y * t.nwg.x;
}

// The thread's index in the whole dispatch, for a pass of WORKGROUP_SIZE threads per workgroup.
fn threadIndex(t: Thread) -> u32 {
  return workgroupIndex(t) * WORKGROUP_SIZE + t.lid;
}

// Cell coordinates of a point, clamped to the grid like GridGeometry.axisCell: points on
// or past a wall fall in the edge cell.
fn cellCoords(p: vec3f, sp: SimParams) -> vec3u {
  let c = vec3i(floor((p - sp.gridOrigin) / sp.cellSize));
  return vec3u(clamp(c, vec3i(0), vec3i(sp.gridDims) - 1));
}

// Linear cell index x + nx (y + ny z), as GridGeometry.cellIndexOf.
fn cellIndex(c: vec3u, sp: SimParams) -> u32 {
  return c.x + sp.gridDims.x * (c.y + sp.gridDims.y * c.z);
}

// Inf and NaN have every exponent bit set; WGSL has no isnan, and x != x may be folded away.
fn isNonFinite(x: f32) -> bool {
  return (bitcast<u32>(x) & 0x7f800000u) == 0x7f800000u;
}
