import type { EoeState } from '../../src/app/testApi';
import type { WaterIncidents } from '../../src/game/rules/events';
import type { GpuTally } from './gpuTally';

/** What one sample period played: each tick's and each frame's wall time, and the water's incidents. */
export class PeriodStats {
  ticks = 0;
  stepMsTotal = 0;
  frames = 0;
  frameMsTotal = 0;
  frameMsMax = 0;
  readonly incidents: WaterIncidents = { resets: 0, nonFiniteValues: 0, failures: 0 };

  add(stepMs: readonly number[], frameMs: readonly number[], incidents: WaterIncidents): void {
    this.ticks += stepMs.length;
    for (const ms of stepMs) this.stepMsTotal += ms;
    this.frames += frameMs.length;
    for (const ms of frameMs) {
      this.frameMsTotal += ms;
      this.frameMsMax = Math.max(this.frameMsMax, ms);
    }
    this.incidents.resets += incidents.resets;
    this.incidents.nonFiniteValues += incidents.nonFiniteValues;
    this.incidents.failures += incidents.failures;
  }

  reset(): void {
    this.ticks = this.stepMsTotal = this.frames = this.frameMsTotal = this.frameMsMax = 0;
    this.incidents.resets = this.incidents.nonFiniteValues = this.incidents.failures = 0;
  }
}

export interface SoakRow {
  minutes: number;
  lap: number;
  level: string;
  state: EoeState;
  memory: { heapBytes: number; gpu: GpuTally };
  period: PeriodStats;
}

const COLUMNS: [header: string, width: number][] = [
  ['min', 6],
  ['lap', 4],
  ['level', 8],
  ['heap MB', 8],
  ['our GPU MB', 10],
  ['Babylon GPU MB', 14],
  ['textures', 8],
  ['bind groups', 11],
  ['particles per pool', 24],
  ['resets', 6],
  ['non-finite', 10],
  ['failed', 6],
  ['ticks', 6],
  ['ms/tick', 8],
  ['frames', 6],
  ['frame ms mean/max', 17],
];

const mb = (bytes: number): string => (bytes / 2 ** 20).toFixed(1);

/**
 * The soak's table, printed a row at a time as the periods end (an hour's run shows its progress):
 * memory after a forced GC at the row's end; resets, ticks and frames during the period.
 */
export class SoakTable {
  printHeader(): void {
    this.line(COLUMNS.map(([h]) => h));
    this.line(COLUMNS.map(([, w]) => '-'.repeat(w)));
  }

  printRow(row: SoakRow): void {
    const { period, memory, state } = row;
    const pools = state.water.map((w) => (w.failure ? '0!' : String(w.particles))).join('/') || '–';
    const frameMs =
      period.frames > 0
        ? `${(period.frameMsTotal / period.frames).toFixed(0)}/${period.frameMsMax.toFixed(0)}`
        : '–';
    this.line([
      row.minutes.toFixed(1),
      String(row.lap),
      row.level,
      mb(memory.heapBytes),
      mb(memory.gpu.ourBufferBytes),
      mb(memory.gpu.babylonBufferBytes),
      String(memory.gpu.textures),
      String(memory.gpu.bindGroups),
      pools,
      String(period.incidents.resets),
      String(period.incidents.nonFiniteValues),
      String(period.incidents.failures),
      String(period.ticks),
      period.ticks > 0 ? (period.stepMsTotal / period.ticks).toFixed(1) : '–',
      String(period.frames),
      frameMs,
    ]);
  }

  private line(cells: string[]): void {
    console.log(cells.map((c, i) => c.padStart(COLUMNS[i][1])).join('  '));
  }
}
