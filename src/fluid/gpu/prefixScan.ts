import { encodeDispatch, workgroupGrid, type Dispatch } from './dispatch';
import type { ComputeKernel } from './kernels';
import { SCAN_LEVEL, writeStruct } from './layout';

/** Values one scanBlocks workgroup scans (256 threads × 2). */
export const SCAN_BLOCK = 512;

/**
 * Exclusive prefix sum, in place, of the first `length` u32 of a buffer, for any length:
 * level 0 scans blocks of 512 and writes block totals; level 1 scans those totals, and so on
 * until one block remains (three levels reach 134 M cells); then each level adds its scanned
 * totals back, top down. Buffers and bind groups are made once here; encode() only records.
 *
 * Worked example (block of 4 for brevity): [3 1 2 0 | 4 1] → blocks [0 3 4 6 | 0 4], totals
 * [6 5] → scanned [0 6] → add back → [0 3 4 6 | 6 10].
 */
export class GpuPrefixScan {
  readonly levels: number;
  private readonly dispatchesUp: Dispatch[] = [];
  private readonly dispatchesDown: Dispatch[] = [];
  private readonly buffers: GPUBuffer[] = [];

  constructor(
    device: GPUDevice,
    kernels: { scanBlocks: ComputeKernel; scanAddBlockSums: ComputeKernel },
    data: GPUBuffer,
    readonly length: number,
    maxPerDimension: number,
    owner = 'GpuPrefixScan',
  ) {
    let levelData = data;
    let levelLength = length;
    let level = 0;
    for (;;) {
      const blocks = Math.ceil(levelLength / SCAN_BLOCK);
      const blockSums = device.createBuffer({
        label: `${owner}.blockSums${level}`,
        size: 4 * Math.max(blocks, 1),
        usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_SRC,
      });
      const uniform = device.createBuffer({
        label: `${owner}.level${level}`,
        size: SCAN_LEVEL.size,
        usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST,
      });
      device.queue.writeBuffer(uniform, 0, writeStruct(SCAN_LEVEL, { length: levelLength }));
      this.buffers.push(blockSums, uniform);
      const grid = workgroupGrid(blocks, maxPerDimension);
      const resources = { level: uniform, data: levelData, blockSums };
      this.dispatchesUp.push({
        pipeline: kernels.scanBlocks.pipeline,
        bindGroup: kernels.scanBlocks.bind(resources, `${owner}.scanBlocks${level}`),
        grid,
      });
      if (blocks > 1) {
        this.dispatchesDown.unshift({
          pipeline: kernels.scanAddBlockSums.pipeline,
          bindGroup: kernels.scanAddBlockSums.bind(resources, `${owner}.scanAddBlockSums${level}`),
          grid,
        });
      }
      level++;
      if (blocks <= 1) break;
      levelData = blockSums;
      levelLength = blocks;
    }
    this.levels = level;
  }

  /** Records the scan into a compute pass (dispatches are ordered; each sees the previous one's writes). */
  encode(pass: GPUComputePassEncoder): void {
    for (const d of this.dispatchesUp) encodeDispatch(pass, d);
    for (const d of this.dispatchesDown) encodeDispatch(pass, d);
  }

  dispose(): void {
    for (const b of this.buffers) b.destroy();
    this.buffers.length = 0;
  }
}
