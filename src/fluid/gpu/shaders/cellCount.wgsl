// Counting sort, pass 1 (Hoetzlein 2014): each particle's cell, and its rank within the
// cell from the value atomicAdd returns. The ranks make the later scatter collision-free.
// The order of ranks within a cell depends on thread scheduling, so unlike the CPU's
// stable sort the slot order inside a cell is not deterministic (neighbour sets are).

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> positions: array<vec4f>;
@group(0) @binding(2) var<storage, read_write> particleCells: array<u32>;
@group(0) @binding(3) var<storage, read_write> particleRanks: array<u32>;
@group(0) @binding(4) var<storage, read_write> cellCounts: array<atomic<u32>>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn cellCount(thread: Thread) {
  let i = threadIndex(thread);
  if (i >= params.count) {
    return;
  }
  let cell = cellIndex(cellCoords(positions[i].xyz, params), params);
  particleCells[i] = cell;
  particleRanks[i] = atomicAdd(&cellCounts[cell], 1u);
}
