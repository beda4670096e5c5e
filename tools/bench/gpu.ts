/**
 * npm run bench -- --gpu [--sizes 16k,65k,262k,1M] [--steps N] [--sort counting|bitonic|both]
 *   [--adapter auto|swiftshader|system]
 * The GPU solver's ms per step and particle-steps per second for each size and each neighbour
 * sort, on a dam-break block (fluid 1:2:1 against the wall of a tank 3× as long). Steps use one
 * fixed dt so both sorts do the same work; ms per step is wall time over N submitted steps until
 * the queue drains. The adapter that ran is named above the table and in its header line; on a
 * CPU emulation (SwiftShader) the figures are labelled as such.
 */
import { GpuSolver } from '../../src/fluid/gpu/gpuSolver';
import type { SortMethod } from '../../src/fluid/gpu/cellSorts';
import type { GpuContext } from '../../src/fluid/gpu/context';
import { ADAPTER_CHOICES, createNodeGpu } from '../../src/fluid/gpu/node';
import { GPU_BYTES_PER_PARTICLE } from '../../src/fluid/gpu/solverBuffers';
import { BufferReader } from '../../src/fluid/gpu/readback';
import { buildScene, type SceneDescription } from '../../src/fluid/scene';
import { describeMachine, mean, printTable } from './machine';
import { poolScene } from './cpu';

const SIZE_NAMES: Record<string, number> = {
  '16k': 16_384,
  '65k': 65_536,
  '262k': 262_144,
  '1M': 1_048_576,
  '4M': 4_194_304,
};

/** The flags of `npm run bench -- --gpu` (tools/bench/main.ts reads them), as given. */
export interface GpuBenchOptions {
  adapter?: string;
  sizes?: string;
  steps?: string;
  sort?: string;
}

/** A dam-break block of about `target` particles at spacing 1 cm. */
function blockScene(target: number): SceneDescription {
  const d = 0.01;
  const nx = Math.round(Math.cbrt(target / 2));
  const [w, h, z] = [nx * d, 2 * nx * d, nx * d];
  return {
    name: `bench-${target}`,
    domain: { min: [0, 0, 0], max: [3 * w + 3 * d, 1.2 * h + 3 * d, z + 2.3 * d] },
    spacing: d,
    fluid: [{ min: [0, 0, 0], max: [w + 2 * d, h + 2 * d, z + 2.3 * d] }],
    duration: 1,
    recordEvery: 1,
  };
}

interface Row {
  particles: number;
  sort: SortMethod;
  msPerStep: number;
  /** Sort + reorder alone. */
  sortMs: number;
  meanNeighbours: number;
}

async function measure(
  ctx: GpuContext,
  scene: SceneDescription,
  sort: SortMethod,
  steps: number,
): Promise<Row> {
  const setup = buildScene(scene, { memoryBudgetBytes: 64 * 1024 ** 3 });
  const solver = await GpuSolver.create(ctx, setup, { sort });
  try {
    const { counts } = await solver.readNeighbourCounts();
    const meanNeighbours = mean(counts);
    const dt = solver.stableTimeStep();
    solver.step(dt); // warm-up: first use of each pipeline
    await solver.finish();
    let t0 = performance.now();
    for (let s = 0; s < steps; s++) solver.step(dt);
    await solver.finish();
    const msPerStep = (performance.now() - t0) / steps;
    t0 = performance.now();
    for (let s = 0; s < steps; s++) solver.sortParticles();
    await solver.finish();
    const sortMs = (performance.now() - t0) / steps;
    return { particles: solver.count, sort, msPerStep, sortMs, meanNeighbours };
  } finally {
    solver.dispose();
  }
}

/** Read-back latency: a 16-byte copy and map on an idle queue, and a whole state read of `solver`. */
async function latency(ctx: GpuContext): Promise<{ smallMs: number; stateMs: number; particles: number }> {
  const solver = await GpuSolver.create(ctx, buildScene(blockScene(SIZE_NAMES['65k'])));
  try {
    solver.updateForces();
    await solver.finish();
    const reader = new BufferReader(ctx.device, 'bench');
    let t0 = performance.now();
    for (let i = 0; i < 10; i++) await reader.read([{ buffer: solver.buffers.stats, size: 16 }]);
    const smallMs = (performance.now() - t0) / 10;
    reader.dispose();
    t0 = performance.now();
    await solver.readState();
    return { smallMs, stateMs: performance.now() - t0, particles: solver.count };
  } finally {
    solver.dispose();
  }
}

