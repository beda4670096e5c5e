/**
 * The soak's verdict, pure (tests/unit/tools/soakChecks.test.ts): memory that grows after the first
 * lap, and pools that lose particles.
 */

/** Growth allowed after the first lap (a fraction of the baseline). */
export const MEMORY_GROWTH_LIMIT = 0.1;

/** Memory read after a forced garbage collection. */
export interface MemoryReading {
  heapBytes: number;
  ourGpuBytes: number;
  /** Live GPU bind groups (ours and Babylon's). */
  bindGroups: number;
}

/** A lap's start: its first level just loaded (the last lap's levels disposed), memory after a forced GC. */
export interface LapStart extends MemoryReading {
  lap: number;
}

/** A level's end (before the next one is loaded): our GPU bytes while its pools are alive. */
export interface LevelEnd {
  lap: number;
  level: string;
  ourGpuBytes: number;
}

export interface MemoryVerdict {
  /** False when fewer than two laps started after the first: there was nothing to compare. */
  checked: boolean;
  problems: string[];
}

const mb = (bytes: number): string => `${(bytes / 2 ** 20).toFixed(2)} MB`;

function grewPast(value: number, baseline: number, limit: number): boolean {
  return value > baseline * (1 + limit);
}

/**
 * Heap, our GPU bytes and the live bind groups at each lap's start against the start of lap 2 (the end of the first lap:
 * the page's caches, compiled shaders and JIT have warmed up by then); and our GPU bytes at each
 * level's end against the same level in lap 1 (our buffers have no warm-up: a pool's are sized
 * once). Either growing past `limit` is a problem.
 */
export function memoryVerdict(
  starts: readonly LapStart[],
  levelEnds: readonly LevelEnd[],
  limit = MEMORY_GROWTH_LIMIT,
): MemoryVerdict {
  const problems: string[] = [];
  const baseline = starts.find((s) => s.lap === 2);
  const later = baseline ? starts.filter((s) => s.lap > 2) : [];
  for (const s of later) {
    if (grewPast(s.heapBytes, baseline!.heapBytes, limit))
      problems.push(
        `JS heap at lap ${s.lap}'s start: ${mb(s.heapBytes)}, over ${mb(baseline!.heapBytes)} (lap 2's start) by more than ${limit * 100}%`,
      );
    if (grewPast(s.ourGpuBytes, baseline!.ourGpuBytes, limit))
      problems.push(
        `our GPU buffers at lap ${s.lap}'s start: ${mb(s.ourGpuBytes)}, over ${mb(baseline!.ourGpuBytes)} (lap 2's start) by more than ${limit * 100}%`,
      );
    if (grewPast(s.bindGroups, baseline!.bindGroups, limit))
      problems.push(
        `GPU bind groups at lap ${s.lap}'s start: ${s.bindGroups}, over ${baseline!.bindGroups} (lap 2's start) by more than ${limit * 100}%`,
      );
  }
  let comparedEnds = false;
  for (const end of levelEnds) {
    const first = levelEnds.find((e) => e.lap === 1 && e.level === end.level);
    if (!first || end.lap === 1) continue;
    comparedEnds = true;
    if (grewPast(end.ourGpuBytes, first.ourGpuBytes, limit))
      problems.push(
        `our GPU buffers at ${end.level}'s end in lap ${end.lap}: ${mb(end.ourGpuBytes)}, over ${mb(first.ourGpuBytes)} (lap 1) by more than ${limit * 100}%`,
      );
  }
  return { checked: later.length > 0 || comparedEnds, problems };
}

/** One look at a level's pools (state().water), in play order. */
export interface PoolReading {
  lap: number;
  level: string;
  /** Ticks since the level was loaded. */
  tick: number;
  pools: readonly { id: string; particles: number; failure?: string }[];
}

/**
 * Keeps each level's pools as they were first built (the lap-1 load: the ball starts outside every
 * pool) and reports a pool holding fewer particles at any later look, or one that has no water left
 * (its rebuild failed), once per pool and lap.
 */
export class ParticleWatch {
  private readonly built = new Map<string, number>();
  private readonly reported = new Set<string>();
  readonly problems: string[] = [];

  observe(reading: PoolReading): void {
    for (const pool of reading.pools) {
      const key = `${reading.level}/${pool.id}`;
      const first = this.built.get(key);
      if (first === undefined) {
        this.built.set(key, pool.particles);
        continue;
      }
      const lapKey = `${key}@${reading.lap}`;
      if (pool.particles >= first || this.reported.has(lapKey)) continue;
      this.reported.add(lapKey);
      const why = pool.failure ? ` (no water: ${pool.failure})` : '';
      this.problems.push(
        `${reading.level} pool ${pool.id} in lap ${reading.lap} at tick ${reading.tick}: ${pool.particles} particles, built with ${first}${why}`,
      );
    }
  }
}
