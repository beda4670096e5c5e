import {
  RigidBody,
  writeBodySamples,
  type BodyForce,
  type RigidBodySetup,
  type RigidBodyState,
} from './bodies';
import { Emitter, pickRecycled, type EmitterSetup } from './emitters';
import { openFaceMask, respawnDims, respawnSlot, respawnVelocity, type OpenDomain } from './recycle';
import { CellSort, GridGeometry, gather } from './grid';
import { SphKernels } from './kernels';
import type { FireRelaxation } from './relaxation';
import { nextSubStep, setupSpacing, type FluidParams } from './params';
import {
  WasmSphKernels,
  fluidKernelsModule,
  fluidKernelsFailure,
  type KernelChoice,
} from './wasm/wasmKernels';
import type { Box } from '../core/box';
import type { Vec3 } from '../core/vec';

/** Everything a solver needs to start: the same input for the CPU and the GPU solver. */
export interface FluidSetup {
  domain: Box;
  params: FluidParams;
  /** vec4 per particle (x, y, z, unused). */
  positions: Float32Array;
  /** vec4 per particle; zero when absent. */
  velocities?: Float32Array;
  /** vec4 per boundary particle (x, y, z, Ψ), e.g. from createBoundaryParticles. */
  boundary: Float32Array;
  /** Lattice spacing d (m): body sampling; default h / 1.9. */
  spacing?: number;
  /** Rigid bodies coupled both ways with the fluid (Akinci et al. 2012). */
  bodies?: RigidBodySetup[];
  /** Integrate free bodies here (headless; default true). The game drives them through setBodyState. */
  integrateBodies?: boolean;
  /** The nominal walls bodies collide with (default: domain). */
  walls?: Box;
  /** Nozzles that inject recycled particles (the game's geysers). */
  emitters?: EmitterSetup[];
  /** Open faces (no wall) and where particles leaving through them re-enter. */
  open?: OpenDomain;
  /**
   * The CPU solver's density and force kernels: 'js' (this file, the reference), 'wasm' (SIMD,
   * src/fluid/wasm; throws if unavailable) or 'auto' (WASM where it loads, else 'js'). Default:
   * CpuSolver.defaultKernels. The GPU solver ignores it.
   */
  kernels?: KernelChoice;
}

/** Thrown when a value goes non-finite: the state is kept as it was before the bad step. */
export class FluidUnstableError extends Error {
  constructor(
    readonly step: number,
    readonly nonFiniteValues: number,
  ) {
    super(`fluid went unstable at step ${step}: ${nonFiniteValues} non-finite values`);
    this.name = 'FluidUnstableError';
  }
}

function grow(list: Uint32Array): Uint32Array {
  const bigger = new Uint32Array(list.length * 2);
  bigger.set(list);
  return bigger;
}

/** Fraction of the normal velocity kept when the safety net pushes a particle back inside the domain. */
export const SAFETY_NET_RESTITUTION = 0.3;

/**
 * A particle caught outside counts in `escapedParticles` again only this long after it last did, so
 * one particle pinned against the safety net (a body holding it there) counts once a second, not
 * every step: the pools' watchdog asks how many particles leave, not how often one does. The time it
 * last counted rides in its velocity's w (0: never; nothing else uses it), sorted with it.
 */
export const ESCAPE_RECOUNT_SECONDS = 1;

/**
 * Weakly compressible SPH after Müller, Charypar & Gross 2003, in SI units, on the CPU.
 * The reference the GPU solver is checked against. One step:
 *   1. counting sort by grid cell and reorder (positions, velocities, ids);
 *   2. density ρ_i = κ(Σ_j m W_spiky + Σ_b Ψ_b W_spiky), the force's own kernel (kernels.ts), pressure
 *      p_i = k(ρ_i − ρ0) (clamped ≥ 0 by default);
 *   3. accelerations: the symmetric pressure term −Σ m_j (p_i/ρ_i² + p_j/ρ_j²) ∇W_spiky, Müller's
 *      viscosity Laplacian, gravity, and Akinci's boundary pressure −Ψ_b (p_i/ρ_i²) ∇W_ib, with
 *      boundary friction (the viscosity term against resting boundary particles). Akinci's form is the
 *      gradient of the Ψ-weighted density term; the mirrored variant (p_i/ρ_i² + p_i/ρ0²) is not, and
 *      with little viscosity it pumped energy into a tank at rest until it blew up (we measured that);
 *      (Müller's own form −(1/ρ_i) Σ m_j (p_i+p_j)/(2ρ_j) ∇W is also symmetric, but for a linear
 *      pressure field it yields only ½∇p: a tank at rest then reads twice ρ0·g·depth, as we measured);
 *   4. time step (fixed or CFL-adaptive), while relaxing FIRE's steer (relaxation.ts), symplectic Euler,
 *      the domain box as a safety net.
 * Layout: structure of arrays, vectors as vec4 (the GPU's alignment).
 * Steps 2 and 3 run on the TypeScript kernels below (the reference) or on the WASM SIMD ones
 * (src/fluid/wasm, docs/wasm-kernels.md): FluidSetup.kernels, default WASM where it loads.
 */
