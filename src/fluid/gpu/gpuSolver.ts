import { FluidUnstableError, SAFETY_NET_RESTITUTION, type FluidSetup } from '../cpuSolver';
import type { FluidSnapshot } from '../diagnostics';
import { GridGeometry } from '../grid';
import { SphKernels } from '../kernels';
import type { FluidParams } from '../params';
import type { Box } from '../vec';
import { GpuBitonicSort, GpuCountingSort, type GpuSort, type SortMethod } from './cellSorts';
import type { GpuContext } from './context';
import { encodeDispatch, workgroupGrid, type Dispatch } from './dispatch';
import { createKernels, type ComputeKernel } from './kernels';
import { SIM_PARAMS, writeStruct } from './layout';
import { GpuPrefixScan } from './prefixScan';
import { BufferReader, StatsRing, type StepStats } from './readback';
import { PASS_NAMES } from './shaderSources';
import {
  createSolverBuffers,
  destroySolverBuffers,
  solverBufferBytes,
  type SolverBuffers,
} from './solverBuffers';

export interface GpuSolverOptions {
  /** Neighbour-grid sort: counting sort (default, O(n + cells)) or the seed's bitonic sort. */
  sort?: SortMethod;
  /** Caps workgroups per dispatch dimension below the device's (tests: forces the 2D dispatch path). */
  maxWorkgroupsPerDimension?: number;
}

/** A read-back of the solver's current state, in slot order; `ids` maps slots to original particles. */
export interface GpuFluidState extends FluidSnapshot {
  accelerations: Float32Array;
  ids: Uint32Array;
  /** Fluid cell starts of the last sort (cellCount + 1 values). */
  cellStarts: Uint32Array;
  stats: StepStats;
}

const WORKGROUP_SIZE = 64;

/** The solver uses every pass there is. */
const PASSES = PASS_NAMES;

/**
 * The CPU reference's SPH (CpuSolver) in WGSL, resident on the GPU. Passes of one step:
 *   sort (counting: cellCount → scan → scatter; or bitonic: bitonicKeys → bitonicStep × stages
 *   → findCellRanges → scan) → reorder → density → forces → stepStats → integrate.
 * A step is one queue submission: dt goes in with queue.writeBuffer, nothing waits for the GPU.
 * The adaptive dt needs v_max and a_max: stepStats reduces them on the GPU and a StatsRing reads
 * them back asynchronously, so stableTimeStep() uses the latest state read back (1–2 steps
 * old in advance(), older in a game loop that never waits). Read-backs are for tests and probes.
 * Every buffer, pipeline and bind group is made in create(); step() only records commands.
 */
export class GpuSolver {
  readonly params: FluidParams;
  readonly domain: Box;
  readonly kernels: SphKernels;
  readonly grid: GridGeometry;
  readonly count: number;
  readonly boundaryCount: number;
  readonly sortMethod: SortMethod;
  readonly buffers: SolverBuffers;

  time = 0;
  stepCount = 0;
  lastTimeStep = 0;

  private readonly device: GPUDevice;
  private readonly sort: GpuSort;
  private readonly scan: GpuPrefixScan;
  private readonly afterSort: Dispatch[];
  private readonly integrateDispatch: Dispatch;
  private readonly neighbourDispatch: Dispatch;
  private readonly statsRing: StatsRing;
  private readonly reader: BufferReader;
  private readonly dtScratch = new Float32Array(1);
  private forcesCurrent = false;
  /** stepCount when the forces (and the stats maxima) were last computed. */
  private forcesStep = 0;
  private disposed = false;

  /** Largest particle count the device's limits allow: the vec4 arrays (16 B each) are the largest bindings; bitonic also pads its 8-byte keys to a power of two. */
  static maxParticles(limits: GPUSupportedLimits, sort: SortMethod = 'counting'): number {
    const binding = Math.min(limits.maxStorageBufferBindingSize, limits.maxBufferSize);
    const byVec4 = Math.floor(binding / 16);
    if (sort === 'counting') return byVec4;
    return Math.min(byVec4, 2 ** Math.floor(Math.log2(binding / 8)));
  }

