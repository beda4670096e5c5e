/**
 * Records the shipped replays: `npx tsx tools/replays/record.ts [level-id…]`.
 * Runs each level's autopilot route in Node (NullEngine + Havok) and writes
 * replays/<level-id>.json when the route reaches the goal; fails otherwise.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { parseLevel } from '../../src/game/levels/parseLevel';
import { loadHavokNode } from '../../src/physics/havokNode';
import { recordRoute } from './playRoute';
import { ROUTES } from './routes';

const ids = process.argv.slice(2).length > 0 ? process.argv.slice(2) : Object.keys(ROUTES);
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
  );
  const result = replay.result;
  console.log(
    `${id}: ${result?.status} in ${result?.elapsedSeconds.toFixed(2)} s, ${replay.ticks} ticks, ${replay.segments.length} segments`,
  );
  if (result?.status !== 'complete') {
    failed = true;
    continue;
  }
  writeFileSync(`replays/${id}.json`, JSON.stringify(replay) + '\n');
}
process.exit(failed ? 1 : 0);
