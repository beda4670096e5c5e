// Bitonic sort, last pass: finds where each cell's run of sorted keys starts and ends and
// stores the run length as a count, so the same prefix scan as the counting sort turns it
// into dense cellStarts (the density and force passes read one format). The first slot of
// a run adds -start and the last adds end + 1; the two commute, so atomics give end - start.
// Also writes the permutation order[slot] = original index for reorder.wgsl.

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> sortKeys: array<vec2u>;
@group(0) @binding(2) var<storage, read_write> cellCounts: array<atomic<u32>>;
@group(0) @binding(3) var<storage, read_write> order: array<u32>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn findCellRanges(thread: Thread) {
  let slot = threadIndex(thread);
  let n = params.count;
  if (slot >= n) {
    return;
  }
  let key = sortKeys[slot];
  order[slot] = key.y;
  if (slot == 0u || sortKeys[slot - 1u].x != key.x) {
    atomicAdd(&cellCounts[key.x], 0u - slot);
  }
  if (slot == n - 1u || sortKeys[slot + 1u].x != key.x) {
    atomicAdd(&cellCounts[key.x], slot + 1u);
  }
}
