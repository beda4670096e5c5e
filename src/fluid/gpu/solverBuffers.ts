import type { FluidSetup } from '../cpuSolver';
import { CellSort, gather, type GridGeometry } from '../grid';
import { BODY_STATS_BYTES, STATS_BYTES } from './readback';
import { EMITTER, MAX_GPU_BODIES, RELAX_STATE, SIM_PARAMS } from './layout';

/**
 * The solver's GPU memory, structure of arrays as on the CPU: vec4 per particle for
 * positions, velocities, accelerations; f32 densities, pressures; u32 ids. `sorted*` are the
 * reorder targets the density and force passes read; integrate writes back into
 * positions/velocities (in sorted slot order, like the CPU's swapped arrays).
 */
export interface SolverBuffers {
  params: GPUBuffer;
  positions: GPUBuffer;
  velocities: GPUBuffer;
  ids: GPUBuffer;
  sortedPositions: GPUBuffer;
  sortedVelocities: GPUBuffer;
  sortedIds: GPUBuffer;
  accelerations: GPUBuffer;
  densities: GPUBuffer;
  pressures: GPUBuffer;
  order: GPUBuffer;
  cellCounts: GPUBuffer;
  cellStarts: GPUBuffer;
  boundary: GPUBuffer;
  boundaryCellStarts: GPUBuffer;
  neighbourCounts: GPUBuffer;
  /** Step statistics (16 bytes), then (force, torque) as two vec4 per body: one read-back brings both. */
  stats: GPUBuffer;
  /** Body samples sorted by cell, 3 vec4 each: (x, y, z, Ψ), (v + ω × r, body index), (r, 0); written every step. */
  bodySamples: GPUBuffer;
  bodyCellStarts: GPUBuffer;
  /** Per workgroup of the bodyForces pass and per body: (force, torque). */
  bodyPartials: GPUBuffer;
  /** Uniform: each body's centre and reach (extent + h + d: room for its offset), 16 × vec4. */
  bodyBounds: GPUBuffer;
  /** Per body: its in-flight offset (dx, 0), (dv, 0), (dθ, 0), (dω, 0), which bodyOffsetApply adds to its samples. */
  bodyOffsets: GPUBuffer;
  /**
   * Per body, written each game tick: (force its owner applies, 1/m), (offset time constant, reset,
   * spin), (torque it applies, 0), its world inverse inertia's rows.
   */
  bodyOffsetInputs: GPUBuffer;
  /** One Emitter struct per emitter, written every step; their disk offsets; their claim counters. */
  emitters: GPUBuffer;
  emitterDisks: GPUBuffer;
  emitterClaims: GPUBuffer;
  /** Relaxing (FIRE): relaxSums' (Σ a·v, Σ v², Σ a²) per particle workgroup, and FIRE's RelaxState. */
  relaxPartials: GPUBuffer;
  fireState: GPUBuffer;
}

/** What the solver's bodies need in buffers. */
export interface BodyBufferSizes {
  bodies: number;
  samples: number;
  partialGroups: number;
}

/** Bytes per fluid particle of SolverBuffers plus the counting sort's cells and ranks. */
export const GPU_BYTES_PER_PARTICLE = 5 * 16 + 8 * 4;

