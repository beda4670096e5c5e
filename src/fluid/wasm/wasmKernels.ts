import { SPH_WASM_BASE64 } from './generated/sphWasm';

/**
 * The CPU solver's WebAssembly SIMD kernels (assembly/sph.ts, built by `npm run build:wasm`):
 * loading the module, and one instance per solver with its own linear memory.
 *
 * Node and Web Workers may compile synchronously, so there the module is compiled on first use.
 * A page's main thread may not (Chrome refuses synchronous compiles over 4 KB): await
 * loadFluidKernels() before building solvers there; until then solvers use the TypeScript kernels.
 */

/** Which kernels a CpuSolver runs: the TypeScript reference, the WASM SIMD ones, or WASM where it works. */
export type KernelChoice = 'js' | 'wasm' | 'auto';

let compiled: WebAssembly.Module | null = null;
/** Set once a compile failed (no SIMD, or a sync compile refused): 'auto' then stays on TypeScript. */
let failure: string | null = null;

function wasmBytes(): Uint8Array<ArrayBuffer> {
  const text = atob(SPH_WASM_BASE64);
  const bytes = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i++) bytes[i] = text.charCodeAt(i);
  return bytes;
}

/** Whether this engine validates the SIMD module (WebAssembly with fixed-width SIMD). */
export function wasmSimdSupported(): boolean {
  return typeof WebAssembly === 'object' && WebAssembly.validate(wasmBytes());
}

/** Compiles the kernels asynchronously (any thread); resolves true when solvers can use them. */
export async function loadFluidKernels(): Promise<boolean> {
  if (compiled) return true;
  if (!wasmSimdSupported()) {
    failure = 'WebAssembly SIMD is not supported here';
    return false;
  }
  try {
    compiled = await WebAssembly.compile(wasmBytes());
    failure = null;
    return true;
  } catch (e) {
    failure = String(e);
    return false;
  }
}

/**
 * The compiled module, compiling it synchronously on first use where that is allowed (Node, workers);
 * null where it is not available (no SIMD, or a page's main thread before loadFluidKernels()).
 */
export function fluidKernelsModule(): WebAssembly.Module | null {
  if (compiled || failure !== null) return compiled;
  try {
    if (!wasmSimdSupported()) throw new Error('WebAssembly SIMD is not supported here');
    compiled = new WebAssembly.Module(wasmBytes());
  } catch (e) {
    failure = String(e);
  }
  return compiled;
}

/** Why the WASM kernels are not available (null when they are, or were never asked for). */
export function fluidKernelsFailure(): string | null {
  return failure;
}

interface SphExports {
  memory: WebAssembly.Memory;
  setGrid(ox: number, oy: number, oz: number, size: number, nx: number, ny: number, nz: number): void;
  setParticleLayout(
    pos: number,
    vel: number,
    x: number,
    y: number,
    z: number,
    cells: number,
    rho: number,
    p: number,
    acc: number,
    fluidStarts: number,
    boundaryStarts: number,
    bodyStarts: number,
  ): void;
  setBoundaryLayout(aos: number, x: number, y: number, z: number, psi: number, cells: number): void;
  setBodyLayout(x: number, y: number, z: number, psi: number, cells: number): void;
  setLists(
    fluid: number,
    fluidCap: number,
    wall: number,
    wallCap: number,
    body: number,
    bodyCap: number,
  ): void;
  toSoA(aos: number, count: number, x: number, y: number, z: number, w: number): void;
  computeDensities(
    n: number,
    hasBodies: number,
    h: number,
    densityCoefficient: number,
    m: number,
    rho0: number,
    k: number,
    clamp: number,
  ): number;
  setForceParams(
    h: number,
    epsilonH2: number,
    pressureFactor: number,
    artificialFactor: number,
    muViscM: number,
    pressureC: number,
    boundaryCorrection: number,
    wallDragScale: number,
    gx: number,
    gy: number,
    gz: number,
  ): void;
  computeAccelerations(n: number): void;
}

/** Grid geometry as the kernels need it (GridGeometry's fields). */
export interface KernelGrid {
  origin: readonly number[];
  cellSize: number;
  dims: readonly number[];
  cellCount: number;
}

/** The density pass's constants. */
export interface DensityConstants {
  h: number;
  densityCoefficient: number;
  particleMass: number;
  restDensity: number;
  stiffness: number;
  clampNegativePressure: boolean;
}

