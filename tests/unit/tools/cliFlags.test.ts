import { execFile } from 'node:child_process';
import { promisify } from 'node:util';
import { describe, expect, it } from 'vitest';

const run = promisify(execFile);

/** Every CLI under tools/ (package.json's scripts run them) and how its usage line starts. */
const CLIS: [script: string, usage: string][] = [
  ['tools/sim/main.ts', 'usage: npm run sim --'],
  ['tools/replays/check.ts', 'usage: npm run replays:check --'],
  ['tools/replays/record.ts', 'usage: npm run replays:record --'],
  ['tools/bench/main.ts', 'usage: npm run bench'],
  ['tools/bench/drag.ts', 'usage: npm run bench:drag'],
  ['tools/bench/energyAudit.ts', 'usage: npm run bench:energy'],
  ['tools/bench/planks.ts', 'usage: npm run bench:planks'],
  ['tools/screenshots/main.ts', 'usage: npm run screenshots'],
];

async function exitOf(script: string, ...args: string[]): Promise<{ code: number; stderr: string }> {
  try {
    const { stderr } = await run(process.execPath, ['--import', 'tsx', script, ...args], { timeout: 60_000 });
    return { code: 0, stderr };
  } catch (e) {
    const err = e as { code: number; stderr: string };
    return { code: err.code, stderr: err.stderr };
  }
}

describe('command lines (node:util parseArgs, tools/cli.ts)', () => {
  it('an unknown flag is an error that names it and prints the usage, exit code 2, before any work', async () => {
    const results = await Promise.all(CLIS.map(([script]) => exitOf(script, '--no-such-flag')));
    results.forEach(({ code, stderr }, i) => {
      const [script, usage] = CLIS[i];
      expect(code, script).toBe(2);
      expect(stderr, script).toContain("error: Unknown option '--no-such-flag'");
      expect(stderr, script).toContain(usage);
    });
  });
});