  static async create(
    ctx: GpuContext,
    setup: FluidSetup,
    options: GpuSolverOptions = {},
  ): Promise<GpuSolver> {
    const kernels = await createKernels(ctx.device, ctx.shaders, PASSES, 'GpuSolver');
    const deviceMax = ctx.device.limits.maxComputeWorkgroupsPerDimension;
    const maxDim = Math.min(deviceMax, options.maxWorkgroupsPerDimension ?? deviceMax);
    return new GpuSolver(ctx.device, kernels, setup, options.sort ?? 'counting', maxDim);
  }

  private constructor(
    device: GPUDevice,
    k: Record<(typeof PASSES)[number], ComputeKernel>,
    setup: FluidSetup,
    sort: SortMethod,
    maxDim: number,
  ) {
    this.device = device;
    this.params = setup.params;
    this.domain = setup.domain;
    this.sortMethod = sort;
    this.kernels = new SphKernels(setup.params.smoothingRadius);
    this.grid = new GridGeometry(setup.domain.min, setup.domain.max, setup.params.smoothingRadius);
    this.count = setup.positions.length / 4;
    this.boundaryCount = setup.boundary.length / 4;
    const max = GpuSolver.maxParticles(device.limits, sort);
    if (this.count > max)
      throw new RangeError(`${this.count} particles exceed this device's limit of ${max} (${sort} sort)`);
    const binding = Math.min(device.limits.maxStorageBufferBindingSize, device.limits.maxBufferSize);
    if (4 * (this.grid.cellCount + 1) > binding)
      throw new RangeError(`${this.grid.cellCount} grid cells exceed this device's buffer limit`);

    const b = createSolverBuffers(device, setup, this.grid);
    this.buffers = b;
    this.writeParams();
    this.scan = new GpuPrefixScan(device, k, b.cellStarts, this.grid.cellCount + 1, maxDim, 'GpuSolver.scan');
    this.sort =
      sort === 'counting'
        ? new GpuCountingSort(device, k, b, this.scan, this.count, maxDim)
        : new GpuBitonicSort(device, k, b, this.scan, this.count, maxDim);
    const grid = workgroupGrid(this.count / WORKGROUP_SIZE, maxDim);
    const dispatch = (kernel: ComputeKernel): Dispatch => ({
      pipeline: kernel.pipeline,
      bindGroup: kernel.bind(b),
      grid,
    });
    this.afterSort = [dispatch(k.reorder), dispatch(k.density), dispatch(k.forces), dispatch(k.stepStats)];
    this.integrateDispatch = dispatch(k.integrate);
    this.neighbourDispatch = dispatch(k.neighbourCount);
    this.statsRing = new StatsRing(device);
    this.reader = new BufferReader(device, 'GpuSolver');
  }

  private writeParams(): void {
    const p = this.params;
    const kn = this.kernels;
    const data = writeStruct(SIM_PARAMS, {
      count: this.count,
      boundaryCount: this.boundaryCount,
      cellCount: this.grid.cellCount,
      clampNegativePressure: p.clampNegativePressure ? 1 : 0,
      gridDims: this.grid.dims,
      cellSize: this.grid.cellSize,
      gridOrigin: this.grid.origin,
      h: kn.h,
      h2: kn.h2,
      domainMin: this.domain.min,
      domainMax: this.domain.max,
      poly6Coefficient: kn.poly6Coefficient,
      gravity: p.gravity,
      // As CpuSolver: the spiky gradient times the lattice correction (1 when a scene predates it).
      pressureGradientCoefficient: kn.spikyGradientCoefficient * (p.pressureGradientCorrection ?? 1),
      particleMass: p.particleMass,
      restDensity: p.restDensity,
      stiffness: p.stiffness,
      viscosity: p.viscosity,
      viscosityLaplacianCoefficient: kn.viscosityLaplacianCoefficient,
      timeStep: p.timeStep ?? 0,
      restitution: SAFETY_NET_RESTITUTION,
    });
    this.device.queue.writeBuffer(this.buffers.params, 0, data);
  }

  isReady(): boolean {
    return !this.disposed;
  }