export class CpuSolver {
  /** The kernels a solver gets when its setup names none (the sim CLI's --solver sets it). */
  static defaultKernels: KernelChoice = 'auto';

  readonly params: FluidParams;
  readonly domain: Box;
  readonly kernels: SphKernels;
  readonly grid: GridGeometry;
  readonly count: number;
  readonly boundaryCount: number;

  positions: Float32Array;
  velocities: Float32Array;
  readonly accelerations: Float32Array;
  readonly densities: Float32Array;
  readonly pressures: Float32Array;
  /** Original index of the particle now in each slot (slots are reordered every step). */
  ids: Uint32Array;
  /** Boundary particles sorted by cell, vec4 (x, y, z, Ψ). */
  readonly boundary: Float32Array;
  readonly boundaryCellStarts: Uint32Array;

  time = 0;
  stepCount = 0;
  lastTimeStep = 0;
  /** Particle-steps the safety net had to catch outside the domain: the boundary failed there. */
  escaped = 0;
  /** Particles caught outside, each counted again only ESCAPE_RECOUNT_SECONDS after it last was. */
  escapedParticles = 0;
  /** Particles that left through an open face and re-entered at the respawn box. */
  recycled = 0;
  readonly open: OpenDomain | null;
  private readonly openMask: number;
  private readonly respawnDims: Vec3;
  private readonly respawnVelocity: Vec3;
  nonFinite = 0;
  /**
   * Relaxing only: each step first steers the velocities down the energy's slope (FIRE,
   * relaxation.ts: relaxFluid, a game pool relaxing before anyone comes near). null in a run.
   */
  relaxation: FireRelaxation | null = null;
  /** Accumulated wall time (ms) of the neighbour search (sort + reorder) and of everything else. */
  readonly timings = { neighbourSearchMs: 0, restMs: 0 };

  private readonly fluidSort: CellSort;
  private scratchVec4a: Float32Array;
  private scratchVec4b: Float32Array;
  private scratchIds: Uint32Array;
  private readonly rows = new Int32Array(18);
  /**
   * Neighbour lists found by the density pass and reused by the force pass (same positions), so
   * the ~6× more grid candidates than neighbours are scanned once per step, not twice.
   * Slot i's fluid neighbours (itself excluded) are fluidNeighbours[fluidNeighbourStarts[i] .. [i+1]).
   */
  private fluidNeighbours: Uint32Array = new Uint32Array(1024);
  private fluidNeighbourStarts: Uint32Array;
  private boundaryNeighbours: Uint32Array = new Uint32Array(1024);
  private boundaryNeighbourStarts: Uint32Array;
  /** Rigid bodies, each a boundary model owning its samples and the fluid's force on it. */
  readonly bodies: RigidBody[];
  readonly integrateBodies: boolean;
  readonly emitters: Emitter[];
  private readonly walls: Box;
  private readonly spacing: number;
  /** Body samples in world space sorted by cell: vec4 (x, y, z, Ψ) and (vx, vy, vz, body index). */
  private bodySamples: Float32Array;
  private bodySampleVelocities: Float32Array;
  private sortedBodySamples: Float32Array;
  private sortedBodySampleVelocities: Float32Array;
  private readonly bodySort: CellSort;
  private bodyNeighbours: Uint32Array = new Uint32Array(256);
  private bodyNeighbourStarts: Uint32Array;
  private maxAcceleration = 0;
  private maxSpeed = 0;
  /** True once densities/accelerations correspond to the current positions. */
  private forcesCurrent = false;
  /** The WASM SIMD kernels, or null when the TypeScript ones run. */
  private readonly wasm: WasmSphKernels | null;

