import { dragShare, type DiffuseCounts, type DiffuseParams } from '../diffuse/diffuseParams';
import type { Vec3 } from '../../core/vec';
import type { GpuContext } from './context';
import { encodeDispatch, workgroupGrid, type Dispatch } from './dispatch';
import type { GpuSolver } from './gpuSolver';
import { createKernels, type ComputeKernel } from './kernels';
import { DIFFUSE_PARAMS, writeStruct } from './layout';
import { BufferReader } from './readback';
import { DIFFUSE_PASS_NAMES } from './shaderSources';

const WORKGROUP_SIZE = 64;
/** diffuseCounters: the ring's head (particles ever spawned, u32), then live spray, foam, bubbles. */
const COUNTER_BYTES = 16;
/** Count read-backs in flight at most; a step finding none free records no copy (nothing waits). */
const COUNT_SLOTS = 3;

/** GpuDiffuse's buffers, named as in the WGSL. */
export interface DiffuseBuffers {
  diffuse: GPUBuffer;
  /** vec4 per ring slot: (x, y, z, lifetime left in s). */
  diffusePositions: GPUBuffer;
  /** vec4 per ring slot: (vx, vy, vz, DiffuseKind; 0 = empty). */
  diffuseVelocities: GPUBuffer;
  /** vec4 per fluid particle: outward normal, h·|n|. */
  diffuseNormals: GPUBuffer;
  diffuseCounters: GPUBuffer;
}

function parseCounts(bytes: ArrayBuffer): DiffuseCounts {
  const u = new Uint32Array(bytes);
  return { spawned: u[0], spray: u[1], foam: u[2], bubbles: u[3] };
}

/**
 * Spray, foam and bubbles (diffuse/DiffuseParticles, the CPU reference) on the GPU, reading a
 * GpuSolver's buffers after its step: diffuseSurface → diffuseSpawn (an atomic head into the ring
 * buffer) → diffuseAdvect, one submission per step(), nothing awaited. Live counts by kind come
 * back, when asked for (`requestCounts`), through a small ring of mappable buffers one or more
 * steps late (`latestCounts`): unasked, a step maps nothing, so a game tick keeps its one read-back
 * per pool (the coupling's).
 * Everything is made in create(); step() only writes the uniforms and records the passes.
 */
export class GpuDiffuse {
  readonly params: DiffuseParams;
  readonly capacity: number;
  readonly buffers: DiffuseBuffers;
  stepCount = 0;
  /** The newest counts read back (null before the first arrives); `step` is the diffuse step they end. */
  latestCounts: (DiffuseCounts & { step: number }) | null = null;
  /** Whether the next step copies its counts out for a read-back (requestCounts). */
  private countsWanted = false;
  private readonly device: GPUDevice;
  private readonly dispatches: Dispatch[];
  private readonly uniforms = new ArrayBuffer(DIFFUSE_PARAMS.size);
  private readonly freeSlots: GPUBuffer[] = [];
  private readonly allSlots: GPUBuffer[] = [];
  private readonly pending = new Set<Promise<void>>();
  private readonly reader: BufferReader;
  private disposed = false;

  static async create(ctx: GpuContext, solver: GpuSolver, params: DiffuseParams): Promise<GpuDiffuse> {
    const kernels = await createKernels(ctx.device, ctx.shaders, DIFFUSE_PASS_NAMES, 'GpuDiffuse');
    return new GpuDiffuse(ctx.device, solver, params, kernels);
  }

  private constructor(
    device: GPUDevice,
    private readonly solver: GpuSolver,
    params: DiffuseParams,
    k: Record<(typeof DIFFUSE_PASS_NAMES)[number], ComputeKernel>,
  ) {
    this.device = device;
    this.params = params;
    this.capacity = params.capacity;
    const storage = GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_SRC | GPUBufferUsage.COPY_DST;
    const make = (name: string, size: number, usage = storage): GPUBuffer =>
      device.createBuffer({ label: `GpuDiffuse.${name}`, size: Math.max(16, size), usage });
    this.buffers = {
      diffuse: make('diffuse', DIFFUSE_PARAMS.size, GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST),
      diffusePositions: make('diffusePositions', 16 * this.capacity),
      diffuseVelocities: make('diffuseVelocities', 16 * this.capacity),
      diffuseNormals: make('diffuseNormals', 16 * solver.count),
      diffuseCounters: make('diffuseCounters', COUNTER_BYTES),
    };
    for (let s = 0; s < COUNT_SLOTS; s++) {
      const slot = device.createBuffer({
        label: `GpuDiffuse.countsReadback${s}`,
        size: COUNTER_BYTES,
        usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST,
      });
      this.freeSlots.push(slot);
      this.allSlots.push(slot);
    }
    this.reader = new BufferReader(device, 'GpuDiffuse');
    const maxDim = device.limits.maxComputeWorkgroupsPerDimension;
    const fluidGrid = workgroupGrid(solver.count / WORKGROUP_SIZE, maxDim);
    const ringGrid = workgroupGrid(this.capacity / WORKGROUP_SIZE, maxDim);
    const named = { ...solver.buffers, ...this.buffers };
    this.dispatches = [
      { pipeline: k.diffuseSurface.pipeline, bindGroup: k.diffuseSurface.bind(named), grid: fluidGrid },
      { pipeline: k.diffuseSpawn.pipeline, bindGroup: k.diffuseSpawn.bind(named), grid: fluidGrid },
      { pipeline: k.diffuseAdvect.pipeline, bindGroup: k.diffuseAdvect.bind(named), grid: ringGrid },
    ];
  }

