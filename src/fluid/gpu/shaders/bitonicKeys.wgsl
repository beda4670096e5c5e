// Bitonic sort, pass 1 (the seed's method): one (cell, index) key per particle, padded to a
// power of two with (0xffffffff, slot) so the padding sorts to the end.

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<uniform> stage: BitonicStage;
@group(0) @binding(2) var<storage, read> positions: array<vec4f>;
@group(0) @binding(3) var<storage, read_write> sortKeys: array<vec2u>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn bitonicKeys(thread: Thread) {
  let slot = threadIndex(thread);
  if (slot >= 2u * stage.pairCount) {
    return;
  }
  if (slot < params.count) {
    sortKeys[slot] = vec2u(cellIndex(cellCoords(positions[slot].xyz, params), params), slot);
  } else {
    sortKeys[slot] = vec2u(0xffffffffu, slot);
  }
}
