/**
 * The fluid engine: SPH in SI units, a CPU reference solver, the scene format.
 * Imports nothing from Babylon (lint-enforced), so it runs in Node and in any page.
 */
export { SphKernels } from './kernels';
export * from './params';
export { GridGeometry, CellSort, gather } from './grid';
export {
  createBoundaryParticles,
  boundarySheetInset,
  boundaryPressureCorrection,
  wallRestOffset,
} from './boundary';
export { sampleOrientedBoxSurface, sampleSphereSurface, rampBox, type OrientedBox } from './geometry';
export { RigidBody, type RigidBodySetup, type RigidBodyState, type BodyForce } from './bodies';
export { CpuSolver, FluidUnstableError, type FluidSetup } from './cpuSolver';
export {
  loadFluidKernels,
  fluidKernelsModule,
  wasmSimdSupported,
  type KernelChoice,
} from './wasm/wasmKernels';
export * from './diagnostics';
export * from './scene';
export * from './run';
// The shared vocabulary, re-exported for the engine's users.
export type { Vec3 } from '../core/vec';
export type { Box } from '../core/box';
export type { Quat } from '../core/quat';