  /** Speed of sound c = √k. */
  get speedOfSound(): number {
    return Math.sqrt(this.params.stiffness);
  }

  /** The latest step statistics read back (null before the first read resolves). */
  get latestStats(): StepStats | null {
    return this.statsRing.latest;
  }

  /** Bytes of GPU memory this solver holds (without the bitonic keys and scan levels). */
  get memoryBytes(): number {
    return solverBufferBytes(this.buffers);
  }

  private encodeForces(encoder: GPUCommandEncoder): void {
    encoder.clearBuffer(this.buffers.stats, 0, 8); // the maxima; escape and NaN counters accumulate
    this.forcesStep = this.stepCount;
    this.sort.encode(encoder);
    const pass = encoder.beginComputePass({ label: 'GpuSolver.forces' });
    for (const d of this.afterSort) encodeDispatch(pass, d);
    pass.end();
  }

  private submit(encoder: GPUCommandEncoder): void {
    const slot = this.statsRing.record(encoder, this.buffers.stats);
    this.device.queue.submit([encoder.finish()]);
    if (slot) this.statsRing.map(slot, this.forcesStep);
  }

  /** Neighbour sort and reorder only, as CpuSolver.sortParticles (benchmarks time the two sorts with it). */
  sortParticles(): void {
    const encoder = this.device.createCommandEncoder({ label: 'GpuSolver.sortParticles' });
    this.sort.encode(encoder);
    const pass = encoder.beginComputePass({ label: 'GpuSolver.reorder' });
    encodeDispatch(pass, this.afterSort[0]);
    pass.end();
    this.device.queue.submit([encoder.finish()]);
    this.forcesCurrent = false; // sorted* are current, densities are not: step() sorts again
  }

  /** Sort, densities and accelerations for the current positions (what step() does before integrating). */
  updateForces(): void {
    const encoder = this.device.createCommandEncoder({ label: 'GpuSolver.updateForces' });
    this.encodeForces(encoder);
    this.submit(encoder);
    this.forcesCurrent = true;
  }

  /**
   * The CPU's stable step (acoustic CFL, force and viscous limits, capped at maxTimeStep) from
   * the latest v_max and a_max read back; v = a = 0 before the first read resolves.
   */
  stableTimeStep(): number {
    const { smoothingRadius: h, cflFactor, restDensity, viscosity, maxTimeStep } = this.params;
    const s = this.statsRing.latest;
    const maxSpeed = s?.maxSpeed ?? 0;
    const maxAcceleration = s?.maxAcceleration ?? 0;
    let dt = Math.min(maxTimeStep, (cflFactor * h) / (this.speedOfSound + maxSpeed));
    if (maxAcceleration > 0) dt = Math.min(dt, 0.25 * Math.sqrt(h / maxAcceleration));
    if (viscosity > 0) dt = Math.min(dt, (0.125 * restDensity * h * h) / viscosity);
    return dt;
  }

  /** One step, recorded and submitted without waiting. `dt` absent: fixed timeStep, else the adaptive one, at most `limit`. */
  step(dt?: number, limit = Infinity): number {
    const chosen = dt ?? Math.min(this.params.timeStep ?? this.stableTimeStep(), limit);
    this.dtScratch[0] = chosen;
    this.device.queue.writeBuffer(this.buffers.params, SIM_PARAMS.offsets.timeStep, this.dtScratch);
    const encoder = this.device.createCommandEncoder({ label: 'GpuSolver.step' });
    if (!this.forcesCurrent) this.encodeForces(encoder);
    const pass = encoder.beginComputePass({ label: 'GpuSolver.integrate' });
    encodeDispatch(pass, this.integrateDispatch);
    pass.end();
    encoder.copyBufferToBuffer(this.buffers.sortedIds, 0, this.buffers.ids, 0, this.buffers.ids.size);
    this.submit(encoder);
    this.forcesCurrent = false;
    this.time += chosen;
    this.stepCount++;
    this.lastTimeStep = chosen;
    return chosen;
  }

