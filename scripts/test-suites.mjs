// Runs the unit (Node) and browser (headless Chromium) suites side by side and fails if either
// fails. They are both CPU-bound, but the browser suite runs one file at a time while the unit
// suite's two workers wait on their longest files, so together they finish sooner than in turn.
// Each line is prefixed with its suite; each suite's summary is repeated at the end.
import { spawn } from 'node:child_process';

const suites = [
  { name: 'unit', args: ['vitest', 'run'] },
  { name: 'browser', args: ['vitest', 'run', '--config', 'vitest.browser.config.ts'] },
];

function run({ name, args }) {
  return new Promise((resolve) => {
    const child = spawn('npx', args, { env: { ...process.env, FORCE_COLOR: '0' } });
    const tail = [];
    const forward = (stream, out) => {
      let pending = '';
      stream.on('data', (chunk) => {
        const lines = (pending + chunk).split('\n');
        pending = lines.pop();
        for (const line of lines) {
          out.write(`[${name}] ${line}\n`);
          tail.push(line);
          if (tail.length > 12) tail.shift();
        }
      });
      stream.on('end', () => pending && out.write(`[${name}] ${pending}\n`));
    };
    forward(child.stdout, process.stdout);
    forward(child.stderr, process.stderr);
    child.on('close', (code) => resolve({ name, code: code ?? 1, tail }));
  });
}

const results = await Promise.all(suites.map(run));
for (const r of results)
  console.log(`\n── ${r.name}: ${r.code === 0 ? 'passed' : `FAILED (exit ${r.code})`}\n${r.tail.join('\n')}`);
process.exit(results.some((r) => r.code !== 0) ? 1 : 0);
