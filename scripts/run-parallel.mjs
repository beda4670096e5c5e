// Runs npm scripts side by side (`node scripts/run-parallel.mjs lint typecheck`): lint and the type
// check each keep one core busy for 10–15 s, and the machines have two. Each script's output is
// printed when it ends, so the two do not interleave; exits non-zero if any of them failed.
import { spawn } from 'node:child_process';

const scripts = process.argv.slice(2);
const runs = scripts.map(
  (name) =>
    new Promise((resolve) => {
      const child = spawn('npm', ['run', '--silent', name], { stdio: ['ignore', 'pipe', 'pipe'] });
      let output = '';
      child.stdout.on('data', (chunk) => (output += chunk));
      child.stderr.on('data', (chunk) => (output += chunk));
      child.on('close', (code) => {
        process.stdout.write(`> ${name}${code === 0 ? '' : ` failed (exit ${code})`}\n${output}`);
        resolve(code === 0);
      });
    }),
);
const ok = await Promise.all(runs);
process.exit(ok.every(Boolean) ? 0 : 1);
