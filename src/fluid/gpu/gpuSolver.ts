import { RigidBody, writeBodySamples, type BodyForce, type RigidBodyState } from '../bodies';
import { Emitter } from '../emitters';
import { SceneError } from '../sceneSchema';
import { openFaceMask, respawnDims, respawnVelocity, type OpenDomain } from '../recycle';
import {
  ESCAPE_RECOUNT_SECONDS,
  FluidUnstableError,
  SAFETY_NET_RESTITUTION,
  type FluidSetup,
} from '../cpuSolver';
import { kineticEnergy, type FluidSnapshot } from '../diagnostics';
import { CellSort, GridGeometry } from '../grid';
import { SphKernels } from '../kernels';
import { nextSubStep, setupSpacing, type FluidParams } from '../params';
import type { Box } from '../../core/box';
import { FIRE } from '../relaxation';
import { GpuBitonicSort, GpuCountingSort, type GpuSort, type SortMethod } from './cellSorts';
import type { GpuContext } from './context';
import { encodeDispatch, workgroupGrid, type Dispatch } from './dispatch';
import { createKernels, type ComputeKernel } from './kernels';
import { EMITTER, MAX_GPU_BODIES, RELAX_STATE, SIM_PARAMS, writeStruct } from './layout';
import { GpuPrefixScan } from './prefixScan';
import {
  BODY_STATS_BYTES,
  BufferReader,
  parseStats,
  STATS_BYTES,
  StatsRing,
  type StepStats,
} from './readback';
import { SOLVER_PASS_NAMES } from './shaderSources';
import {
  BODY_OFFSET_BYTES,
  BODY_OFFSET_INPUT_BYTES,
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

export { MAX_GPU_BODIES };

/** Emitters per solver on the GPU (the emit pass loops over them per particle). */
export const MAX_GPU_EMITTERS = 8;

/** The solver's own passes (the diffuse ones belong to GpuDiffuse). */
const PASSES = SOLVER_PASS_NAMES;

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

  /** Rigid bodies, as on the CPU; their samples are placed on the CPU and uploaded every step. */
  readonly bodies: RigidBody[];
  readonly integrateBodies: boolean;
  readonly open: OpenDomain | null;
  readonly emitters: Emitter[];
  /**
   * Whether every submission copies the step statistics into the read-back ring (tools, tests,
   * advance()). A game loop sets it false and calls requestStats() before a tick's last step, so
   * each tick maps at most one buffer however many sub-steps it runs.
   */
  statsEveryStep = true;
  private statsRequested = false;
  private averageRestart = false;
  /** Particles the emitters asked for so far (what stats[5] should reach when every sink held enough). */
  emitRequested = 0;
  private readonly spacing: number;
  private readonly emitterData: ArrayBuffer;
  /** Each emitter's first point in emitterDisks. */
  private readonly emitterDiskStarts: number[];
  private readonly emitDispatch: Dispatch | null;
  private readonly walls: Box;
  private readonly bodySort: CellSort;
  private readonly bodyWorld: Float32Array;
  private readonly bodyMotion: Float32Array;
  private readonly bodyUpload: Float32Array<ArrayBuffer>;
  private readonly bodyBounds = new Float32Array(4 * MAX_GPU_BODIES);
  private readonly bodyDispatches: Dispatch[];
  /** In-flight offsets (setBodyOffsetInputs): applied to the samples once in use, advanced on request. */
  private offsetApplyDispatch: Dispatch | null = null;
  private offsetAdvanceDispatch: Dispatch | null = null;
  private bodyOffsetsOn = false;
  private offsetAdvanceRequested = false;
  private readonly offsetInputScratch = new Float32Array((BODY_OFFSET_INPUT_BYTES / 4) * MAX_GPU_BODIES);
  /** Workgroups of every per-particle pass (2D beyond the per-dimension limit). */
  private readonly particleGrid: [number, number];
  private readonly device: GPUDevice;
  private readonly sort: GpuSort;
  private readonly scan: GpuPrefixScan;
  private readonly afterSort: Dispatch[];
  private readonly integrateDispatch: Dispatch;
  private readonly neighbourDispatch: Dispatch;
  private readonly statsRing: StatsRing;
  private readonly reader: BufferReader;
  private readonly dtScratch = new Float32Array(2);
  private relaxing = false;
  private relaxDispatches: Dispatch[] = [];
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
    this.kernels = new SphKernels(setup.params.smoothingRadius, setup.params.densityKernelScale);
    this.grid = new GridGeometry(setup.domain.min, setup.domain.max, setup.params.smoothingRadius);
    this.count = setup.positions.length / 4;
    this.boundaryCount = setup.boundary.length / 4;
    const max = GpuSolver.maxParticles(device.limits, sort);
    if (this.count > max)
      throw new RangeError(`${this.count} particles exceed this device's limit of ${max} (${sort} sort)`);
    const binding = Math.min(device.limits.maxStorageBufferBindingSize, device.limits.maxBufferSize);
    if (4 * (this.grid.cellCount + 1) > binding)
      throw new RangeError(`${this.grid.cellCount} grid cells exceed this device's buffer limit`);

    const spacing = setupSpacing(setup);
    this.bodies = (setup.bodies ?? []).map((body) => new RigidBody(body, spacing, setup.params));
    if (this.bodies.length > MAX_GPU_BODIES)
      throw new RangeError(
        `${this.bodies.length} bodies exceed the GPU solver's ${MAX_GPU_BODIES} per solver`,
      );
    this.integrateBodies = setup.integrateBodies ?? true;
    this.walls = setup.walls ?? setup.domain;
    this.open = setup.open ?? null;
    this.emitters = (setup.emitters ?? []).map((e) => new Emitter(e, spacing));
    if (this.emitters.length > MAX_GPU_EMITTERS)
      throw new RangeError(`${this.emitters.length} emitters exceed the GPU solver's ${MAX_GPU_EMITTERS}`);
    this.emitters.forEach((e, k) => {
      if (!e.sink)
        throw new SceneError(
          `emitters[${k}].sink`,
          'the GPU solver takes emitted particles from a sink box: give one',
        );
    });
    this.spacing = spacing;
    const samples = this.bodies.reduce((sum, body) => sum + body.sampleCount, 0);
    this.bodySort = new CellSort(this.grid, samples);
    this.bodyWorld = new Float32Array(4 * samples);
    this.bodyMotion = new Float32Array(4 * samples);
    this.bodyUpload = new Float32Array(12 * samples);
    this.particleGrid = workgroupGrid(this.count / WORKGROUP_SIZE, maxDim);
    const diskPoints = this.emitters.reduce((sum, e) => sum + e.disk.length, 0);
    const b = createSolverBuffers(
      device,
      setup,
      this.grid,
      { bodies: this.bodies.length, samples, partialGroups: this.particleGrid[0] * this.particleGrid[1] },
      { count: this.emitters.length, diskPoints },
    );
    this.buffers = b;
    this.emitterData = new ArrayBuffer(EMITTER.size * Math.max(1, this.emitters.length));
    this.emitterDiskStarts = [];
    let diskStart = 0;
    for (const e of this.emitters) {
      this.emitterDiskStarts.push(diskStart);
      diskStart += e.disk.length;
    }
    if (diskPoints > 0) {
      const disks = new Float32Array(4 * diskPoints);
      let at = 0;
      for (const e of this.emitters) for (const p of e.disk) disks.set([...p, 0], 4 * at++);
      device.queue.writeBuffer(b.emitterDisks, 0, disks);
    }
    this.writeParams();
    this.scan = new GpuPrefixScan(device, k, b.cellStarts, this.grid.cellCount + 1, maxDim, 'GpuSolver.scan');
    this.sort =
      sort === 'counting'
        ? new GpuCountingSort(device, k, b, this.scan, this.count, maxDim)
        : new GpuBitonicSort(device, k, b, this.scan, this.count, maxDim);
    const dispatch = (kernel: ComputeKernel): Dispatch => ({
      pipeline: kernel.pipeline,
      bindGroup: kernel.bind(b),
      grid: this.particleGrid,
    });
    const withBodies = this.bodies.length > 0 ? [dispatch(k.bodyForces)] : [];
    this.afterSort = [
      dispatch(k.reorder),
      dispatch(k.density),
      dispatch(k.forces),
      ...withBodies,
      dispatch(k.stepStats),
    ];
    this.bodyDispatches =
      this.bodies.length > 0
        ? [
            {
              pipeline: k.bodyForceReduce.pipeline,
              bindGroup: k.bodyForceReduce.bind({ ...b, bodyResults: b.stats }),
              grid: [this.bodies.length, 1],
            },
          ]
        : [];
    if (this.bodies.length > 0) {
      this.offsetApplyDispatch = {
        pipeline: k.bodyOffsetApply.pipeline,
        bindGroup: k.bodyOffsetApply.bind(b),
        grid: workgroupGrid(samples / WORKGROUP_SIZE, maxDim),
      };
      this.offsetAdvanceDispatch = {
        pipeline: k.bodyOffsetAdvance.pipeline,
        bindGroup: k.bodyOffsetAdvance.bind({ ...b, bodyResults: b.stats }),
        grid: [1, 1],
      };
    }
    this.relaxDispatches = [
      dispatch(k.relaxSums),
      { pipeline: k.relaxState.pipeline, bindGroup: k.relaxState.bind(b), grid: [1, 1] },
      dispatch(k.relaxSteer),
    ];
    this.integrateDispatch = dispatch(k.integrate);
    this.emitDispatch = this.emitters.length > 0 ? dispatch(k.emit) : null;
    this.neighbourDispatch = dispatch(k.neighbourCount);
    this.statsRing = new StatsRing(device, 3, this.bodies.length);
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
      densityCoefficient: kn.densityCoefficient,
      gravity: p.gravity,
      // As CpuSolver: the spiky gradient times the lattice correction (1 when a scene predates it).
      pressureGradientCoefficient: kn.spikyGradientCoefficient * (p.pressureGradientCorrection ?? 1),
      particleMass: p.particleMass,
      restDensity: p.restDensity,
      stiffness: p.stiffness,
      viscosity: p.viscosity,
      viscosityLaplacianCoefficient: kn.viscosityLaplacianCoefficient,
      timeStep: p.timeStep ?? 0,
      stepEndTime: this.time,
      escapeRecountSeconds: ESCAPE_RECOUNT_SECONDS,
      restitution: SAFETY_NET_RESTITUTION,
      bodyCount: this.bodies.length,
      openFaces: this.open ? openFaceMask(this.open.faces) : 0,
      emitterCount: this.emitters.length,
      respawnMin: this.open?.respawn.min ?? [0, 0, 0],
      respawnDims: this.open ? respawnDims(this.open.respawn, this.spacing) : [1, 1, 1],
      spacing: this.spacing,
      respawnVelocity: respawnVelocity(p.gravity, this.spacing),
      // Every workgroup of the dispatched grid writes a partial, the surplus ones of a 2D grid too.
      bodyPartialCount: this.particleGrid[0] * this.particleGrid[1],
      artificialViscosityFactor:
        2 *
        p.particleMass *
        p.artificialViscosity *
        Math.sqrt(p.stiffness) *
        kn.h *
        kn.spikyGradientCoefficient,
      noSlip: p.wallSlip === 'no-slip' ? 1 : 0,
      boundaryPressureCoefficient:
        kn.spikyGradientCoefficient *
        (p.pressureGradientCorrection ?? 1) *
        (p.boundaryPressureCorrection ?? 1),
      bodyPressureCoefficient:
        kn.spikyGradientCoefficient * (p.pressureGradientCorrection ?? 1) * (p.bodyPressureCorrection ?? 1),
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

  /**
   * The bodies' impulses (Σ F·dt, Σ τ·dt, Σ dt in the stats) start again from zero at the next
   * step: a game tick calls it before its first sub-step, so the read-back holds the tick's mean.
   */
  beginForceAverage(): void {
    this.averageRestart = true;
  }

  private encodeForces(encoder: GPUCommandEncoder): void {
    encoder.clearBuffer(this.buffers.stats, 0, 8); // the maxima; escape and NaN counters accumulate
    encoder.clearBuffer(this.buffers.stats, 24, 4); // the largest density
    if (this.averageRestart) {
      for (let k = 0; k < this.bodies.length; k++)
        encoder.clearBuffer(this.buffers.stats, STATS_BYTES + BODY_STATS_BYTES * k + 32, 32);
      this.averageRestart = false;
    }
    this.forcesStep = this.stepCount;
    if (this.bodies.length > 0) this.uploadBodySamples();
    this.sort.encode(encoder);
    const pass = encoder.beginComputePass({ label: 'GpuSolver.forces' });
    if (this.bodyOffsetsOn && this.offsetApplyDispatch) encodeDispatch(pass, this.offsetApplyDispatch);
    for (const d of this.afterSort) encodeDispatch(pass, d);
    for (const d of this.bodyDispatches) encodeDispatch(pass, d);
    pass.end();
  }

  /** Body samples at the bodies' current poses, sorted by cell on the CPU (a few thousand), uploaded. */
  private uploadBodySamples(): void {
    const offset = writeBodySamples(this.bodies, this.bodyWorld, this.bodyMotion);
    this.bodySort.sort(this.bodyWorld, offset);
    const order = this.bodySort.order;
    const up = this.bodyUpload;
    for (let s = 0; s < offset; s++) {
      const o = order[s];
      const body = this.bodies[this.bodyMotion[4 * o + 3]];
      for (let a = 0; a < 4; a++) {
        up[12 * s + a] = this.bodyWorld[4 * o + a];
        up[12 * s + 4 + a] = this.bodyMotion[4 * o + a];
      }
      for (let a = 0; a < 3; a++) up[12 * s + 8 + a] = this.bodyWorld[4 * o + a] - body.position[a];
      up[12 * s + 11] = 0;
    }
    this.device.queue.writeBuffer(this.buffers.bodySamples, 0, up);
    this.bodies.forEach((body, k) => {
      // A spacing of room for the body's in-flight offset (millimetres).
      this.bodyBounds.set(
        [...body.position, body.extent + this.params.smoothingRadius + this.spacing],
        4 * k,
      );
    });
    this.device.queue.writeBuffer(this.buffers.bodyBounds, 0, this.bodyBounds);
    const starts = this.bodySort.cellStarts;
    this.device.queue.writeBuffer(
      this.buffers.bodyCellStarts,
      0,
      starts.buffer,
      starts.byteOffset,
      starts.byteLength,
    );
  }

  /** This step's emitter states (on, disks to emit and where), as CpuSolver.runEmitters schedules them. */
  private writeEmitters(dt: number): void {
    const time = this.time + dt;
    this.emitters.forEach((e, k) => {
      const { on, disks, firstOffset } = e.schedule(dt, time);
      const emitCount = disks * e.disk.length;
      this.emitRequested += emitCount;
      e.emitted += emitCount;
      const one = writeStruct(EMITTER, {
        position: e.position,
        radius: e.radius,
        direction: e.direction,
        speed: e.speed,
        sinkMin: e.sink!.min,
        pistonLength: e.pistonLength,
        sinkMax: e.sink!.max,
        diskStart: this.emitterDiskStarts[k],
        diskCount: e.disk.length,
        emitCount,
        isOn: on ? 1 : 0,
        firstOffset,
        spacing: this.spacing,
      });
      new Uint8Array(this.emitterData).set(new Uint8Array(one), k * EMITTER.size);
    });
    this.device.queue.writeBuffer(this.buffers.emitters, 0, this.emitterData);
  }

  /**
   * In-flight offsets (game/water/coupling.ts, InFlightOffsets, on the GPU): from now on each
   * body's samples are moved by its offset, and `inputs` (one per body) say what its owner applies
   * in the coming game tick: the force (N) and torque (N·m), 1/mass, the world inverse inertia where
   * its spin is in flight too (a box), and whether to start again from zero (the body is out of
   * reach). The tick's last step, marked by requestBodyOffsetAdvance(), advances the offsets from
   * the tick's fluid impulse, on the GPU: the CPU never reads them back.
   */
  setBodyOffsetInputs(
    inputs: readonly {
      applied: readonly number[];
      appliedTorque: readonly number[];
      inverseMass: number;
      inverseInertia?: readonly number[];
      reset: boolean;
    }[],
    seconds: number,
  ): void {
    this.bodyOffsetsOn = true;
    const data = this.offsetInputScratch;
    const stride = BODY_OFFSET_INPUT_BYTES / 4;
    inputs.forEach((input, k) => {
      const inverse = input.inverseInertia;
      data.set([input.applied[0], input.applied[1], input.applied[2], input.inverseMass], stride * k);
      data.set([seconds, input.reset ? 1 : 0, inverse ? 1 : 0, 0], stride * k + 4);
      data.set([input.appliedTorque[0], input.appliedTorque[1], input.appliedTorque[2], 0], stride * k + 8);
      for (let row = 0; row < 3; row++)
        data.set(
          inverse ? [inverse[3 * row], inverse[3 * row + 1], inverse[3 * row + 2], 0] : [0, 0, 0, 0],
          stride * k + 12 + 4 * row,
        );
    });
    this.device.queue.writeBuffer(this.buffers.bodyOffsetInputs, 0, data, 0, stride * this.bodies.length);
  }

  /** The next step ends a game tick: it advances the in-flight offsets (setBodyOffsetInputs). */
  requestBodyOffsetAdvance(): void {
    this.offsetAdvanceRequested = true;
  }

  /**
   * The fluid's kinetic energy per kilogram, ½·mean(|v|²) (J/kg), from a read-back of the
   * velocities alone (resolves after all submitted work; the game never waits on it).
   */
  async readKineticEnergyPerKg(): Promise<number> {
    const b = this.buffers;
    const [raw] = await this.reader.read([
      { buffer: this.forcesCurrent ? b.sortedVelocities : b.velocities, size: 16 * this.count },
    ]);
    return (
      kineticEnergy({ count: this.count, velocities: new Float32Array(raw) }, 1) / Math.max(1, this.count)
    );
  }

  /** Each body's in-flight offset: dx, dv, dθ and dω (tests; a read-back the game never waits on). */
  async readBodyOffsets(): Promise<
    { position: number[]; velocity: number[]; rotation: number[]; spin: number[] }[]
  > {
    const [raw] = await this.reader.read([
      { buffer: this.buffers.bodyOffsets, size: BODY_OFFSET_BYTES * this.bodies.length },
    ]);
    const f = new Float32Array(raw);
    const stride = BODY_OFFSET_BYTES / 4;
    const vec = (k: number, i: number) => [
      f[stride * k + 4 * i],
      f[stride * k + 4 * i + 1],
      f[stride * k + 4 * i + 2],
    ];
    return this.bodies.map((_, k) => ({
      position: vec(k, 0),
      velocity: vec(k, 1),
      rotation: vec(k, 2),
      spin: vec(k, 3),
    }));
  }

  /** The game's tick: the body's pose and velocity from its own physics (Havok). */
  setBodyState(k: number, state: RigidBodyState): void {
    this.bodies[k].setState(state);
    this.forcesCurrent = false;
  }

  /**
   * The fluid's force and torque on each body, from the latest read-back: the step
   * `latestStats.step`, one or two steps old in advance(), older if the caller never waits.
   * Zero before the first read-back resolves.
   */
  bodyForces(): BodyForce[] {
    const s = this.statsRing.latest;
    return this.bodies.map((_, k) => ({
      force: [...(s?.bodies[k]?.force ?? [0, 0, 0])],
      torque: [...(s?.bodies[k]?.torque ?? [0, 0, 0])],
      contacts: s?.bodies[k]?.contacts ?? 0,
    }));
  }

  /** The next submission copies the step statistics (and the bodies' forces) into the read-back ring. */
  requestStats(): void {
    this.statsRequested = true;
  }

  /** Resolves once at most `count` read-backs are in flight (tests that need the newest forces). */
  awaitStats(count = 0): Promise<void> {
    return this.statsRing.drainTo(count);
  }

  /** Read-backs mapped and not yet resolved. */
  get statsInFlight(): number {
    return this.statsRing.inFlight;
  }

  private submit(encoder: GPUCommandEncoder): void {
    const wanted = this.statsEveryStep || this.statsRequested;
    this.statsRequested = false;
    const slot = wanted ? this.statsRing.record(encoder, this.buffers.stats) : null;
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

  /**
   * Relaxes the fluid toward a minimum of its energy from the next step on (FIRE, relaxation.ts:
   * CpuSolver.relaxation): for a pool at rest before play, never in a run. Turned on, FIRE starts
   * from its first α.
   */
  setRelaxing(on: boolean): void {
    if (on === this.relaxing) return;
    this.relaxing = on;
    if (on)
      this.device.queue.writeBuffer(
        this.buffers.fireState,
        0,
        writeStruct(RELAX_STATE, { alpha: FIRE.alphaStart, keep: 1, toward: 0, stepsSinceStop: 0, stops: 0 }),
      );
  }

  /** One step, recorded and submitted without waiting. `dt` absent: fixed timeStep, else the adaptive one, at most `limit`. */
  step(dt?: number, limit = Infinity): number {
    const chosen = dt ?? Math.min(this.params.timeStep ?? this.stableTimeStep(), limit);
    this.dtScratch[0] = chosen;
    this.dtScratch[1] = this.time + chosen; // stepEndTime, the next field
    this.device.queue.writeBuffer(this.buffers.params, SIM_PARAMS.offsets.timeStep, this.dtScratch);
    const encoder = this.device.createCommandEncoder({ label: 'GpuSolver.step' });
    if (!this.forcesCurrent) this.encodeForces(encoder);
    if (this.emitDispatch) {
      this.writeEmitters(chosen);
      encoder.clearBuffer(this.buffers.emitterClaims);
    }
    const pass = encoder.beginComputePass({ label: 'GpuSolver.integrate' });
    if (this.relaxing) for (const d of this.relaxDispatches) encodeDispatch(pass, d);
    encodeDispatch(pass, this.integrateDispatch);
    if (this.emitDispatch) encodeDispatch(pass, this.emitDispatch);
    if (this.offsetAdvanceRequested && this.offsetAdvanceDispatch)
      encodeDispatch(pass, this.offsetAdvanceDispatch);
    this.offsetAdvanceRequested = false;
    pass.end();
    encoder.copyBufferToBuffer(this.buffers.sortedIds, 0, this.buffers.ids, 0, this.buffers.ids.size);
    this.submit(encoder);
    this.forcesCurrent = false;
    if (this.integrateBodies && this.bodies.length > 0) {
      // Headless: free bodies move under gravity and the latest fluid force read back.
      const forces = this.bodyForces();
      this.bodies.forEach((body, k) => {
        for (let a = 0; a < 3; a++) {
          body.force[a] = forces[k].force[a];
          body.torque[a] = forces[k].torque[a];
        }
        body.integrate(chosen, this.params.gravity, this.walls);
      });
    }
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
      const dt = nextSubStep(this.params.timeStep ?? this.stableTimeStep(), remaining);
      this.step(dt);
      remaining -= dt;
      steps++;
      await this.statsRing.drainTo(1);
      const s = this.statsRing.latest;
      if (s && s.nonFinite > 0) throw new FluidUnstableError(s.step, s.nonFinite);
    }
    return steps;
  }

  /** Waits for every submitted step, then reads the stats once more so latestStats is current (tests, benchmarks). */
  async finish(): Promise<void> {
    await this.statsRing.drainTo(0);
    const encoder = this.device.createCommandEncoder({ label: 'GpuSolver.finish' });
    this.submit(encoder);
    await this.statsRing.drainTo(0);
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
      { buffer: b.stats, size: STATS_BYTES + BODY_STATS_BYTES * this.bodies.length },
    ]);
    return {
      count: n,
      positions: new Float32Array(pos),
      velocities: new Float32Array(vel),
      densities: new Float32Array(rho),
      pressures: new Float32Array(p),
      accelerations: new Float32Array(acc),
      ids: new Uint32Array(ids),
      cellStarts: new Uint32Array(starts),
      stats: { ...parseStats(stats, this.stepCount, this.bodies.length), landedAt: performance.now() },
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