  constructor(setup: FluidSetup) {
    this.params = setup.params;
    this.domain = setup.domain;
    this.kernels = new SphKernels(setup.params.smoothingRadius, setup.params.densityKernelScale);
    this.grid = new GridGeometry(setup.domain.min, setup.domain.max, setup.params.smoothingRadius);
    const n = setup.positions.length / 4;
    this.count = n;
    this.positions = Float32Array.from(setup.positions);
    this.velocities = setup.velocities ? Float32Array.from(setup.velocities) : new Float32Array(4 * n);
    this.accelerations = new Float32Array(4 * n);
    this.densities = new Float32Array(n);
    this.pressures = new Float32Array(n);
    this.ids = Uint32Array.from({ length: n }, (_, i) => i);
    this.scratchVec4a = new Float32Array(4 * n);
    this.scratchVec4b = new Float32Array(4 * n);
    this.scratchIds = new Uint32Array(n);
    this.fluidSort = new CellSort(this.grid, n);
    this.fluidNeighbourStarts = new Uint32Array(n + 1);
    this.boundaryNeighbourStarts = new Uint32Array(n + 1);

    const spacing = setupSpacing(setup);
    this.bodies = (setup.bodies ?? []).map((b) => new RigidBody(b, spacing, setup.params));
    this.integrateBodies = setup.integrateBodies ?? true;
    this.spacing = spacing;
    this.open = setup.open ?? null;
    this.openMask = this.open ? openFaceMask(this.open.faces) : 0;
    this.respawnDims = this.open ? respawnDims(this.open.respawn, spacing) : [1, 1, 1];
    this.respawnVelocity = respawnVelocity(setup.params.gravity, spacing);
    this.emitters = (setup.emitters ?? []).map((e) => new Emitter(e, spacing));
    this.walls = setup.walls ?? setup.domain;
    const samples = this.bodies.reduce((sum, b) => sum + b.sampleCount, 0);
    this.bodySamples = new Float32Array(4 * samples);
    this.bodySampleVelocities = new Float32Array(4 * samples);
    this.sortedBodySamples = new Float32Array(4 * samples);
    this.sortedBodySampleVelocities = new Float32Array(4 * samples);
    this.bodySort = new CellSort(this.grid, samples);
    this.bodyNeighbourStarts = new Uint32Array(n + 1);

    this.boundaryCount = setup.boundary.length / 4;
    const boundarySort = new CellSort(this.grid, this.boundaryCount);
    boundarySort.sort(setup.boundary, this.boundaryCount);
    this.boundary = new Float32Array(setup.boundary.length);
    gather(setup.boundary, this.boundary, boundarySort.order, this.boundaryCount, 4);
    this.boundaryCellStarts = Uint32Array.from(boundarySort.cellStarts);
    this.wasm = this.createWasmKernels(setup.kernels ?? CpuSolver.defaultKernels, samples);
  }

  private createWasmKernels(choice: KernelChoice, bodySamples: number): WasmSphKernels | null {
    if (choice === 'js') return null;
    const module = fluidKernelsModule();
    if (!module) {
      if (choice === 'wasm') throw new Error(`WASM fluid kernels unavailable: ${fluidKernelsFailure()}`);
      return null;
    }
    return new WasmSphKernels(
      module,
      this.count,
      this.grid,
      this.boundary,
      this.boundaryCellStarts,
      bodySamples,
    );
  }

  /** Which kernels this solver runs: 'wasm' (SIMD) or 'js' (the TypeScript reference). */
  get kernelBackend(): 'js' | 'wasm' {
    return this.wasm ? 'wasm' : 'js';
  }

  /** Speed of sound c = √k. */
  get speedOfSound(): number {
    return Math.sqrt(this.params.stiffness);
  }

  /** Fluid cell starts of the last sort: cell c holds slots [starts[c], starts[c+1]). */
  get cellStarts(): Uint32Array {
    return this.fluidSort.cellStarts;
  }

  /** Counting sort by cell, then every per-particle array reordered so neighbours are adjacent in memory. */
  sortParticles(): void {
    const t0 = performance.now();
    const n = this.count;
    this.fluidSort.sort(this.positions, n);
    const order = this.fluidSort.order;
    gather(this.positions, this.scratchVec4a, order, n, 4);
    gather(this.velocities, this.scratchVec4b, order, n, 4);
    gather(this.ids, this.scratchIds, order, n, 1);
    [this.positions, this.scratchVec4a] = [this.scratchVec4a, this.positions];
    [this.velocities, this.scratchVec4b] = [this.scratchVec4b, this.velocities];
    [this.ids, this.scratchIds] = [this.scratchIds, this.ids];
    if (this.bodies.length > 0) this.placeBodySamples();
    this.timings.neighbourSearchMs += performance.now() - t0;
  }

  /** Moves every body's samples to its current pose and sorts them by cell (they move every step). */
  private placeBodySamples(): void {
    const offset = writeBodySamples(this.bodies, this.bodySamples, this.bodySampleVelocities);
    this.bodySort.sort(this.bodySamples, offset);
    gather(this.bodySamples, this.sortedBodySamples, this.bodySort.order, offset, 4);
    gather(this.bodySampleVelocities, this.sortedBodySampleVelocities, this.bodySort.order, offset, 4);
  }

  /** The game's tick: the body's pose and velocity from its own physics (Havok). */
  setBodyState(k: number, state: RigidBodyState): void {
    this.bodies[k].setState(state);
    this.forcesCurrent = false;
  }

  /** The fluid's force and torque on each body over the last step. */
  bodyForces(): BodyForce[] {
    return this.bodies.map((b) => ({ force: [...b.force], torque: [...b.torque], contacts: b.contacts }));
  }

