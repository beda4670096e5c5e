/**
 * fluid-check.html: the GPU fluid solver on the page's own WebGPU (navigator.gpu), checked
 * against the CPU reference on the same scene. Shows the numbers, and exposes them as
 * `window.fluidCheck` for the browser test. Proves the solver API serves the browser as well as Node.
 */
import { CpuSolver } from '../fluid/cpuSolver';
import { browserShaderFiles } from '../fluid/gpu/browserShaders';
import { requestGpuContext } from '../fluid/gpu/context';
import { GpuSolver } from '../fluid/gpu/gpuSolver';
import { buildScene, parseScene } from '../fluid/scene';
import { loadFluidKernels } from '../fluid/wasm/wasmKernels';
import { maxDensityError, meanDisplacement, meanPositionDifference } from './compare';

export interface FluidCheckReport {
  adapter: string;
  emulated: boolean;
  particles: number;
  steps: number;
  maxDensityError: number;
  meanPositionDifferenceOverSpacing: number;
  /** How far the fluid moved (mean displacement / spacing): the comparison means something only if large. */
  meanDisplacementOverSpacing: number;
  nonFinite: number;
  escaped: number;
  /** The CPU reference's kernels on this page: wasm once loadFluidKernels() resolved, else js. */
  cpuKernels?: 'js' | 'wasm';
  error?: string;
}

declare global {
  interface Window {
    fluidCheck?: FluidCheckReport;
  }
}

const SPACING = 0.02;
const STEPS = 100;
const TIME_STEP = 6e-4;

async function run(): Promise<FluidCheckReport> {
  const scene = parseScene({
    name: 'browser-dam-break',
    domain: { min: [0, 0, 0], max: [0.5, 0.35, 0.16] },
    spacing: SPACING,
    fluid: [{ min: [0, 0, 0], max: [0.2, 0.24, 0.16] }],
    params: { timeStep: TIME_STEP },
    duration: STEPS * TIME_STEP,
    recordEvery: STEPS * TIME_STEP,
  });
  // The CPU solver on its WASM kernels where they load (compiled asynchronously: this is a page's main thread).
  await loadFluidKernels();
  const setup = buildScene(scene);
  const ctx = await requestGpuContext(navigator.gpu, browserShaderFiles);
  const gpu = await GpuSolver.create(ctx, setup);
  const cpu = new CpuSolver(setup);
  cpu.updateForces();
  gpu.updateForces();
  const densityError = maxDensityError(cpu, await gpu.readState());
  for (let s = 0; s < STEPS; s++) {
    cpu.step();
    gpu.step();
  }
  const state = await gpu.readState();
  const report: FluidCheckReport = {
    adapter: ctx.adapterName,
    emulated: ctx.emulated,
    particles: gpu.count,
    steps: STEPS,
    maxDensityError: densityError,
    meanPositionDifferenceOverSpacing: meanPositionDifference(cpu, state) / SPACING,
    meanDisplacementOverSpacing: meanDisplacement(setup.positions, cpu) / SPACING,
    nonFinite: state.stats.nonFinite,
    escaped: state.stats.escaped,
    cpuKernels: cpu.kernelBackend,
  };
  gpu.dispose();
  ctx.device.destroy();
  return report;
}

function show(report: FluidCheckReport): void {
  const rows = Object.entries(report)
    .map(([k, v]) => `<tr><th>${k}</th><td>${typeof v === 'number' ? v.toPrecision(4) : String(v)}</td></tr>`)
    .join('');
  const target = document.getElementById('result');
  if (target) target.innerHTML = `<table class="${report.error ? 'fail' : ''}">${rows}</table>`;
}

run()
  .catch((e: unknown) => ({
    adapter: 'none',
    emulated: false,
    particles: 0,
    steps: 0,
    maxDensityError: NaN,
    meanPositionDifferenceOverSpacing: NaN,
    meanDisplacementOverSpacing: NaN,
    nonFinite: 0,
    escaped: 0,
    error: (e as Error).message,
  }))
  .then((report) => {
    window.fluidCheck = report;
    show(report);
  });
