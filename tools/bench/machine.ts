import { cpus, loadavg } from 'node:os';

/** One line naming the machine, so a table can be compared with others (machines here are shared and noisy). */
export function describeMachine(): string {
  const list = cpus();
  const load = loadavg()
    .map((l) => l.toFixed(1))
    .join(' ');
  return `${list[0]?.model ?? 'unknown CPU'} · ${list.length} cores · Node ${process.version} · load ${load}`;
}

export function printTable(headers: string[], rows: (string | number)[][]): void {
  const cells = [headers, ...rows.map((r) => r.map(String))];
  const widths = headers.map((_, c) => Math.max(...cells.map((r) => r[c].length)));
  const line = (r: string[]): string => r.map((v, c) => v.padStart(widths[c])).join('  ');
  console.log(line(headers));
  console.log(widths.map((w) => '-'.repeat(w)).join('  '));
  for (const r of cells.slice(1)) console.log(line(r));
}

/** The mean of a list of counts (a solver's neighbour counts: the mean neighbour count beside every per-particle time). */
export function mean(values: ArrayLike<number>): number {
  let sum = 0;
  for (let i = 0; i < values.length; i++) sum += values[i];
  return sum / values.length;
}