  /** ρ and p of every particle, and the neighbour lists; needs sortParticles() first. */
  computeDensities(): void {
    if (this.wasm) {
      this.computeDensitiesWasm(this.wasm);
      return;
    }
    const { positions: pos, densities, pressures, boundary, boundaryCellStarts: bStarts, rows, grid } = this;
    const starts = this.fluidSort.cellStarts;
    const { h, h2, densityCoefficient } = this.kernels;
    const { particleMass: m, restDensity: rho0, stiffness: k, clampNegativePressure } = this.params;
    const fluidStarts = this.fluidNeighbourStarts;
    const boundaryStarts = this.boundaryNeighbourStarts;
    const bodyStarts = this.bodyNeighbourStarts;
    const bodySamples = this.sortedBodySamples;
    const bodyCells = this.bodySort.cellStarts;
    const hasBodies = this.bodies.length > 0;
    let fluidList = this.fluidNeighbours;
    let boundaryList = this.boundaryNeighbours;
    let bodyList = this.bodyNeighbours;
    let fluidCursor = 0;
    let boundaryCursor = 0;
    let bodyCursor = 0;
    for (let i = 0; i < this.count; i++) {
      const xi = pos[4 * i];
      const yi = pos[4 * i + 1];
      const zi = pos[4 * i + 2];
      const rowCount = grid.neighbourRows(
        grid.axisCell(xi, 0),
        grid.axisCell(yi, 1),
        grid.axisCell(zi, 2),
        rows,
      );
      fluidStarts[i] = fluidCursor;
      boundaryStarts[i] = boundaryCursor;
      bodyStarts[i] = bodyCursor;
      let fluidSum = 0;
      let boundarySum = 0;
      for (let r = 0; r < rowCount; r++) {
        const first = rows[2 * r];
        const last = rows[2 * r + 1] + 1;
        for (let j = starts[first], end = starts[last]; j < end; j++) {
          const dx = xi - pos[4 * j];
          const dy = yi - pos[4 * j + 1];
          const dz = zi - pos[4 * j + 2];
          const r2 = dx * dx + dy * dy + dz * dz;
          if (r2 < h2) {
            const w = h - Math.sqrt(r2);
            fluidSum += w * w * w;
            if (j !== i) {
              if (fluidCursor === fluidList.length) fluidList = grow(fluidList);
              fluidList[fluidCursor++] = j;
            }
          }
        }
        for (let b = bStarts[first], end = bStarts[last]; b < end; b++) {
          const dx = xi - boundary[4 * b];
          const dy = yi - boundary[4 * b + 1];
          const dz = zi - boundary[4 * b + 2];
          const r2 = dx * dx + dy * dy + dz * dz;
          if (r2 < h2) {
            const w = h - Math.sqrt(r2);
            boundarySum += boundary[4 * b + 3] * w * w * w;
            if (boundaryCursor === boundaryList.length) boundaryList = grow(boundaryList);
            boundaryList[boundaryCursor++] = b;
          }
        }
        if (!hasBodies) continue;
        for (let b = bodyCells[first], end = bodyCells[last]; b < end; b++) {
          const dx = xi - bodySamples[4 * b];
          const dy = yi - bodySamples[4 * b + 1];
          const dz = zi - bodySamples[4 * b + 2];
          const r2 = dx * dx + dy * dy + dz * dz;
          if (r2 < h2) {
            const w = h - Math.sqrt(r2);
            boundarySum += bodySamples[4 * b + 3] * w * w * w;
            if (bodyCursor === bodyList.length) bodyList = grow(bodyList);
            bodyList[bodyCursor++] = b;
          }
        }
      }
      const rho = densityCoefficient * (m * fluidSum + boundarySum);
      densities[i] = rho;
      const p = k * (rho - rho0);
      pressures[i] = clampNegativePressure && p < 0 ? 0 : p;
    }
    fluidStarts[this.count] = fluidCursor;
    boundaryStarts[this.count] = boundaryCursor;
    bodyStarts[this.count] = bodyCursor;
    this.fluidNeighbours = fluidList;
    this.boundaryNeighbours = boundaryList;
    this.bodyNeighbours = bodyList;
  }

  /** computeDensities on the WASM kernels: fluid, boundary and body samples; the body lists come back here. */
  private computeDensitiesWasm(wasm: WasmSphKernels): void {
    const hasBodies = this.bodies.length > 0;
    if (hasBodies) {
      const samples = this.bodies.reduce((sum, b) => sum + b.sampleCount, 0);
      wasm.copyBodySamples(this.sortedBodySamples, samples, this.bodySort.cellStarts);
    }
    const { h, densityCoefficient } = this.kernels;
    const { particleMass, restDensity, stiffness, clampNegativePressure } = this.params;
    this.bodyNeighbours = wasm.computeDensities(
      this.positions,
      this.velocities,
      this.fluidSort.cellStarts,
      hasBodies,
      { h, densityCoefficient, particleMass, restDensity, stiffness, clampNegativePressure },
      this.densities,
      this.pressures,
      this.bodyNeighbourStarts,
      this.bodyNeighbours,
    );
    if (!hasBodies) this.bodyNeighbourStarts.fill(0);
  }

  /** The force pass's constants, shared by the TypeScript and WASM paths. */
  private forceTerms() {
    const { h, h2, spikyGradientCoefficient: spikyC, viscosityLaplacianCoefficient: viscC } = this.kernels;
    const {
      particleMass: m,
      restDensity: rho0,
      viscosity: mu,
      artificialViscosity: alpha,
      gravity,
      pressureGradientCorrection,
      boundaryPressureCorrection,
      bodyPressureCorrection,
    } = this.params;
    return {
      h,
      h2,
      viscC,
      m,
      rho0,
      mu,
      gravity,
      boundaryPressureCorrection,
      bodyPressureCorrection,
      pressureC: spikyC * pressureGradientCorrection,
      // Monaghan: a_i += −Σ m Π_ij ∇W, Π_ij = −α c h (v_ij·r_ij) / ((r² + 0.01h²) ρ̄_ij), ρ̄ = (ρ_i + ρ_j)/2.
      artificialFactor: 2 * m * alpha * this.speedOfSound * h * spikyC,
    };
  }

