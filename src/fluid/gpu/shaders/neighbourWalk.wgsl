// The 3x3x3 neighbourhood walk, shared by the passes that sum over neighbours (`#include
// neighbourWalk.wgsl`, expanded by shaderSources.ts). A pass that includes it declares `params`
// and defines
//   fn visitRow(first: u32, end: u32)
// which reads its own cell-start arrays from index first to end: cellStarts[first] up to
// cellStarts[end] are the row's fluid slots (boundaryCellStarts, bodyCellStarts likewise).
// WGSL has no closures, so visitRow's inputs and sums live in the pass's var<private>
// (per invocation, zero at its start). WGSL lets visitRow be declared after its caller.

// Lower and upper corner of the 3x3x3 neighbourhood, clipped to the grid.
fn neighbourLo(c: vec3u) -> vec3u {
  return select(c - 1u, vec3u(0u), c == vec3u(0u));
}

fn neighbourHi(c: vec3u, sp: SimParams) -> vec3u {
  return min(c + 1u, sp.gridDims - 1u);
}

// Since x varies fastest in cellIndex, each (y, z) row of the neighbourhood is one contiguous
// range of sorted slots: the 9 rows are visited in z, then y order, the order the sums are added in.
fn walkNeighbourRows(p: vec3f) {
  let c = cellCoords(p, params);
  let lo = neighbourLo(c);
  let hi = neighbourHi(c, params);
  for (var z = lo.z; z <= hi.z; z++) {
    for (var y = lo.y; y <= hi.y; y++) {
      let rowBase = params.gridDims.x * (y + params.gridDims.y * z);
      visitRow(rowBase + lo.x, rowBase + hi.x + 1u);
    }
  }
}