/** Creates and fills every buffer; the boundary is sorted by cell once, on the CPU (it never moves). */
export function createSolverBuffers(
  device: GPUDevice,
  setup: FluidSetup,
  grid: GridGeometry,
  bodies: BodyBufferSizes = { bodies: 0, samples: 0, partialGroups: 0 },
  emitters: { count: number; diskPoints: number } = { count: 0, diskPoints: 0 },
): SolverBuffers {
  const n = setup.positions.length / 4;
  const cells = grid.cellCount + 1;
  // GPUBufferUsage is read here, not at module scope: in Node it exists only after createNodeGpu().
  const storage = GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_SRC | GPUBufferUsage.COPY_DST;
  const make = (name: string, size: number, usage = storage): GPUBuffer =>
    device.createBuffer({ label: `GpuSolver.${name}`, size: Math.max(16, Math.ceil(size / 4) * 4), usage });
  const b: SolverBuffers = {
    params: make('params', SIM_PARAMS.size, GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST),
    positions: make('positions', 16 * n),
    velocities: make('velocities', 16 * n),
    ids: make('ids', 4 * n),
    sortedPositions: make('sortedPositions', 16 * n),
    sortedVelocities: make('sortedVelocities', 16 * n),
    sortedIds: make('sortedIds', 4 * n),
    accelerations: make('accelerations', 16 * n),
    densities: make('densities', 4 * n),
    pressures: make('pressures', 4 * n),
    order: make('order', 4 * n),
    cellCounts: make('cellCounts', 4 * cells),
    cellStarts: make('cellStarts', 4 * cells),
    boundary: make('boundary', setup.boundary.length * 4),
    boundaryCellStarts: make('boundaryCellStarts', 4 * cells),
    neighbourCounts: make('neighbourCounts', 4 * n),
    stats: make('stats', STATS_BYTES + BODY_STATS_BYTES * bodies.bodies),
    bodySamples: make('bodySamples', 48 * bodies.samples),
    bodyCellStarts: make('bodyCellStarts', 4 * cells),
    bodyPartials: make('bodyPartials', 32 * bodies.bodies * bodies.partialGroups),
    bodyBounds: make('bodyBounds', 16 * MAX_GPU_BODIES, GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST),
    bodyOffsets: make('bodyOffsets', BODY_OFFSET_BYTES * bodies.bodies),
    bodyOffsetInputs: make('bodyOffsetInputs', BODY_OFFSET_INPUT_BYTES * bodies.bodies),
    emitters: make('emitters', EMITTER.size * emitters.count),
    emitterDisks: make('emitterDisks', 16 * emitters.diskPoints),
    emitterClaims: make('emitterClaims', 4 * emitters.count),
    // Exactly one vec4 per workgroup of the particle grid: relaxState sums arrayLength of them.
    relaxPartials: device.createBuffer({
      label: 'GpuSolver.relaxPartials',
      size: 16 * Math.max(1, bodies.partialGroups),
      usage: storage,
    }),
    fireState: make('fireState', RELAX_STATE.size),
  };
  const q = device.queue;
  q.writeBuffer(b.positions, 0, new Float32Array(setup.positions));
  if (setup.velocities) q.writeBuffer(b.velocities, 0, new Float32Array(setup.velocities));
  q.writeBuffer(
    b.ids,
    0,
    Uint32Array.from({ length: n }, (_, i) => i),
  );
  const boundaryCount = setup.boundary.length / 4;
  if (boundaryCount > 0) {
    const sort = new CellSort(grid, boundaryCount);
    sort.sort(setup.boundary, boundaryCount);
    const sorted = new Float32Array(setup.boundary.length);
    gather(setup.boundary, sorted, sort.order, boundaryCount, 4);
    q.writeBuffer(b.boundary, 0, sorted);
    q.writeBuffer(b.boundaryCellStarts, 0, new Uint32Array(sort.cellStarts));
  }
  return b;
}

export function destroySolverBuffers(b: SolverBuffers): void {
  for (const buffer of Object.values(b)) buffer.destroy();
}

/** Total bytes, for reports. */
export function solverBufferBytes(b: SolverBuffers): number {
  return Object.values(b).reduce((sum, buffer) => sum + buffer.size, 0);
}

/** A body's in-flight offset on the GPU: dx, dv, dθ, dω (vec4 each). */
export const BODY_OFFSET_BYTES = 64;
/** What the game writes per body each tick for its offset: six vec4 (bodyOffsetAdvance.wgsl). */
export const BODY_OFFSET_INPUT_BYTES = 96;