  /** Zeroes every body's force, torque and contacts before a force pass sums them again. */
  private resetBodyForces(): void {
    for (const body of this.bodies) {
      body.force.fill(0);
      body.torque.fill(0);
      body.contacts = 0;
      body.lastContact = -1;
    }
  }

  /**
   * computeAccelerations on the WASM kernels (fluid pairs, boundary, gravity), then the body samples'
   * share here in TypeScript (bodyAcceleration: few particles), and the step's largest a and v.
   */
  private computeAccelerationsWasm(wasm: WasmSphKernels): void {
    const {
      h,
      h2,
      viscC,
      m,
      rho0,
      mu,
      gravity,
      pressureC,
      boundaryPressureCorrection,
      bodyPressureCorrection,
      artificialFactor,
    } = this.forceTerms();
    const acc = this.accelerations;
    wasm.computeAccelerations(
      {
        h,
        epsilonH2: 0.01 * h2,
        pressureFactor: -m * pressureC,
        artificialFactor,
        muViscM: mu * m * viscC,
        pressureC,
        boundaryPressureCorrection,
        wallDragScale: this.params.wallSlip === 'no-slip' ? (mu / rho0) * viscC : 0,
        gravity,
      },
      acc,
    );
    this.resetBodyForces();
    const { velocities: vel, densities: rho, pressures: p } = this;
    const bodyStarts = this.bodyNeighbourStarts;
    let maxA2 = 0;
    let maxV2 = 0;
    for (let i = 0; i < this.count; i++) {
      if (bodyStarts[i + 1] > bodyStarts[i]) {
        const rhoi = rho[i];
        const piOverRho2 = p[i] / (rhoi * rhoi);
        const [bax, bay, baz] = this.bodyAcceleration(
          i,
          piOverRho2 * pressureC * bodyPressureCorrection,
          artificialFactor / m,
          1 / rhoi,
        );
        acc[4 * i] += bax;
        acc[4 * i + 1] += bay;
        acc[4 * i + 2] += baz;
      }
      const ax = acc[4 * i];
      const ay = acc[4 * i + 1];
      const az = acc[4 * i + 2];
      const a2 = ax * ax + ay * ay + az * az;
      if (a2 > maxA2) maxA2 = a2;
      const vx = vel[4 * i];
      const vy = vel[4 * i + 1];
      const vz = vel[4 * i + 2];
      const v2 = vx * vx + vy * vy + vz * vz;
      if (v2 > maxV2) maxV2 = v2;
    }
    this.maxAcceleration = Math.sqrt(maxA2);
    this.maxSpeed = Math.sqrt(maxV2);
    for (const body of this.bodies) this.maxSpeed = Math.max(this.maxSpeed, body.maxPointSpeed);
  }