  /**
   * Advances by `duration` seconds in sub-steps, split at the end as CpuSolver.advance does.
   * Keeps at most one step's statistics in flight, so the adaptive dt is at most two steps
   * late; throws FluidUnstableError once a non-finite value has been read back.
   */
  async advance(duration: number): Promise<number> {
    let remaining = duration;
    let steps = 0;
    while (remaining > duration * 1e-9) {
      let dt = this.params.timeStep ?? this.stableTimeStep();
      if (dt >= remaining) dt = remaining;
      else if (dt * 1.5 > remaining) dt = remaining / 2;
      this.step(dt);
      remaining -= dt;
      steps++;
      await this.statsRing.settle(1);
      const s = this.statsRing.latest;
      if (s && s.nonFinite > 0) throw new FluidUnstableError(s.step, s.nonFinite);
    }
    return steps;
  }

  /** Waits for every submitted step, then reads the stats once more so latestStats is current (tests, benchmarks). */
  async finish(): Promise<void> {
    await this.statsRing.settle(0);
    const encoder = this.device.createCommandEncoder({ label: 'GpuSolver.finish' });
    this.submit(encoder);
    await this.statsRing.settle(0);
    await this.device.queue.onSubmittedWorkDone();
  }

  /**
   * Reads the current state back (asynchronous; resolves after all submitted work). After
   * updateForces() that is the sorted state with its densities and accelerations, as on the
   * CPU; after step() the integrated positions and velocities (densities are then a step old).
   */
  async readState(): Promise<GpuFluidState> {
    const b = this.buffers;
    const n = this.count;
    const current = this.forcesCurrent;
    const [pos, vel, rho, p, acc, ids, starts, stats] = await this.reader.read([
      { buffer: current ? b.sortedPositions : b.positions, size: 16 * n },
      { buffer: current ? b.sortedVelocities : b.velocities, size: 16 * n },
      { buffer: b.densities, size: 4 * n },
      { buffer: b.pressures, size: 4 * n },
      { buffer: b.accelerations, size: 16 * n },
      { buffer: current ? b.sortedIds : b.ids, size: 4 * n },
      { buffer: b.cellStarts, size: 4 * (this.grid.cellCount + 1) },
      { buffer: b.stats, size: 16 },
    ]);
    const u = new Uint32Array(stats);
    const f = new Float32Array(stats);
    return {
      count: n,
      positions: new Float32Array(pos),
      velocities: new Float32Array(vel),
      densities: new Float32Array(rho),
      pressures: new Float32Array(p),
      accelerations: new Float32Array(acc),
      ids: new Uint32Array(ids),
      cellStarts: new Uint32Array(starts),
      stats: {
        step: this.stepCount,
        maxSpeed: Math.sqrt(f[0]),
        maxAcceleration: Math.sqrt(f[1]),
        escaped: u[2],
        nonFinite: u[3],
      },
    };
  }

  /** Fluid neighbours within h of each slot (itself included) and the slots' ids; runs updateForces() first when needed. */
  async readNeighbourCounts(): Promise<{ counts: Uint32Array; ids: Uint32Array }> {
    if (!this.forcesCurrent) this.updateForces();
    const encoder = this.device.createCommandEncoder({ label: 'GpuSolver.neighbourCount' });
    const pass = encoder.beginComputePass({ label: 'GpuSolver.neighbourCount' });
    encodeDispatch(pass, this.neighbourDispatch);
    pass.end();
    this.device.queue.submit([encoder.finish()]);
    const n = this.count;
    const [counts, ids] = await this.reader.read([
      { buffer: this.buffers.neighbourCounts, size: 4 * n },
      { buffer: this.buffers.sortedIds, size: 4 * n },
    ]);
    return { counts: new Uint32Array(counts), ids: new Uint32Array(ids) };
  }

  /** The permutation of the last sort (order[slot] = index before the sort), for tests. */
  async readOrder(): Promise<Uint32Array> {
    const [order] = await this.reader.read([{ buffer: this.buffers.order, size: 4 * this.count }]);
    return new Uint32Array(order);
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.sort.dispose();
    this.scan.dispose();
    this.statsRing.dispose();
    this.reader.dispose();
    destroySolverBuffers(this.buffers);
  }
}
