/**
 * npm run bench:planks [-- --seconds 20] [--quality low|medium|high]
 * How still level 4's floating bridge lies with nothing on it (issue 17: under 0.01 m/s rms after
 * settling): the level without its ferry raft (whose wake is a real wave), the ball held 40 m up,
 * on the CPU water, once on the game's coupling (the force two ticks late, the in-flight offsets)
 * and once lock-step (lag 0). Per second of play, over the twelve planks: the rms and largest speed
 * of their displacement per tick, and the rms of Havok's angular velocity. A report, not a test.
 */
import { readFileSync } from 'node:fs';
import { TICK_RATE } from '../../src/core/constants';
import { NEUTRAL_INPUT } from '../../src/core/input';
import type { Vec3 } from '../../src/core/vec';
import { loadFluidKernels } from '../../src/fluid/wasm/wasmKernels';
import { floatingBodies } from '../../src/game/levels/floatingBodies';
import { parseLevel } from '../../src/game/levels/parseLevel';
import { createHeadlessSimulation } from '../../src/game/simulation/headless';
import { CpuFluidPool } from '../../src/game/water/fluidPool';
import type { PoolFactory } from '../../src/game/water/levelWater';
import type { WaterQuality } from '../../src/core/quality';
import { loadHavokNode } from '../../src/physics/havokNode';
import { exitWithUsageError, parseCli } from '../cli';
import { describeMachine, printTable } from './machine';

const USAGE = 'usage: npm run bench:planks [-- --seconds 20] [--quality low|medium|high]';
const { values } = parseCli(USAGE, {
  options: { seconds: { type: 'string', default: '20' }, quality: { type: 'string', default: 'low' } },
});
const seconds = Number(values.seconds);
if (!Number.isInteger(seconds) || seconds < 1) exitWithUsageError(`--seconds: a whole number ≥ 1\n${USAGE}`);
if (!['low', 'medium', 'high'].includes(values.quality))
  exitWithUsageError(`--quality: low, medium or high\n${USAGE}`);
const quality = values.quality as WaterQuality;

const raw = JSON.parse(readFileSync('levels/level-4.json', 'utf8')) as { elements: { type: string }[] };
raw.elements = raw.elements.filter((e) => e.type !== 'raft');
const level = parseLevel(raw, 'levels/level-4.json (its raft taken out)');
const planks = floatingBodies(level)
  .map((b, i) => [b, i] as const)
  .filter(([b]) => b.id.startsWith('moat-bridge-'))
  .map(([, i]) => i);

interface Second {
  rms: number;
  max: number;
  spin: number;
}

async function run(lockStep: boolean): Promise<Second[]> {
  await loadFluidKernels();
  const havok = await loadHavokNode();
  const lockStepPool: PoolFactory = (pool) => Promise.resolve(new CpuFluidPool(pool, 0));
  const { sim, dispose } = await createHeadlessSimulation(level, havok, undefined, {
    water: lockStep ? lockStepPool : 'cpu',
    waterQuality: quality,
  });
  // A pool that fails to start leaves the level on the analytic water: no numbers from that.
  if (!sim.fluidWater) throw new Error('level 4 runs on the analytic water: its pools did not start');
  const [x, , z] = level.spawn.position;
  const out: Second[] = [];
  let last: Vec3[] = sim.floatingBodyStates().map((b) => b.position);
  try {
    for (let s = 0; s < seconds; s++) {
      let sum = 0;
      let max = 0;
      let spin = 0;
      for (let t = 0; t < TICK_RATE; t++) {
        sim.placeBall([x, 40, z]);
        sim.tick(NEUTRAL_INPUT);
        sim.drainEvents();
        const states = sim.floatingBodyStates();
        for (const i of planks) {
          const speed2 = states[i].position.reduce(
            (acc, p, a) => acc + ((p - last[i][a]) * TICK_RATE) ** 2,
            0,
          );
          sum += speed2;
          max = Math.max(max, Math.sqrt(speed2));
          spin += states[i].angularVelocity.reduce((acc, w) => acc + w * w, 0);
        }
        last = states.map((b) => b.position);
      }
      const n = TICK_RATE * planks.length;
      out.push({ rms: Math.sqrt(sum / n), max, spin: Math.sqrt(spin / n) });
    }
  } finally {
    dispose();
  }
  return out;
}

console.log(`command: npm run bench:planks -- --seconds ${seconds} --quality ${quality}`);
console.log(`machine: ${describeMachine()}`);
const game = await run(false);
const lock = await run(true);
console.log(`\nlevel 4 without its raft, ${planks.length} planks, CPU water at ${quality}; m/s and rad/s`);
printTable(
  ['second', 'game rms', 'game max', 'game ω rms', 'lock-step rms', 'lock-step max', 'lock-step ω rms'],
  game.map((g, s) => [
    s + 1,
    g.rms.toFixed(4),
    g.max.toFixed(3),
    g.spin.toFixed(4),
    lock[s].rms.toFixed(4),
    lock[s].max.toFixed(3),
    lock[s].spin.toFixed(4),
  ]),
);