/** The force pass's constants, as CpuSolver.computeAccelerations combines them. */
export interface ForceConstants {
  h: number;
  epsilonH2: number;
  pressureFactor: number;
  artificialFactor: number;
  muViscM: number;
  pressureC: number;
  boundaryPressureCorrection: number;
  wallDragScale: number;
  gravity: readonly number[];
}

const PAGE = 65536;
const align16 = (bytes: number): number => Math.ceil(bytes / 16) * 16;

/**
 * One solver's kernels: the particle arrays live in the instance's linear memory, laid out once for
 * n particles (the lists at the end, so only they move when one overflows and doubles). Each step
 * copies positions, velocities and cell starts in and ρ, p, accelerations out: ~0.1 ms at 16k
 * particles against ~5 ms of kernels, and the solver's own arrays stay ordinary Float32Arrays.
 */
export class WasmSphKernels {
  private readonly exports: SphExports;
  private readonly n: number;
  private readonly cellCount: number;
  private readonly bodyCapacity: number;
  private readonly at: Record<string, number> = {};
  private listsStart = 0;
  private fluidCapacity: number;
  private boundaryCapacity: number;
  private bodyListCapacity = 1024;
  private buffer: ArrayBuffer | null = null;
  private f32: Float32Array = new Float32Array(0);
  private u32: Uint32Array = new Uint32Array(0);

  constructor(
    module: WebAssembly.Module,
    n: number,
    grid: KernelGrid,
    boundary: Float32Array,
    boundaryCellStarts: Uint32Array,
    bodySampleCapacity: number,
  ) {
    this.exports = new WebAssembly.Instance(module, {}).exports as unknown as SphExports;
    this.n = n;
    this.cellCount = grid.cellCount;
    this.bodyCapacity = bodySampleCapacity;
    const nb = boundary.length / 4;
    this.fluidCapacity = Math.max(1024, 40 * n);
    this.boundaryCapacity = Math.max(1024, 16 * n);
    // Above the module's own data (its initial memory).
    let cursor = this.exports.memory.buffer.byteLength;
    const take = (name: string, bytes: number): void => {
      this.at[name] = cursor;
      cursor += align16(bytes);
    };
    const cells = 4 * (grid.cellCount + 1);
    take('positions', 16 * n);
    take('velocities', 16 * n);
    take('accelerations', 16 * n);
    for (const name of ['xs', 'ys', 'zs']) take(name, 4 * (n + 4));
    take('densities', 4 * n);
    take('pressures', 4 * n);
    take('cellStarts', cells);
    for (const name of ['fluidStarts', 'boundaryStarts', 'bodyStarts']) take(name, 4 * (n + 1));
    take('boundary', 16 * nb);
    for (const name of ['bx', 'by', 'bz', 'bpsi']) take(name, 4 * (nb + 4));
    take('boundaryCellStarts', cells);
    take('bodySamples', 16 * bodySampleCapacity);
    for (const name of ['bodyX', 'bodyY', 'bodyZ', 'bodyPsi']) take(name, 4 * (bodySampleCapacity + 4));
    take('bodyCellStarts', cells);
    this.listsStart = cursor;
    this.layOutLists();

    const e = this.exports;
    const a = this.at;
    e.setGrid(
      grid.origin[0],
      grid.origin[1],
      grid.origin[2],
      grid.cellSize,
      grid.dims[0],
      grid.dims[1],
      grid.dims[2],
    );
    e.setParticleLayout(
      a.positions,
      a.velocities,
      a.xs,
      a.ys,
      a.zs,
      a.cellStarts,
      a.densities,
      a.pressures,
      a.accelerations,
      a.fluidStarts,
      a.boundaryStarts,
      a.bodyStarts,
    );
    e.setBoundaryLayout(a.boundary, a.bx, a.by, a.bz, a.bpsi, a.boundaryCellStarts);
    e.setBodyLayout(a.bodyX, a.bodyY, a.bodyZ, a.bodyPsi, a.bodyCellStarts);
    this.f32.set(boundary, a.boundary / 4);
    this.u32.set(boundaryCellStarts, a.boundaryCellStarts / 4);
    e.toSoA(a.boundary, nb, a.bx, a.by, a.bz, a.bpsi);
    // No body samples until copyBodySamples: empty cells.
    this.u32.fill(0, a.bodyCellStarts / 4, a.bodyCellStarts / 4 + grid.cellCount + 1);
  }

