/**
 * Workgroup grids: a 1D count above maxComputeWorkgroupsPerDimension (65,535 by default, i.e.
 * 4.2 M threads at 64 per group) becomes (x, y) with x·y ≥ groups; shaders flatten it back
 * (common.wgsl threadIndex, workgroupIndex) and guard the surplus. This removes the seed's 65,535 cap.
 */
export function workgroupGrid(groups: number, maxPerDimension: number): [number, number] {
  const total = Math.max(1, Math.ceil(groups));
  if (total <= maxPerDimension) return [total, 1];
  const y = Math.ceil(total / maxPerDimension);
  if (y > maxPerDimension) throw new RangeError(`${total} workgroups exceed a 2D dispatch`);
  return [Math.ceil(total / y), y];
}

/** A pipeline, its bind group and its grid: one recorded dispatch. */
export interface Dispatch {
  pipeline: GPUComputePipeline;
  bindGroup: GPUBindGroup;
  grid: [number, number];
}

export function encodeDispatch(pass: GPUComputePassEncoder, d: Dispatch): void {
  pass.setPipeline(d.pipeline);
  pass.setBindGroup(0, d.bindGroup);
  pass.dispatchWorkgroups(d.grid[0], d.grid[1]);
}
