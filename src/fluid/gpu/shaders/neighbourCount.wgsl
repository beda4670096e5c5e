// Probe, not part of a step: fluid neighbours of each sorted slot within h, itself included
// (CpuSolver.neighbourCounts), for tests and the benchmark's mean neighbour count.

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> sortedPositions: array<vec4f>;
@group(0) @binding(2) var<storage, read> cellStarts: array<u32>;
@group(0) @binding(3) var<storage, read_write> neighbourCounts: array<u32>;

#include neighbourWalk.wgsl

// Slot i, and how many fluid slots lie within h of it (visitRow counts them).
var<private> xi: vec3f;
var<private> count: u32;

@compute @workgroup_size(WORKGROUP_SIZE)
fn neighbourCount(thread: Thread) {
  let i = threadIndex(thread);
  if (i >= params.count) {
    return;
  }
  xi = sortedPositions[i].xyz;
  walkNeighbourRows(xi);
  neighbourCounts[i] = count;
}

// One x-row of cells: its fluid slots within h.
fn visitRow(first: u32, end: u32) {
  for (var j = cellStarts[first]; j < cellStarts[end]; j++) {
    let d = xi - sortedPositions[j].xyz;
    if (dot(d, d) < params.h2) {
      count++;
    }
  }
}
