/**
 * npm run bench [-- --quick] [-- --gpu [--adapter auto|swiftshader|system]] (GPU options: tools/bench/gpu.ts)
 *   [-- --game [--frames N] [--levels a,b] [--qualities low,medium,high]] (tools/bench/game.ts)
 * Timings are not tests: this prints tables with the machine and the command, and compares
 * variants as ratios measured in the same run.
 */
import { readFileSync } from 'node:fs';
import { parseScene } from '../../src/fluid/scene';
import { runBodiesBenchmark, runCpuBenchmark, runWarpComparison } from './cpu';
import { describeMachine } from './machine';

async function main(args: string[]): Promise<void> {
  console.log(`command: npm run bench -- ${args.join(' ')}`.trimEnd());
  console.log(`machine: ${describeMachine()}`);
  if (args.includes('--adapter') && !args.includes('--gpu'))
    throw new Error('--adapter applies to --gpu only');
  if (args.includes('--game')) {
    const { runGameBenchmark } = await import('./game');
    await runGameBenchmark(args.filter((a) => a !== '--game'));
    return;
  }
  if (args.includes('--gpu')) {
    // Loaded only here, so the CPU benchmark never touches WebGPU.
    const gpuModule = './gpu';
    const { runGpuBenchmark } = (await import(gpuModule)) as {
      runGpuBenchmark: (args: string[]) => Promise<void>;
    };
    await runGpuBenchmark(args.filter((a) => a !== '--gpu'));
    return;
  }
  const quick = args.includes('--quick');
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
