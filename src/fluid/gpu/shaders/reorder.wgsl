// Reorder: gathers positions, velocities and ids into sorted order, so the particles of a
// cell (and of a neighbourhood row) are adjacent in memory for the density and force passes.

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> order: array<u32>;
@group(0) @binding(2) var<storage, read> positions: array<vec4f>;
@group(0) @binding(3) var<storage, read> velocities: array<vec4f>;
@group(0) @binding(4) var<storage, read> ids: array<u32>;
@group(0) @binding(5) var<storage, read_write> sortedPositions: array<vec4f>;
@group(0) @binding(6) var<storage, read_write> sortedVelocities: array<vec4f>;
@group(0) @binding(7) var<storage, read_write> sortedIds: array<u32>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn reorder(thread: Thread) {
  let slot = threadIndex(thread);
  if (slot >= params.count) {
    return;
  }
  let oldIndex = order[slot];
  sortedPositions[slot] = positions[oldIndex];
  sortedVelocities[slot] = velocities[oldIndex];
  sortedIds[slot] = ids[oldIndex];
}