/** `args`: the command line after --gpu, printed with the results. */
export async function runGpuBenchmark(options: GpuBenchOptions, args: readonly string[]): Promise<void> {
  const adapterArg = options.adapter ?? 'auto';
  const adapter = ADAPTER_CHOICES.find((c) => c === adapterArg);
  if (!adapter) throw new Error(`--adapter: expected ${ADAPTER_CHOICES.join(', ')}; got "${adapterArg}"`);
  const ctx = await createNodeGpu({ adapter });
  const label = ctx.emulated ? 'CPU emulation, not a GPU' : 'GPU';
  console.log(`GPU benchmark · adapter: ${ctx.adapterName} · ${label}`);
  console.log(`adapter choice: --adapter ${adapter} → ${ctx.selection.used} (${ctx.selection.reason})`);
  console.log(`machine: ${describeMachine()}`);
  console.log(`command: npm run bench -- --gpu ${args.join(' ')}`.trimEnd());
  const limits = ctx.device.limits;
  console.log(
    `largest particle count on this device: ${GpuSolver.maxParticles(limits)} (counting), ` +
      `${GpuSolver.maxParticles(limits, 'bitonic')} (bitonic); maxStorageBufferBindingSize ` +
      `${limits.maxStorageBufferBindingSize}, maxBufferSize ${limits.maxBufferSize}; ` +
      `~${GPU_BYTES_PER_PARTICLE} B/particle (+8 B padded keys for bitonic)`,
  );
  const defaultSizes = ctx.emulated ? '16k,65k,262k' : '16k,65k,262k,1M,4M';
  const sizes = (options.sizes ?? defaultSizes).split(',').map((s) => SIZE_NAMES[s] ?? Number(s));
  const steps = Number(options.steps ?? (ctx.emulated ? 3 : 20));
  const sortArg = options.sort ?? 'both';
  const sorts: SortMethod[] = sortArg === 'both' ? ['counting', 'bitonic'] : [sortArg as SortMethod];
  if (ctx.emulated && !options.sizes)
    console.log('1M and 4M skipped on CPU emulation (tens of seconds per step); pass --sizes 1M to force.');

  const rows: Row[] = [];
  for (const size of sizes) {
    for (const sort of sorts) {
      const row = await measure(ctx, blockScene(size), sort, steps);
      rows.push(row);
      console.error(
        `  measured ${row.particles} particles, ${sort}: ${row.msPerStep.toFixed(1)} ms/step, sort ${row.sortMs.toFixed(1)} ms`,
      );
    }
  }
  console.log(
    `\n${ctx.adapterName} (${label}): ms per step over ${steps} steps after one warm-up step; ` +
      'sort ms: sort + reorder alone',
  );
  printTable(
    [
      'particles',
      'sort',
      'ms/step',
      'particle-steps/s',
      'ns/particle-step',
      'neighbours',
      'ns/neighbour',
      'sort ms',
      'bitonic/counting (step, sort)',
    ],
    rows.map((r) => {
      const counting = rows.find((o) => o.particles === r.particles && o.sort === 'counting');
      const ratio =
        r.sort === 'bitonic' && counting
          ? `${(r.msPerStep / counting.msPerStep).toFixed(2)}, ${(r.sortMs / counting.sortMs).toFixed(2)}`
          : '';
      const ns = (r.msPerStep * 1e6) / r.particles;
      return [
        r.particles,
        r.sort,
        r.msPerStep.toFixed(2),
        ((r.particles * 1000) / r.msPerStep).toExponential(2),
        ns.toFixed(1),
        r.meanNeighbours.toFixed(1),
        (ns / r.meanNeighbours).toFixed(2),
        r.sortMs.toFixed(2),
        ratio,
      ];
    }),
  );
  const poolSizes = ctx.emulated ? [32_000] : [32_000, 128_000];
  const poolRows: (string | number)[][] = [];
  for (const size of poolSizes) {
    const plain = await measure(ctx, poolScene(size, false), 'counting', steps);
    const sphere = await measure(ctx, poolScene(size, true), 'counting', steps);
    const share = (sphere.msPerStep - plain.msPerStep) / sphere.msPerStep;
    poolRows.push([
      sphere.particles,
      sphere.meanNeighbours.toFixed(1),
      plain.msPerStep.toFixed(2),
      sphere.msPerStep.toFixed(2),
      (sphere.msPerStep - plain.msPerStep).toFixed(2),
      `${(share * 100).toFixed(1)}%`,
    ]);
  }
  console.log(
    `\n${ctx.adapterName}: a pool with a 700 kg/m³ sphere afloat against the same pool without it ` +
      '(samples placed and uploaded by the CPU, bodyForces + bodyForceReduce on the GPU)',
  );
  printTable(
    ['particles', 'neighbours', 'ms/step no body', 'ms/step sphere', 'bodies ms', 'bodies share'],
    poolRows,
  );
  const lat = await latency(ctx);
  console.log(
    `\nread-back latency (idle queue): 16-byte stats ${lat.smallMs.toFixed(2)} ms; whole state of ` +
      `${lat.particles} particles ${lat.stateMs.toFixed(1)} ms. In a running loop a read resolves after ` +
      `the steps queued before it, i.e. ≈ one step later plus this.`,
  );
  ctx.device.destroy();
}
