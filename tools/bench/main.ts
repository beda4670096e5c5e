/**
 * npm run bench [-- --quick] [-- --gpu [--adapter auto|swiftshader|system]] (GPU options: tools/bench/gpu.ts)
 *   [-- --game [--frames N] [--levels a,b] [--qualities low,medium,high]] (tools/bench/game.ts)
 *   [-- --worker-budget [--budgets a,b] [--ticks N]] (tools/bench/workerBudget.ts)
 * Timings are not tests: this prints tables with the machine and the command, and compares
 * variants as ratios measured in the same run.
 */
import { readFileSync } from 'node:fs';
import { parseScene } from '../../src/fluid/scene';
import { exitWithUsageError, parseCli } from '../cli';
import { runBodiesBenchmark, runCpuBenchmark, runWarpComparison } from './cpu';
import type { GpuBenchOptions } from './gpu';
import { describeMachine } from './machine';

const USAGE = `usage: npm run bench [-- --quick]
       npm run bench -- --gpu [--sizes 16k,65k,262k,1M] [--steps N] [--sort counting|bitonic|both] [--adapter auto|swiftshader|system]
       npm run bench -- --game [--frames N] [--levels a,b] [--qualities low,medium,high]
       npm run bench -- --worker-budget [--budgets 1024,2048,3072,4096,6144,8192] [--ticks N]`;

/** Each benchmark's own flags: one given to another benchmark is an error. */
const FLAGS_OF = {
  cpu: ['quick'],
  gpu: ['adapter', 'sizes', 'steps', 'sort'],
  game: ['frames', 'levels', 'qualities'],
  workerBudget: ['budgets', 'ticks'],
} as const;
const FOR_WHICH = {
  cpu: 'the CPU benchmark (no --gpu, --game or --worker-budget)',
  gpu: '--gpu',
  game: '--game',
  workerBudget: '--worker-budget',
};

async function main(args: string[]): Promise<void> {
  const { values } = parseCli(USAGE, {
    args,
    options: {
      quick: { type: 'boolean' },
      gpu: { type: 'boolean' },
      game: { type: 'boolean' },
      'worker-budget': { type: 'boolean' },
      budgets: { type: 'string' },
      ticks: { type: 'string' },
      adapter: { type: 'string' },
      sizes: { type: 'string' },
      steps: { type: 'string' },
      sort: { type: 'string' },
      frames: { type: 'string' },
      levels: { type: 'string' },
      qualities: { type: 'string' },
    },
  });
  const modes = [values.gpu && 'gpu', values.game && 'game', values['worker-budget'] && 'workerBudget'];
  const chosen = modes.filter((m): m is 'gpu' | 'game' | 'workerBudget' => typeof m === 'string');
  if (chosen.length > 1) exitWithUsageError(`--gpu, --game and --worker-budget: choose one\n${USAGE}`);
  const mode = chosen[0] ?? 'cpu';
  for (const [other, flags] of Object.entries(FLAGS_OF)) {
    const given = other === mode ? undefined : flags.find((f) => values[f] !== undefined);
    if (given)
      exitWithUsageError(`--${given} applies to ${FOR_WHICH[other as keyof typeof FLAGS_OF]} only\n${USAGE}`);
  }
  console.log(`command: npm run bench -- ${args.join(' ')}`.trimEnd());
  console.log(`machine: ${describeMachine()}`);
  if (mode === 'workerBudget') {
    const { runWorkerBudgetBenchmark } = await import('./workerBudget');
    await runWorkerBudgetBenchmark(values);
    return;
  }
  if (mode === 'game') {
    const { runGameBenchmark } = await import('./game');
    await runGameBenchmark(values);
    return;
  }
  if (mode === 'gpu') {
    // Loaded only here, so the CPU benchmark never touches WebGPU.
    const gpuModule = './gpu';
    const { runGpuBenchmark } = (await import(gpuModule)) as {
      runGpuBenchmark: (options: GpuBenchOptions, args: readonly string[]) => Promise<void>;
    };
    await runGpuBenchmark(
      values,
      args.filter((a) => a !== '--gpu'),
    );
    return;
  }
  const quick = values.quick === true;
  runCpuBenchmark(quick);
  runBodiesBenchmark(quick);
  const warp = parseScene(
    JSON.parse(readFileSync(new URL('../../scenes/warp-example-sph.json', import.meta.url), 'utf8')),
  );
  runWarpComparison(warp, quick ? 5 : 30);
  console.log(`\nmachine after the run: ${describeMachine()}`);
}

main(process.argv.slice(2)).catch((e: unknown) => {
  console.error(e);
  process.exit(1);
});
