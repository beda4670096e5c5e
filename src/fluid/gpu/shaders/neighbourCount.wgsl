// Probe, not part of a step: fluid neighbours of each sorted slot within h, itself included
// (CpuSolver.neighbourCounts), for tests and the benchmark's mean neighbour count.

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> sortedPositions: array<vec4f>;
@group(0) @binding(2) var<storage, read> cellStarts: array<u32>;
@group(0) @binding(3) var<storage, read_write> neighbourCounts: array<u32>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn neighbourCount(
  @builtin(workgroup_id) wid: vec3u,
  @builtin(num_workgroups) nwg: vec3u,
  @builtin(local_invocation_index) lid: u32,
) {
  let i = flatIndex(wid, nwg, lid, WORKGROUP_SIZE);
  if (i >= params.count) {
    return;
  }
  let xi = sortedPositions[i].xyz;
  let c = cellCoords(xi, params);
  let lo = neighbourLo(c);
  let hi = neighbourHi(c, params);
  var count = 0u;
  for (var z = lo.z; z <= hi.z; z++) {
    for (var y = lo.y; y <= hi.y; y++) {
      let rowBase = params.gridDims.x * (y + params.gridDims.y * z);
      for (var j = cellStarts[rowBase + lo.x]; j < cellStarts[rowBase + hi.x + 1u]; j++) {
        let d = xi - sortedPositions[j].xyz;
        if (dot(d, d) < params.h2) {
          count++;
        }
      }
    }
  }
  neighbourCounts[i] = count;
}