  /** One step of `dt` after the solver's step(): spawn, classify, advect, age (DiffuseParticles.step). */
  step(dt: number): void {
    const p = this.params;
    writeStruct(
      DIFFUSE_PARAMS,
      {
        capacity: this.capacity,
        step: this.stepCount >>> 0,
        seed: p.seed >>> 0,
        timeStep: dt,
        trappedAirMin: p.trappedAirMin,
        trappedAirMax: p.trappedAirMax,
        waveCrestMin: p.waveCrestMin,
        waveCrestMax: p.waveCrestMax,
        kineticMin: p.kineticMin,
        kineticMax: p.kineticMax,
        trappedAirRate: p.trappedAirRate,
        waveCrestRate: p.waveCrestRate,
        sprayMaxNeighbours: p.sprayMaxNeighbours,
        bubbleMinNeighbours: p.bubbleMinNeighbours,
        buoyancy: p.buoyancy,
        dragShare: dragShare(p, dt),
        lifetimeMin: p.lifetimeMin,
        lifetimeMax: p.lifetimeMax,
        surfaceThreshold: p.surfaceThreshold,
        crestAlignment: p.crestAlignment,
        spawnRadius: p.spawnRadius,
      },
      this.uniforms,
    );
    this.device.queue.writeBuffer(this.buffers.diffuse, 0, this.uniforms);
    const encoder = this.device.createCommandEncoder({ label: 'GpuDiffuse.step' });
    encoder.clearBuffer(this.buffers.diffuseCounters, 4, 12); // the live counts; the head stays
    const pass = encoder.beginComputePass({ label: 'GpuDiffuse.step' });
    for (const d of this.dispatches) encodeDispatch(pass, d);
    pass.end();
    const slot = this.countsWanted ? (this.freeSlots.pop() ?? null) : null;
    if (slot) this.countsWanted = false;
    if (slot) encoder.copyBufferToBuffer(this.buffers.diffuseCounters, 0, slot, 0, COUNTER_BYTES);
    this.device.queue.submit([encoder.finish()]);
    this.stepCount++;
    if (slot) this.mapCounts(slot, this.stepCount);
  }

  /** Asks the next step to read its counts back (they land in `latestCounts`, never awaited). */
  requestCounts(): void {
    this.countsWanted = true;
  }

  private mapCounts(slot: GPUBuffer, step: number): void {
    const done: Promise<void> = slot
      .mapAsync(GPUMapMode.READ)
      .then(
        () => {
          const counts = parseCounts(slot.getMappedRange().slice(0));
          slot.unmap();
          this.freeSlots.push(slot);
          if (!this.latestCounts || step >= this.latestCounts.step) this.latestCounts = { ...counts, step };
        },
        () => undefined, // destroyed while mapping (dispose)
      )
      .then(() => {
        this.pending.delete(done);
      });
    this.pending.add(done);
  }

  /** Resolves once every count read-back in flight has landed (tests; the game never waits). */
  async awaitCounts(): Promise<void> {
    while (this.pending.size > 0) await Promise.all([...this.pending]);
  }

  /** The counts after every submitted step (tests: waits for the GPU). */
  async readCounts(): Promise<DiffuseCounts> {
    const [bytes] = await this.reader.read([{ buffer: this.buffers.diffuseCounters, size: COUNTER_BYTES }]);
    return parseCounts(bytes);
  }

  /** The ring's state (tests: waits for the GPU). */
  async readParticles(): Promise<{ positions: Float32Array; velocities: Float32Array }> {
    const size = 16 * this.capacity;
    const [positions, velocities] = await this.reader.read([
      { buffer: this.buffers.diffusePositions, size },
      { buffer: this.buffers.diffuseVelocities, size },
    ]);
    return { positions: new Float32Array(positions), velocities: new Float32Array(velocities) };
  }

  /** Writes one particle into `slot` (tests, scripted sources); a later spawn may replace it. */
  place(slot: number, position: Vec3, velocity: Vec3, lifetime: number, kind = 1): void {
    const q = this.device.queue;
    q.writeBuffer(this.buffers.diffusePositions, 16 * slot, new Float32Array([...position, lifetime]));
    q.writeBuffer(this.buffers.diffuseVelocities, 16 * slot, new Float32Array([...velocity, kind]));
  }

  /** The fluid solver whose buffers the passes read. */
  get fluid(): GpuSolver {
    return this.solver;
  }

  /** Bytes of GPU memory this system holds. */
  get memoryBytes(): number {
    return Object.values(this.buffers).reduce((sum, b: GPUBuffer) => sum + b.size, 0);
  }

  isReady(): boolean {
    return !this.disposed;
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.reader.dispose();
    for (const b of this.allSlots) b.destroy();
    for (const b of Object.values(this.buffers) as GPUBuffer[]) b.destroy();
  }
}