  /** Accelerations from pressure, viscosity, boundaries and gravity; needs computeDensities() first. */
  computeAccelerations(): void {
    if (this.wasm) {
      this.computeAccelerationsWasm(this.wasm);
      return;
    }
    const { positions: pos, velocities: vel, accelerations: acc, densities: rho, pressures: p } = this;
    const { boundary } = this;
    const fluidStarts = this.fluidNeighbourStarts;
    const boundaryStarts = this.boundaryNeighbourStarts;
    const fluidList = this.fluidNeighbours;
    const boundaryList = this.boundaryNeighbours;
    const {
      h,
      h2,
      viscC,
      m,
      rho0,
      mu,
      gravity,
      pressureC,
      boundaryPressureCorrection,
      bodyPressureCorrection,
      artificialFactor,
    } = this.forceTerms();
    const noSlip = this.params.wallSlip === 'no-slip';
    const epsilonH2 = 0.01 * h2;
    let maxA2 = 0;
    let maxV2 = 0;
    this.resetBodyForces();
    for (let i = 0; i < this.count; i++) {
      const xi = pos[4 * i];
      const yi = pos[4 * i + 1];
      const zi = pos[4 * i + 2];
      const vxi = vel[4 * i];
      const vyi = vel[4 * i + 1];
      const vzi = vel[4 * i + 2];
      const pi = p[i];
      const rhoi = rho[i];
      const piOverRho2 = pi / (rhoi * rhoi);
      // Sums without the common factors, applied once at the end.
      let px = 0;
      let py = 0;
      let pz = 0;
      let vx = 0;
      let vy = 0;
      let vz = 0;
      let ax = 0;
      let ay = 0;
      let az = 0;
      let bx = 0;
      let by = 0;
      let bz = 0;
      let wallViscosityWeight = 0;
      for (let s = fluidStarts[i], end = fluidStarts[i + 1]; s < end; s++) {
        const j = fluidList[s];
        const dx = xi - pos[4 * j];
        const dy = yi - pos[4 * j + 1];
        const dz = zi - pos[4 * j + 2];
        const r2 = dx * dx + dy * dy + dz * dz;
        if (r2 === 0) continue; // coincident: the spiky gradient is taken as 0
        const dist = Math.sqrt(r2);
        const q = h - dist;
        const rhoj = rho[j];
        const invRhoj = 1 / rhoj;
        const gradient = (q * q) / dist; // |∇W| / |spikyC| per unit r⃗
        // (p_i/ρ_i² + p_j/ρ_j²) · ∇W_spiky, ∇W = spikyC (h−r)² r⃗/r.
        const pressureScale = (piOverRho2 + p[j] * invRhoj * invRhoj) * gradient;
        px += pressureScale * dx;
        py += pressureScale * dy;
        pz += pressureScale * dz;
        const dvx = vel[4 * j] - vxi;
        const dvy = vel[4 * j + 1] - vyi;
        const dvz = vel[4 * j + 2] - vzi;
        const viscScale = q * invRhoj;
        vx += viscScale * dvx;
        vy += viscScale * dvy;
        vz += viscScale * dvz;
        // v_ij·r_ij with v_ij = v_i − v_j: negative while the pair approaches.
        const approach = -(dvx * dx + dvy * dy + dvz * dz);
        if (approach < 0) {
          const artificialScale = (approach * gradient) / ((r2 + epsilonH2) * (rhoi + rhoj));
          ax += artificialScale * dx;
          ay += artificialScale * dy;
          az += artificialScale * dz;
        }
      }
      for (let s = boundaryStarts[i], end = boundaryStarts[i + 1]; s < end; s++) {
        const b = boundaryList[s];
        const dx = xi - boundary[4 * b];
        const dy = yi - boundary[4 * b + 1];
        const dz = zi - boundary[4 * b + 2];
        const r2 = dx * dx + dy * dy + dz * dz;
        if (r2 === 0) continue;
        const dist = Math.sqrt(r2);
        const q = h - dist;
        const psi = boundary[4 * b + 3];
        const scale = (psi * q * q) / dist;
        bx += scale * dx;
        by += scale * dy;
        bz += scale * dz;
        wallViscosityWeight += psi * q;
      }
      const invRhoi = 1 / rhoi;
      // a = −m·C·Σ(...) + (μ/ρ_i)·m·viscC·Σ(...) + artificial − (p_i/ρ_i²)·C·ΣΨ(...) + g,
      // C = spikyC · pressureGradientCorrection.
      const pressureFactor = -m * pressureC;
      const viscosityFactor = mu * invRhoi * m * viscC;
      const boundaryFactor = -piOverRho2 * pressureC * boundaryPressureCorrection;
      // No-slip walls: the physical viscosity against wall samples at rest (v_b = 0, ρ_b = ρ0).
      const wallDrag = noSlip ? ((mu * invRhoi) / rho0) * viscC * wallViscosityWeight : 0;
      const axi =
        pressureFactor * px +
        viscosityFactor * vx +
        artificialFactor * ax +
        boundaryFactor * bx -
        wallDrag * vxi +
        gravity[0];
      const ayi =
        pressureFactor * py +
        viscosityFactor * vy +
        artificialFactor * ay +
        boundaryFactor * by -
        wallDrag * vyi +
        gravity[1];
      const azi =
        pressureFactor * pz +
        viscosityFactor * vz +
        artificialFactor * az +
        boundaryFactor * bz -
        wallDrag * vzi +
        gravity[2];
      let bax = 0;
      let bay = 0;
      let baz = 0;
      if (this.bodyNeighbourStarts[i + 1] > this.bodyNeighbourStarts[i]) {
        [bax, bay, baz] = this.bodyAcceleration(
          i,
          piOverRho2 * pressureC * bodyPressureCorrection,
          artificialFactor / m,
          invRhoi,
        );
      }
      const accX = axi + bax;
      const accY = ayi + bay;
      const accZ = azi + baz;
      acc[4 * i] = accX;
      acc[4 * i + 1] = accY;
      acc[4 * i + 2] = accZ;
      const a2 = accX * accX + accY * accY + accZ * accZ;
      if (a2 > maxA2) maxA2 = a2;
      const v2 = vxi * vxi + vyi * vyi + vzi * vzi;
      if (v2 > maxV2) maxV2 = v2;
    }
    this.maxAcceleration = Math.sqrt(maxA2);
    this.maxSpeed = Math.sqrt(maxV2);
    for (const body of this.bodies) this.maxSpeed = Math.max(this.maxSpeed, body.maxPointSpeed);
  }

