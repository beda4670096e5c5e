/**
 * npm run bench -- --worker-budget [--budgets 1024,2048,3072,4096,6144,8192] [--ticks N]
 * What a tick of the fallback's water costs at each per-pool particle budget (WORKER_POOL_BUDGET):
 * level 3's largest pool at low quality coarsened to the budget, stepped by CpuFluidPool as the Web
 * Worker steps it, one thread, with the ball in it (a pool with nobody in reach sleeps and costs
 * nothing): afloat and still, then stirred (driven up and down 0.3 m at 1 Hz, up to 1.9 m/s: the
 * moving water shortens the CFL sub-steps, as a splash does). After the pool's relaxed start, the
 * median of `ticks` ticks. The water keeps real time when a tick costs under 1/120 s (the worker has
 * a core of its own); above, ticks are held.
 */
import { readFileSync } from 'node:fs';
import { TICK_RATE } from '../../src/core/constants';
import { CpuSolver } from '../../src/fluid/cpuSolver';
import { loadFluidKernels } from '../../src/fluid/wasm/wasmKernels';
import { parseLevel } from '../../src/game/levels/parseLevel';
import { BALL_MATERIALS } from '../../src/game/rules/materials';
import { CpuFluidPool, POOL_RELAX_SECONDS, type CoupledBodyState } from '../../src/game/water/fluidPool';
import { WORKER_POOL_BUDGET } from '../../src/game/water/particleBudget';
import { poolScenes } from '../../src/game/water/poolScene';
import type { Vec3 } from '../../src/core/vec';
import { mean, printTable } from './machine';

export interface WorkerBudgetOptions {
  budgets?: string;
  ticks?: string;
}

const REAL_TIME_MS = 1000 / TICK_RATE;

export async function runWorkerBudgetBenchmark(options: WorkerBudgetOptions): Promise<void> {
  const budgets = (options.budgets ?? '1024,2048,3072,4096,6144,8192').split(',').map(Number);
  const ticks = Number(options.ticks ?? 240);
  if (budgets.some((b) => !Number.isInteger(b) || b < 64) || !(ticks >= 10))
    throw new Error('--budgets: whole numbers of at least 64; --ticks: at least 10');
  const kernels = (await loadFluidKernels()) ? 'wasm' : 'js';
  CpuSolver.defaultKernels = kernels;
  const level = parseLevel(readFileSync('levels/level-3.json', 'utf8'), 'levels/level-3.json');
  const wood = BALL_MATERIALS.wood;
  const rows: (string | number)[][] = [];
  for (const budget of budgets)
    for (const stirred of [false, true]) {
      const scenes = poolScenes(level, 'low', undefined, budget);
      const largest = scenes.reduce((a, b) => (volumeOf(b.water) > volumeOf(a.water) ? b : a));
      const pool = new CpuFluidPool(largest);
      const { min, max } = largest.water;
      // Wood afloat in the middle: its centre 0.2·R over the surface (70% submerged).
      const afloat: Vec3 = [(min[0] + max[0]) / 2, max[1] + 0.2 * wood.radius, (min[2] + max[2]) / 2];
      const ballAt = (t: number): CoupledBodyState => {
        const phase = (2 * Math.PI * t) / TICK_RATE;
        const [y, vy] = stirred ? [0.3 * Math.sin(phase), 0.3 * 2 * Math.PI * Math.cos(phase)] : [0, 0];
        return { ...stateAt([afloat[0], afloat[1] + y, afloat[2]]), velocity: [0, vy, 0] };
      };
      const parked = largest.parked.map(stateAt);
      const relax = (POOL_RELAX_SECONDS + 0.5) * TICK_RATE;
      for (let t = 0; t < relax; t++) pool.tick([stateAt(afloat), ...parked.slice(1)]);
      const ms: number[] = [];
      let subSteps = 0;
      for (let t = 0; t < ticks; t++) {
        const bodies = [ballAt(t), ...parked.slice(1)];
        const started = performance.now();
        pool.tick(bodies);
        ms.push(performance.now() - started);
        subSteps += pool.info().subSteps;
      }
      ms.sort((a, b) => a - b);
      const median = ms[Math.floor(ms.length / 2)];
      const neighbours = mean(pool.solver.neighbourCounts());
      const particles = pool.solver.count;
      const steps = subSteps / ticks;
      rows.push([
        budget,
        stirred ? 'stirred' : 'afloat',
        particles,
        largest.scene.spacing.toFixed(3),
        neighbours.toFixed(1),
        steps.toFixed(1),
        median.toFixed(2),
        ((median * 1e6) / (particles * steps)).toFixed(0),
        ((median * 1e6) / (particles * steps * neighbours)).toFixed(1),
        `${Math.min(100, (100 * REAL_TIME_MS) / median).toFixed(0)}%`,
      ]);
      pool.dispose();
    }
  console.log(
    `\nlevel 3's largest pool, low quality, at most the budget's particles; the ball afloat or stirred; ${kernels} kernels; median of ${ticks} ticks (shipped budget: ${WORKER_POOL_BUDGET})`,
  );
  printTable(
    [
      'budget',
      'ball',
      'particles',
      'spacing m',
      'neighbours',
      'sub-steps',
      'ms/tick',
      'ns/p/step',
      'ns/neighbour',
      'real time',
    ],
    rows,
  );
}

function volumeOf(b: { min: readonly number[]; max: readonly number[] }): number {
  return (b.max[0] - b.min[0]) * (b.max[1] - b.min[1]) * (b.max[2] - b.min[2]);
}

function stateAt(position: readonly number[]): CoupledBodyState {
  return {
    position: [position[0], position[1], position[2]],
    orientation: [0, 0, 0, 1],
    velocity: [0, 0, 0],
    angularVelocity: [0, 0, 0],
  };
}
