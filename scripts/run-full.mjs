// `npm run test:full`: the long checks of tests/suites.json as separate jobs on two lanes (the
// machines have two cores), longest first by their last measured time, so no core idles while
// one long file or route runs alone. Each unit file and each SPH route is its own job; the long
// browser files are one job (they share one build of the page). A job's output is printed when
// it ends; at the end a table of every job's wall time, and a non-zero exit if any failed.
import { spawn } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { parseArgs } from 'node:util';

// --without unit|browser|routes leaves a kind of job out (a local run whose routes were just recorded).
const { values } = parseArgs({
  options: {
    lanes: { type: 'string', default: '2' },
    without: { type: 'string', multiple: true, default: [] },
  },
});
const lanes = Number(values.lanes);
if (!Number.isInteger(lanes) || lanes < 1)
  throw new Error(`--lanes: a whole number ≥ 1, not ${values.lanes}`);
const suites = JSON.parse(readFileSync(new URL('../tests/suites.json', import.meta.url), 'utf8'));
const full = { ...process.env, EOE_SUITE: 'full' };

const jobs = [
  ...Object.entries(suites.unit).map(([file, { seconds }]) => ({
    kind: 'unit',
    name: file,
    seconds,
    command: ['npx', 'vitest', 'run', '--maxWorkers=1', file],
  })),
  {
    kind: 'browser',
    name: 'browser: ' + Object.keys(suites.browser).join(', '),
    seconds: Object.values(suites.browser).reduce((sum, { seconds }) => sum + seconds, 0),
    command: ['npx', 'vitest', 'run', '--maxWorkers=1', '--config', 'vitest.browser.config.ts'],
  },
  ...Object.entries(suites.routes).map(([level, { seconds }]) => ({
    kind: 'routes',
    name: `SPH route: ${level}`,
    seconds,
    command: ['npx', 'tsx', 'tools/replays/check.ts', '--sph', level],
  })),
]
  .filter((job) => !values.without.includes(job.kind))
  .sort((a, b) => b.seconds - a.seconds);

function run(job) {
  return new Promise((resolve) => {
    const started = performance.now();
    const child = spawn(job.command[0], job.command.slice(1), {
      env: full,
      stdio: ['ignore', 'pipe', 'pipe'],
    });
    let output = '';
    child.stdout.on('data', (chunk) => (output += chunk));
    child.stderr.on('data', (chunk) => (output += chunk));
    child.on('close', (code) => {
      const seconds = (performance.now() - started) / 1000;
      process.stdout.write(
        `> ${job.name}: ${code === 0 ? 'passed' : `FAILED (exit ${code})`} in ${seconds.toFixed(0)} s\n${output}\n`,
      );
      resolve({ ...job, ok: code === 0, took: seconds });
    });
  });
}

const started = performance.now();
const queue = [...jobs];
const results = [];
await Promise.all(
  Array.from({ length: lanes }, async () => {
    for (let job = queue.shift(); job; job = queue.shift()) results.push(await run(job));
  }),
);
console.log(
  `test:full: ${jobs.length} jobs on ${lanes} lanes in ${((performance.now() - started) / 1000).toFixed(0)} s`,
);
console.log('| job | expected (s) | took (s) | result |\n| --- | --- | --- | --- |');
for (const r of results)
  console.log(`| ${r.name} | ${r.seconds} | ${r.took.toFixed(0)} | ${r.ok ? 'passed' : 'FAILED'} |`);
process.exit(results.every((r) => r.ok) ? 0 : 1);