  /** Places the three lists after the fixed arrays (4 entries of padding each), growing memory to fit. */
  private layOutLists(): void {
    const fluid = this.listsStart;
    const wall = fluid + align16(4 * (this.fluidCapacity + 4));
    const body = wall + align16(4 * (this.boundaryCapacity + 4));
    const end = body + align16(4 * (this.bodyListCapacity + 4));
    const memory = this.exports.memory;
    if (end > memory.buffer.byteLength) memory.grow(Math.ceil((end - memory.buffer.byteLength) / PAGE));
    this.at.fluidList = fluid;
    this.at.boundaryList = wall;
    this.at.bodyList = body;
    this.exports.setLists(
      fluid,
      this.fluidCapacity,
      wall,
      this.boundaryCapacity,
      body,
      this.bodyListCapacity,
    );
    this.refreshViews();
  }

  /** Views detach when memory grows: rebuilt then. */
  private refreshViews(): void {
    const buffer = this.exports.memory.buffer;
    if (buffer === this.buffer) return;
    this.buffer = buffer;
    this.f32 = new Float32Array(buffer);
    this.u32 = new Uint32Array(buffer);
  }

  /** Body samples in world space sorted by cell, vec4 (x, y, z, Ψ), and their cell starts. */
  copyBodySamples(samples: Float32Array, count: number, cellStarts: Uint32Array): void {
    const a = this.at;
    if (count > this.bodyCapacity)
      throw new RangeError(`${count} body samples, room for ${this.bodyCapacity}`);
    this.f32.set(samples.subarray(0, 4 * count), a.bodySamples / 4);
    this.u32.set(cellStarts.subarray(0, this.cellCount + 1), a.bodyCellStarts / 4);
    this.exports.toSoA(a.bodySamples, count, a.bodyX, a.bodyY, a.bodyZ, a.bodyPsi);
  }

  /**
   * ρ and p into `densities`, `pressures` and the neighbour lists kept here for computeAccelerations;
   * the body-sample lists are copied into bodyStarts/bodyList (the host's body pass reads them).
   * Returns the body list (it may have grown).
   */
  computeDensities(
    positions: Float32Array,
    velocities: Float32Array,
    cellStarts: Uint32Array,
    hasBodies: boolean,
    c: DensityConstants,
    densities: Float32Array,
    pressures: Float32Array,
    bodyStarts: Uint32Array,
    bodyList: Uint32Array,
  ): Uint32Array {
    const { n, at: a, exports: e } = this;
    this.f32.set(positions, a.positions / 4);
    this.f32.set(velocities, a.velocities / 4);
    this.u32.set(cellStarts, a.cellStarts / 4);
    e.toSoA(a.positions, n, a.xs, a.ys, a.zs, 0);
    for (;;) {
      const status = e.computeDensities(
        n,
        hasBodies ? 1 : 0,
        c.h,
        c.densityCoefficient,
        c.particleMass,
        c.restDensity,
        c.stiffness,
        c.clampNegativePressure ? 1 : 0,
      );
      if (status === 0) break;
      // A list was too short: double it and run the pass again (rare: sized for 40 fluid neighbours).
      if (status === 1) this.fluidCapacity *= 2;
      else if (status === 2) this.boundaryCapacity *= 2;
      else this.bodyListCapacity *= 2;
      this.layOutLists();
    }
    densities.set(this.f32.subarray(a.densities / 4, a.densities / 4 + n));
    pressures.set(this.f32.subarray(a.pressures / 4, a.pressures / 4 + n));
    if (!hasBodies) return bodyList;
    const starts = this.u32.subarray(a.bodyStarts / 4, a.bodyStarts / 4 + n + 1);
    bodyStarts.set(starts);
    const used = starts[n];
    let list = bodyList;
    if (list.length < used) list = new Uint32Array(Math.max(used, 2 * list.length));
    list.set(this.u32.subarray(a.bodyList / 4, a.bodyList / 4 + used));
    return list;
  }

  /** Fluid, boundary and gravity accelerations (no body samples) into `accelerations`, vec4. */
  computeAccelerations(c: ForceConstants, accelerations: Float32Array): void {
    const { n, at: a, exports: e } = this;
    e.setForceParams(
      c.h,
      c.epsilonH2,
      c.pressureFactor,
      c.artificialFactor,
      c.muViscM,
      c.pressureC,
      c.boundaryPressureCorrection,
      c.wallDragScale,
      c.gravity[0],
      c.gravity[1],
      c.gravity[2],
    );
    e.computeAccelerations(n);
    accelerations.set(this.f32.subarray(a.accelerations / 4, a.accelerations / 4 + 4 * n));
  }

  /** Mean fluid neighbours per particle in the last density pass (itself excluded). */
  meanFluidNeighbours(): number {
    return this.n > 0 ? this.u32[this.at.fluidStarts / 4 + this.n] / this.n : 0;
  }
}