  /**
   * Fluid particle i's acceleration from body samples (Akinci 2012): the boundary pressure
   * −Ψ_b (p_i/ρ_i²) C ∇W, Monaghan's viscosity and the physical one against the sample's own
   * velocity (v + ω × r). Each pair's reaction −m_i·a_ib goes to the sample's body, as a force
   * and a torque about its centre of mass, so the body feels exactly what the fluid feels.
   */
  private bodyAcceleration(
    i: number,
    pressureScale: number,
    artificialPerMass: number,
    invRhoi: number,
  ): Vec3 {
    const { positions: pos, velocities: vel, densities } = this;
    const samples = this.sortedBodySamples;
    const sampleVelocities = this.sortedBodySampleVelocities;
    const { h, h2, viscosityLaplacianCoefficient: viscC } = this.kernels;
    const { particleMass: m, restDensity: rho0, viscosity: mu } = this.params;
    const epsilonH2 = 0.01 * h2;
    const xi = pos[4 * i];
    const yi = pos[4 * i + 1];
    const zi = pos[4 * i + 2];
    const rhoi = densities[i];
    const physical = (mu * invRhoi * viscC) / rho0;
    let ax = 0;
    let ay = 0;
    let az = 0;
    for (let s = this.bodyNeighbourStarts[i], end = this.bodyNeighbourStarts[i + 1]; s < end; s++) {
      const b = this.bodyNeighbours[s];
      const dx = xi - samples[4 * b];
      const dy = yi - samples[4 * b + 1];
      const dz = zi - samples[4 * b + 2];
      const r2 = dx * dx + dy * dy + dz * dz;
      if (r2 === 0) continue;
      const dist = Math.sqrt(r2);
      const q = h - dist;
      const psi = samples[4 * b + 3];
      const gradient = (q * q) / dist;
      const dvx = sampleVelocities[4 * b] - vel[4 * i];
      const dvy = sampleVelocities[4 * b + 1] - vel[4 * i + 1];
      const dvz = sampleVelocities[4 * b + 2] - vel[4 * i + 2];
      let radial = -pressureScale * psi * gradient;
      const approach = -(dvx * dx + dvy * dy + dvz * dz);
      if (approach < 0)
        radial += (artificialPerMass * psi * approach * gradient) / ((r2 + epsilonH2) * (rhoi + rho0));
      const viscous = physical * psi * q;
      const pax = radial * dx + viscous * dvx;
      const pay = radial * dy + viscous * dvy;
      const paz = radial * dz + viscous * dvz;
      ax += pax;
      ay += pay;
      az += paz;
      const body = this.bodies[sampleVelocities[4 * b + 3]];
      if (body.lastContact !== i) {
        body.contacts++;
        body.lastContact = i;
      }
      const fx = -m * pax;
      const fy = -m * pay;
      const fz = -m * paz;
      body.force[0] += fx;
      body.force[1] += fy;
      body.force[2] += fz;
      const rx = samples[4 * b] - body.position[0];
      const ry = samples[4 * b + 1] - body.position[1];
      const rz = samples[4 * b + 2] - body.position[2];
      body.torque[0] += ry * fz - rz * fy;
      body.torque[1] += rz * fx - rx * fz;
      body.torque[2] += rx * fy - ry * fx;
    }
    return [ax, ay, az];
  }

  /** Sort, densities and accelerations for the current positions (what step() does before integrating). */
  updateForces(): void {
    this.sortParticles();
    const t0 = performance.now();
    this.computeDensities();
    this.computeAccelerations();
    this.timings.restMs += performance.now() - t0;
    this.forcesCurrent = true;
  }

  /**
   * The largest stable step for the current state: acoustic CFL λ·h/(c + v_max),
   * the force limit 0.25·√(h/a_max) and the viscous limit 0.125·ρ0·h²/μ, capped at maxTimeStep.
   * Valid after updateForces().
   */
  stableTimeStep(): number {
    const { smoothingRadius: h, cflFactor, restDensity, viscosity, maxTimeStep } = this.params;
    let dt = Math.min(maxTimeStep, (cflFactor * h) / (this.speedOfSound + this.maxSpeed));
    if (this.maxAcceleration > 0) dt = Math.min(dt, 0.25 * Math.sqrt(h / this.maxAcceleration));
    if (viscosity > 0) dt = Math.min(dt, (0.125 * restDensity * h * h) / viscosity);
    return dt;
  }

  /**
   * One step. `dt` absent: the fixed timeStep if set, else the stable adaptive step,
   * never longer than `limit`. Returns the dt used.
   */
  step(dt?: number, limit = Infinity): number {
    if (!this.forcesCurrent) this.updateForces();
    const t0 = performance.now();
    const chosen = dt ?? Math.min(this.params.timeStep ?? this.stableTimeStep(), limit);
    this.relaxation?.steer(this.velocities, this.accelerations, this.count);
    this.integrate(chosen, this.time + chosen);
    if (this.integrateBodies)
      for (const body of this.bodies) body.integrate(chosen, this.params.gravity, this.walls);
    if (this.emitters.length > 0) this.runEmitters(chosen, this.time + chosen);
    this.timings.restMs += performance.now() - t0;
    this.forcesCurrent = false;
    this.time += chosen;
    this.stepCount++;
    this.lastTimeStep = chosen;
    return chosen;
  }

