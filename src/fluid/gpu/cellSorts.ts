import { encodeDispatch, workgroupGrid, type Dispatch } from './dispatch';
import type { ComputeKernel } from './kernels';
import { BITONIC_STAGE, writeStruct } from './layout';
import type { GpuPrefixScan } from './prefixScan';

export type SortMethod = 'counting' | 'bitonic';

/** What either sort reads and writes; both end with dense cellStarts and the permutation order. */
export interface SortBuffers {
  params: GPUBuffer;
  positions: GPUBuffer;
  /** cellCount + 1 atomic counters; the last stays 0 so the scan's last value is n. */
  cellCounts: GPUBuffer;
  /** cellCount + 1 starts: cell c holds sorted slots [cellStarts[c], cellStarts[c + 1]). */
  cellStarts: GPUBuffer;
  /** order[slot] = index in `positions` of the particle that goes to slot. */
  order: GPUBuffer;
}

export interface GpuSort {
  readonly method: SortMethod;
  encode(encoder: GPUCommandEncoder): void;
  dispose(): void;
}

const WORKGROUP_SIZE = 64;

function countsToStarts(
  encoder: GPUCommandEncoder,
  b: SortBuffers,
  scan: GpuPrefixScan,
  label: string,
): void {
  encoder.copyBufferToBuffer(b.cellCounts, 0, b.cellStarts, 0, b.cellCounts.size);
  const pass = encoder.beginComputePass({ label });
  scan.encode(pass);
  pass.end();
}

/**
 * Counting sort by cell (Hoetzlein 2014), O(n + cells): clear the counts; cellCount (cell of
 * each particle, rank from atomicAdd); prefix scan of the counts into starts; scatter
 * (order[start + rank] = i). The GPU twin of CellSort.
 */
export class GpuCountingSort implements GpuSort {
  readonly method = 'counting';
  private readonly particleCells: GPUBuffer;
  private readonly particleRanks: GPUBuffer;
  private readonly count: Dispatch;
  private readonly scatter: Dispatch;

  constructor(
    device: GPUDevice,
    kernels: { cellCount: ComputeKernel; scatter: ComputeKernel },
    private readonly buffers: SortBuffers,
    private readonly scan: GpuPrefixScan,
    particleCount: number,
    maxPerDimension: number,
  ) {
    const make = (label: string): GPUBuffer =>
      device.createBuffer({ label, size: 4 * Math.max(particleCount, 1), usage: GPUBufferUsage.STORAGE });
    this.particleCells = make('GpuCountingSort.particleCells');
    this.particleRanks = make('GpuCountingSort.particleRanks');
    const grid = workgroupGrid(particleCount / WORKGROUP_SIZE, maxPerDimension);
    const named = { ...buffers, particleCells: this.particleCells, particleRanks: this.particleRanks };
    this.count = { pipeline: kernels.cellCount.pipeline, bindGroup: kernels.cellCount.bind(named), grid };
    this.scatter = { pipeline: kernels.scatter.pipeline, bindGroup: kernels.scatter.bind(named), grid };
  }

  encode(encoder: GPUCommandEncoder): void {
    encoder.clearBuffer(this.buffers.cellCounts);
    let pass = encoder.beginComputePass({ label: 'GpuCountingSort.cellCount' });
    encodeDispatch(pass, this.count);
    pass.end();
    countsToStarts(encoder, this.buffers, this.scan, 'GpuCountingSort.scan');
    pass = encoder.beginComputePass({ label: 'GpuCountingSort.scatter' });
    encodeDispatch(pass, this.scatter);
    pass.end();
  }

  dispose(): void {
    this.particleCells.destroy();
    this.particleRanks.destroy();
  }
}

/**
 * Bitonic sort of (cell, index) keys padded to a power of two (the seed's method), kept to
 * compare against counting sort: bitonicKeys; one bitonicStep dispatch per (k, j) stage, each
 * with its own uniform slice (made here, once); findCellRanges, whose run lengths go through
 * the same scan. Every stage is a global pass (no workgroup-memory local sort), as in the seed.
 */
