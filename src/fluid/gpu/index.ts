/**
 * The GPU fluid solver (docs/gpu-solver.md). Browser-safe: Node's device and shader loading
 * live in node.ts and nodeShaders.ts, and run.ts (runSceneOnGpu) defaults to them, so those are
 * imported directly where needed (tests, CLI, benchmark).
 */
export { GpuSolver, type GpuSolverOptions, type GpuFluidState } from './gpuSolver';
export { GpuDiffuse, type DiffuseBuffers } from './gpuDiffuse';
export { gpuContextFromDevice, requestGpuContext, solverDeviceLimits, type GpuContext } from './context';
export { GpuLimitError, passNeeds, solverNeeds, storageBufferCount, type PassNeeds } from './limits';
export { browserShaderFiles } from './browserShaders';
export type { SortMethod } from './cellSorts';
export type { StepStats } from './readback';
