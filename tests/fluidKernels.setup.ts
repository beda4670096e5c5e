import { CpuSolver } from '../src/fluid/cpuSolver';

// EOE_FLUID_KERNELS=js|wasm|auto: which kernels CPU solvers get when a test names none (default
// auto: WASM where it loads), so any test file can be run on the TypeScript reference kernels too.
const choice = process.env.EOE_FLUID_KERNELS;
if (choice === 'js' || choice === 'wasm' || choice === 'auto') CpuSolver.defaultKernels = choice;
else if (choice !== undefined)
  throw new Error(`EOE_FLUID_KERNELS: expected js, wasm or auto, got "${choice}"`);