export class GpuBitonicSort implements GpuSort {
  readonly method = 'bitonic';
  readonly paddedCount: number;
  private readonly sortKeys: GPUBuffer;
  private readonly stages: GPUBuffer;
  private readonly keys: Dispatch;
  private readonly steps: Dispatch[] = [];
  private readonly ranges: Dispatch;

  constructor(
    device: GPUDevice,
    kernels: { bitonicKeys: ComputeKernel; bitonicStep: ComputeKernel; findCellRanges: ComputeKernel },
    private readonly buffers: SortBuffers,
    private readonly scan: GpuPrefixScan,
    particleCount: number,
    maxPerDimension: number,
  ) {
    const padded = 2 ** Math.ceil(Math.log2(Math.max(particleCount, 2)));
    this.paddedCount = padded;
    this.sortKeys = device.createBuffer({
      label: 'GpuBitonicSort.sortKeys',
      size: 8 * padded,
      usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_SRC,
    });
    const stride = Math.max(256, device.limits.minUniformBufferOffsetAlignment);
    const stageList: [number, number][] = [];
    for (let k = 2; k <= padded; k *= 2) for (let j = k / 2; j >= 1; j /= 2) stageList.push([k, j]);
    // Slot 0 serves bitonicKeys (only pairCount is read); slots 1.. the stages.
    this.stages = device.createBuffer({
      label: 'GpuBitonicSort.stages',
      size: stride * (stageList.length + 1),
      usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST,
    });
    const data = new ArrayBuffer(stride * (stageList.length + 1));
    const pairCount = padded / 2;
    writeStruct(BITONIC_STAGE, { k: 0, j: 0, pairCount }, data);
    stageList.forEach(([k, j], s) => {
      const slice = writeStruct(BITONIC_STAGE, { k, j, pairCount });
      new Uint8Array(data, stride * (s + 1), BITONIC_STAGE.size).set(new Uint8Array(slice));
    });
    device.queue.writeBuffer(this.stages, 0, data);
    const slice = (s: number): GPUBufferBinding => ({
      buffer: this.stages,
      offset: stride * s,
      size: BITONIC_STAGE.size,
    });
    const named = { ...buffers, sortKeys: this.sortKeys };
    this.keys = {
      pipeline: kernels.bitonicKeys.pipeline,
      bindGroup: kernels.bitonicKeys.bind({ ...named, stage: slice(0) }),
      grid: workgroupGrid(padded / WORKGROUP_SIZE, maxPerDimension),
    };
    const pairGrid = workgroupGrid(pairCount / WORKGROUP_SIZE, maxPerDimension);
    stageList.forEach(([k, j], s) => {
      this.steps.push({
        pipeline: kernels.bitonicStep.pipeline,
        bindGroup: kernels.bitonicStep.bind(
          { ...named, stage: slice(s + 1) },
          `GpuBitonicSort.bitonicStep(k=${k},j=${j})`,
        ),
        grid: pairGrid,
      });
    });
    this.ranges = {
      pipeline: kernels.findCellRanges.pipeline,
      bindGroup: kernels.findCellRanges.bind(named),
      grid: workgroupGrid(particleCount / WORKGROUP_SIZE, maxPerDimension),
    };
  }

  encode(encoder: GPUCommandEncoder): void {
    encoder.clearBuffer(this.buffers.cellCounts);
    const pass = encoder.beginComputePass({ label: 'GpuBitonicSort.sort' });
    encodeDispatch(pass, this.keys);
    for (const d of this.steps) encodeDispatch(pass, d);
    encodeDispatch(pass, this.ranges);
    pass.end();
    countsToStarts(encoder, this.buffers, this.scan, 'GpuBitonicSort.scan');
  }

  dispose(): void {
    this.sortKeys.destroy();
    this.stages.destroy();
  }
}