  /** Advances by `duration` seconds in sub-steps; returns how many steps it took. */
  advance(duration: number): number {
    let remaining = duration;
    let steps = 0;
    while (remaining > duration * 1e-9) {
      if (!this.forcesCurrent) this.updateForces();
      const dt = nextSubStep(this.params.timeStep ?? this.stableTimeStep(), remaining);
      this.step(dt);
      remaining -= dt;
      steps++;
    }
    return steps;
  }

  /** Symplectic Euler (v += a·dt, then x += v·dt), with the domain box as a damped safety net. */
  private integrate(dt: number, endTime: number): void {
    const { positions: pos, velocities: vel, accelerations: acc } = this;
    const { min, max } = this.domain;
    const n = this.count;
    let nonFinite = 0;
    for (let i = 0; i < n; i++) {
      for (let a = 0; a < 3; a++) {
        const v = vel[4 * i + a] + acc[4 * i + a] * dt;
        const x = pos[4 * i + a] + v * dt;
        if (!Number.isFinite(x) || !Number.isFinite(v)) nonFinite++;
      }
    }
    if (nonFinite > 0) {
      this.nonFinite += nonFinite;
      throw new FluidUnstableError(this.stepCount, nonFinite);
    }
    const open = this.open;
    for (let i = 0; i < n; i++) {
      let outside = false;
      let leaving = false;
      for (let a = 0; a < 3; a++) {
        let v = vel[4 * i + a] + acc[4 * i + a] * dt;
        let x = pos[4 * i + a] + v * dt;
        if (x < min[a]) {
          if (this.openMask & (1 << (2 * a))) leaving = true;
          x = min[a];
          v = v < 0 ? -v * SAFETY_NET_RESTITUTION : v;
          outside = true;
        } else if (x > max[a]) {
          if (this.openMask & (1 << (2 * a + 1))) leaving = true;
          x = max[a];
          v = v > 0 ? -v * SAFETY_NET_RESTITUTION : v;
          outside = true;
        }
        vel[4 * i + a] = v;
        pos[4 * i + a] = x;
      }
      if (leaving && open) {
        // Out through an open face: back in at the next respawn slot, never clamped into a wall layer.
        respawnSlot(open.respawn, this.respawnDims, this.spacing, this.recycled, pos, 4 * i);
        for (let a = 0; a < 3; a++) vel[4 * i + a] = this.respawnVelocity[a];
        this.recycled++;
        continue;
      }
      if (outside) {
        this.escaped++;
        const lastCounted = vel[4 * i + 3];
        if (lastCounted === 0 || endTime - lastCounted >= ESCAPE_RECOUNT_SECONDS) {
          this.escapedParticles++;
          vel[4 * i + 3] = endTime;
        }
      }
    }
  }

  /**
   * Emitters after a step at time `time`: particles in each active nozzle's piston take the
   * jet's velocity; every spacing the jet moves, one disk of recycled particles enters.
   */
  private runEmitters(dt: number, time: number): void {
    const { positions: pos, velocities: vel } = this;
    for (const e of this.emitters) {
      const { on, disks, firstOffset } = e.schedule(dt, time);
      if (!on) continue;
      const held = e.held;
      held.clear();
      const [dx, dy, dz] = e.direction;
      for (let i = 0; i < this.count; i++) {
        if (!e.inPiston(pos, 4 * i)) continue;
        held.add(i);
        vel[4 * i] = e.speed * dx;
        vel[4 * i + 1] = e.speed * dy;
        vel[4 * i + 2] = e.speed * dz;
      }
      for (let j = 0; j < disks; j++) {
        const offset = firstOffset - j * this.spacing;
        const slots = pickRecycled(pos, this.count, e.disk.length, e.position, e.sink, held);
        slots.forEach((i, k) => {
          for (let a = 0; a < 3; a++) {
            pos[4 * i + a] = e.position[a] + e.disk[k][a] + e.direction[a] * offset;
            vel[4 * i + a] = e.speed * e.direction[a];
          }
        });
        e.emitted += slots.length;
      }
    }
  }

  /**
   * Neighbours of each slot within h (fluid only, itself included), from the grid.
   * For tests and diagnostics; valid after updateForces().
   */
  neighbourCounts(): Uint32Array {
    const counts = new Uint32Array(this.count);
    const { positions: pos, rows, grid } = this;
    const starts = this.fluidSort.cellStarts;
    const h2 = this.kernels.h2;
    for (let i = 0; i < this.count; i++) {
      const rowCount = grid.neighbourRows(
        grid.axisCell(pos[4 * i], 0),
        grid.axisCell(pos[4 * i + 1], 1),
        grid.axisCell(pos[4 * i + 2], 2),
        rows,
      );
      let c = 0;
      for (let r = 0; r < rowCount; r++) {
        for (let j = starts[rows[2 * r]], end = starts[rows[2 * r + 1] + 1]; j < end; j++) {
          const dx = pos[4 * i] - pos[4 * j];
          const dy = pos[4 * i + 1] - pos[4 * j + 1];
          const dz = pos[4 * i + 2] - pos[4 * j + 2];
          if (dx * dx + dy * dy + dz * dz < h2) c++;
        }
      }
      counts[i] = c;
    }
    return counts;
  }
}
