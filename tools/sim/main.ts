/**
 * npm run sim -- SCENE.json [--out RESULT.json] [--solver wasm|js|gpu|cpu] [--adapter auto|swiftshader|system]
 * --solver: wasm, the CPU solver on its WASM SIMD kernels (src/fluid/wasm); js, on the TypeScript
 * reference kernels; gpu, the WGSL solver; cpu (the default), the CPU solver on the fastest kernels
 * that load here (wasm, else js). The GPU is never the default: headless it may be a software adapter.
 * Runs a scene headless, shows progress on stderr, writes the JSON result (docs/scene-format.md).
 * Bad input: one line on stderr naming the file, the field and the reason, exit code 2.
 */
import { writeFileSync } from 'node:fs';
import { Presets, SingleBar } from 'cli-progress';
import type { GpuContext } from '../../src/fluid/gpu/context';
import type { AdapterChoice } from '../../src/fluid/gpu/node';
import { runSceneOnCpu, type RunOptions, type SimulationResult } from '../../src/fluid/run';
import { CpuSolver } from '../../src/fluid/cpuSolver';
import { buildScene, SceneError, type SceneDescription } from '../../src/fluid/scene';
import { fluidKernelsFailure, fluidKernelsModule, type KernelChoice } from '../../src/fluid/wasm/wasmKernels';
import { exitIfUsageError, parseCli, UsageError } from '../cli';
import { loadSceneFile, memoryBudgetBytes } from './loadScene';

const USAGE =
  'usage: npm run sim -- SCENE.json [--out RESULT.json] [--solver wasm|js|gpu|cpu] [--adapter auto|swiftshader|system]';

/** The CPU solver's kernels for each --solver that names the CPU solver. */
const CPU_KERNELS: Record<string, KernelChoice> = { cpu: 'auto', wasm: 'wasm', js: 'js' };

/** --adapter: the GPU solver's adapter (default auto); an error with --solver cpu. */
function adapterChoice(solver: string, adapter: string | undefined): AdapterChoice | undefined {
  if (adapter === undefined) return solver === 'gpu' ? 'auto' : undefined;
  if (solver !== 'gpu') throw new UsageError('--adapter applies to --solver gpu only');
  const choices: AdapterChoice[] = ['auto', 'swiftshader', 'system'];
  const choice = choices.find((c) => c === adapter);
  if (!choice) throw new UsageError(`--adapter: expected ${choices.join(', ')}; got "${adapter}"`);
  return choice;
}

async function runOn(
  solver: string,
  context: GpuContext | undefined,
  scene: SceneDescription,
  options: RunOptions,
): Promise<SimulationResult> {
  if (solver in CPU_KERNELS) return runSceneOnCpu(scene, options);
  if (solver === 'gpu') {
    const { runSceneOnGpu } = await import('../../src/fluid/gpu/run');
    return runSceneOnGpu(scene, { ...options, context });
  }
  throw new UsageError(`--solver: expected "wasm", "js", "gpu" or "cpu", got "${solver}"`);
}

async function main(argv: string[]): Promise<void> {
  const parsed = parseCli(USAGE, {
    args: argv,
    allowPositionals: true,
    options: {
      out: { type: 'string' },
      solver: { type: 'string', default: 'cpu' },
      adapter: { type: 'string' },
    },
  });
  const [file, ...extra] = parsed.positionals;
  if (!file || extra.length > 0) throw new UsageError(USAGE);
  const solver = parsed.values.solver ?? 'cpu';
  const adapter = adapterChoice(solver, parsed.values.adapter);
  if (solver in CPU_KERNELS) {
    if (solver === 'wasm' && !fluidKernelsModule())
      throw new UsageError(`--solver wasm: the WASM kernels do not load here (${fluidKernelsFailure()})`);
    // Before buildScene: its settling runs the CPU solver too.
    CpuSolver.defaultKernels = CPU_KERNELS[solver];
  } else if (solver !== 'gpu') {
    throw new UsageError(`--solver: expected "wasm", "js", "gpu" or "cpu", got "${solver}"`);
  }
  const scene = loadSceneFile(file);
  const unsunk = scene.emitters?.findIndex((e) => !e.sink) ?? -1;
  if (solver === 'gpu' && unsunk >= 0)
    throw new UsageError(
      `${file}: field emitters[${unsunk}].sink: the GPU solver takes emitted particles from a sink box (or run it with --solver cpu)`,
    );
  const budget = memoryBudgetBytes();
  let setup;
  try {
    setup = buildScene(scene, { memoryBudgetBytes: budget });
  } catch (e) {
    if (e instanceof SceneError) throw new UsageError(`${file}: ${e.message}`);
    throw e;
  }

  if (solver in CPU_KERNELS) {
    // Named once the scene is good: a bad one's error stays the only line on stderr.
    const kernels = solver === 'js' || !fluidKernelsModule() ? 'TypeScript' : 'WASM SIMD';
    process.stderr.write(`solver: CPU, ${kernels} kernels\n`);
  }
  let context: GpuContext | undefined;
  if (adapter) {
    // Made here, not by runSceneOnGpu, to honour --adapter and to name the adapter before the bar starts.
    const { createNodeGpu } = await import('../../src/fluid/gpu/node');
    const ctx = await createNodeGpu({ adapter });
    process.stderr.write(`adapter: ${ctx.adapterName} (${ctx.selection.reason})\n`);
    context = ctx;
  }

  const bar = new SingleBar(
    {
      stream: process.stderr,
      format: `${scene.name ?? file} [{bar}] {percentage}% | ETA {eta}s`,
      noTTYOutput: true,
      notTTYSchedule: 5000,
    },
    Presets.shades_classic,
  );
  bar.start(100, 0);
  let lastRedraw = Date.now();
  let lastFraction = 0;
  let result: SimulationResult;
  try {
    result = await runOn(solver, context, scene, {
      memoryBudgetBytes: budget,
      setup,
      onProgress: (fraction) => {
        bar.update(Math.round(fraction * 100));
        // The solver keeps the event loop busy, so the bar's own redraw timer never fires: redraw here,
        // twice a second on a terminal, every 10 % in a log.
        const now = Date.now();
        const due = process.stderr.isTTY
          ? now - lastRedraw > 500
          : Math.floor(fraction * 10) > Math.floor(lastFraction * 10);
        lastFraction = fraction;
        if (due) {
          lastRedraw = now;
          bar.render();
        }
      },
    });
  } finally {
    bar.stop();
    context?.device.destroy();
  }
  const json = JSON.stringify(result, null, 1);
  if (parsed.values.out) writeFileSync(parsed.values.out, json + '\n');
  else process.stdout.write(json + '\n');
  if (result.error) {
    process.stderr.write(`${file}: ${result.error}\n`);
    process.exitCode = 1;
  }
}

main(process.argv.slice(2)).catch((e: unknown) => {
  exitIfUsageError(e);
  process.stderr.write(`internal error: ${(e as Error).stack ?? e}\n`);
  process.exit(1);
});
