// Counting sort, pass 3: particle i goes to slot cellStarts[cell] + rank. Writes the
// permutation `order` (order[slot] = old index, as CellSort.order); reorder.wgsl then
// gathers every attribute through it, shared with the bitonic sort.

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> particleCells: array<u32>;
@group(0) @binding(2) var<storage, read> particleRanks: array<u32>;
@group(0) @binding(3) var<storage, read> cellStarts: array<u32>;
@group(0) @binding(4) var<storage, read_write> order: array<u32>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn scatter(thread: Thread) {
  let i = threadIndex(thread);
  if (i >= params.count) {
    return;
  }
  order[cellStarts[particleCells[i]] + particleRanks[i]] = i;
}
