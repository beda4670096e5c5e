/**
 * Records the shipped replays: `npx tsx tools/replays/record.ts [--water analytic|cpu[:low|medium|high|worker]] [level-id…]`.
 * Runs each level's autopilot route in Node (NullEngine + Havok) and writes
 * replays/<level-id>.json when the route reaches the goal; fails otherwise.
 * With `--water cpu` the pools are the CPU SPH solver (low quality unless named), not the
 * analytic fallback, and the replay goes to replays/sph/<level-id>.json: slow (a level with
 * pools takes 0.1–0.4 s a tick), so no test plays these back; they show that each route
 * reaches the goal on the real water. `cpu:worker` is the water a browser without WebGPU plays on
 * (low quality, at most WORKER_POOL_BUDGET particles a pool): coarser, 5–20× cheaper a tick.
 */
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import type { Quality as WaterQuality } from '../../src/core/quality';
import { parseLevel } from '../../src/game/levels/parseLevel';
import { loadHavokNode } from '../../src/physics/havokNode';
import { recordRoute } from './playRoute';
import { exitWithUsageError, parseCli } from '../cli';
import { ROUTES } from './routes';
import { WORKER_POOL_BUDGET } from '../../src/game/water/particleBudget';

const USAGE = 'usage: npm run replays:record -- [--water analytic|cpu[:low|medium|high|worker]] [level-id…]';
const cli = parseCli(USAGE, {
  allowPositionals: true,
  options: { water: { type: 'string', default: 'analytic' } },
});
const waterArg = cli.values.water;
const [waterMode, waterQuality = 'low'] = waterArg.split(':');
if (waterMode !== 'analytic' && waterMode !== 'cpu')
  exitWithUsageError(`--water: expected analytic or cpu, got "${waterArg}"\n${USAGE}`);
if (!['low', 'medium', 'high', 'worker'].includes(waterQuality))
  exitWithUsageError(`--water cpu:<quality>: expected low, medium, high or worker\n${USAGE}`);
const water =
  waterMode !== 'cpu'
    ? { mode: 'analytic' as const }
    : waterQuality === 'worker'
      ? { mode: 'cpu' as const, quality: 'low' as const, budget: WORKER_POOL_BUDGET }
      : { mode: 'cpu' as const, quality: waterQuality as WaterQuality };
const outDir = water.mode === 'cpu' ? 'replays/sph' : 'replays';
const ids = cli.positionals.length > 0 ? cli.positionals : Object.keys(ROUTES);
const verbose = process.env.VERBOSE === '1';
const havok = await loadHavokNode();
let failed = false;
for (const id of ids) {
  const file = `levels/${id}.json`;
  const level = parseLevel(readFileSync(file, 'utf8'), file);
  const replay = await recordRoute(
    level,
    ROUTES[id],
    havok,
    undefined,
    verbose ? (l) => console.log(`  ${l}`) : undefined,
    water,
  );
  const result = replay.result;
  console.log(
    `${id}: ${result?.status} in ${result?.elapsedSeconds.toFixed(2)} s, ${replay.ticks} ticks, ${replay.segments.length} segments`,
  );
  if (result?.status !== 'complete') {
    failed = true;
    continue;
  }
  mkdirSync(outDir, { recursive: true });
  writeFileSync(`${outDir}/${id}.json`, JSON.stringify(replay) + '\n');
}
process.exit(failed ? 1 : 0);
