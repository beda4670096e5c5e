/**
 * Plays the shipped replays back in Node and checks each reaches the goal on its recorded states:
 * `npx tsx tools/replays/check.ts [--sph] [level-id…]` (`npm run replays:check`).
 * Without --sph: replays/<id>.json, on the analytic water (the unit tests do this too). With
 * --sph: replays/sph/<id>.json on the CPU SPH water at the quality each was recorded at; slow
 * (0.1–0.4 s a tick, 10–25 minutes a level), so no test runs it. Exits 1 when a replay falls short
 * of the goal or its ball strays more than 1 mm from the recorded states.
 */
import { existsSync, readFileSync } from 'node:fs';
import { parseLevel } from '../../src/game/levels/parseLevel';
import { parseReplay } from '../../src/game/replay/replayFormat';
import { loadHavokNode } from '../../src/physics/havokNode';
import { playReplay } from './playRoute';
import { parseCli } from '../cli';
import { ROUTES } from './routes';

const TOLERANCE = 1e-3;
const USAGE = 'usage: npm run replays:check -- [--sph] [level-id…]';
const cli = parseCli(USAGE, { allowPositionals: true, options: { sph: { type: 'boolean', default: false } } });
const sph = cli.values.sph;
const ids = cli.positionals;
const dir = sph ? 'replays/sph' : 'replays';
const havok = await loadHavokNode();
let failed = false;
for (const id of ids.length > 0 ? ids : Object.keys(ROUTES)) {
  const file = `${dir}/${id}.json`;
  if (!existsSync(file)) {
    if (ids.length > 0) {
      console.log(`${id}: no ${file}`);
      failed = true;
    }
    continue;
  }
  const replay = parseReplay(readFileSync(file, 'utf8'));
  const level = parseLevel(readFileSync(`levels/${id}.json`, 'utf8'), `levels/${id}.json`);
  const started = performance.now();
  const { end, drift, events } = await playReplay(level, replay, havok, TOLERANCE);
  // A pool the watchdog rebuilt shows the player "water was reset": a route should not need one.
  const resets = events.filter((type) => type === 'waterReset').length;
  const recorded = replay.result?.elapsedSeconds;
  const ok = end.status === 'complete' && drift.firstTickOver === null;
  failed ||= !ok;
  console.log(
    `${id} (${replay.water}${replay.water === 'cpu' ? ` ${replay.waterQuality ?? 'low'}` : ''}${replay.waterBudget ? `, ≤ ${replay.waterBudget} a pool` : ''}): ${end.status} in ${end.elapsedSeconds.toFixed(2)} s` +
      ` (recorded ${recorded?.toFixed(2) ?? '?'} s); drift at most ${(drift.maxError * 1000).toFixed(2)} mm` +
      (drift.firstTickOver === null ? '' : `, over ${TOLERANCE * 1000} mm from tick ${drift.firstTickOver}`) +
      (resets > 0 ? `; the water was reset ${resets} time${resets > 1 ? 's' : ''}` : '') +
      `; ${((performance.now() - started) / 1000).toFixed(0)} s of wall time`,
  );
}
process.exit(failed ? 1 : 0);
