import { z } from 'zod';
import { NEUTRAL_INPUT, type InputFrame } from '../../core/input';
import { QUALITIES } from '../../core/quality';
import { TICK_RATE } from '../../core/constants';

/**
 * Input replays: the input of every physics tick, run-length encoded as
 * segments keyed by the tick where they start (a segment holds until the next
 * one), and (version 2) the ball's state after every tick. Input playback is
 * deterministic only on one engine build and device (GPU sums differ between
 * devices): the states are what a playback is checked against, and what a
 * ghost can be drawn from without re-simulating. Version 1 files (inputs and a
 * sparse ghost) still load.
 */
export const REPLAY_FORMAT = 'eoe-replay';
export const REPLAY_VERSION = 2;

/** Integers per tick in `states`: position (mm), orientation (quaternion × 10⁴), velocity (mm/s). */
export const STATE_STRIDE = 10;

/** The ball after one tick, as `states` holds it (quantized: 0.5 mm, 5e-5, 0.5 mm/s). */
export interface BallStateRecord {
  position: [number, number, number];
  orientation: [number, number, number, number];
  velocity: [number, number, number];
}

/** [startTick, moveX, moveY, rotateView, raiseView (0|1), restart (0|1)] */
export type ReplaySegment = [number, number, number, -1 | 0 | 1, 0 | 1, 0 | 1];

const segment = z.tuple([
  z.number().int().min(0),
  z.number().min(-1).max(1),
  z.number().min(-1).max(1),
  z.union([z.literal(-1), z.literal(0), z.literal(1)]),
  z.union([z.literal(0), z.literal(1)]),
  z.union([z.literal(0), z.literal(1)]),
]);

export const replaySchema = z.strictObject({
  format: z.literal(REPLAY_FORMAT),
  version: z.union([z.literal(1), z.literal(REPLAY_VERSION)]),
  /** Which solver ran the pools when it was recorded (version 1: the analytic water). */
  water: z.enum(['analytic', 'gpu', 'cpu', 'worker']).default('analytic'),
  /** The water quality it was recorded at, where a fluid solver ran (absent: low, the recorder's default). */
  waterQuality: z.enum(QUALITIES).optional(),
  /** Particles per pool at most, where it ran at a budget (the CPU worker's: coarser water). */
  waterBudget: z.number().int().positive().optional(),
  levelId: z.string().min(1),
  tickRate: z.literal(TICK_RATE),
  /** Number of ticks to play. */
  ticks: z.number().int().positive(),
  segments: z.array(segment),
  /** STATE_STRIDE integers per tick, the ball after that tick (version 2). */
  states: z.array(z.number().int()).optional(),
  ghostEvery: z.number().int().positive().optional(),
  ghost: z.array(z.tuple([z.number(), z.number(), z.number()])).optional(),
  /** What the recording reached, for checking playback. */
  result: z
    .strictObject({
      status: z.string(),
      elapsedSeconds: z.number(),
      finalPosition: z.tuple([z.number(), z.number(), z.number()]),
    })
    .optional(),
});

export type Replay = z.output<typeof replaySchema>;

/**
 * Rounds stick values to 1/1000 so a recording stores exactly what it fed the
 * simulation (and -0 becomes 0, which JSON could not keep apart anyway).
 */
export function quantizeAxis(v: number): number {
  return Math.round(Math.max(-1, Math.min(1, v)) * 1000) / 1000 || 0;
}

/** Builds the segments of a replay from per-tick inputs (already quantized), and the states. */
export class ReplayRecorder {
  private readonly segments: ReplaySegment[] = [];
  private readonly states: number[] = [];
  private ticks = 0;

  /** The ball after the tick just recorded. */
  recordState(state: BallStateRecord): void {
    for (const v of state.position) this.states.push(Math.round(v * 1000));
    for (const v of state.orientation) this.states.push(Math.round(v * 10_000));
    for (const v of state.velocity) this.states.push(Math.round(v * 1000));
  }

  record(input: InputFrame): void {
    const seg: ReplaySegment = [
      this.ticks,
      input.moveX,
      input.moveY,
      input.rotateView,
      input.raiseView ? 1 : 0,
      input.restart ? 1 : 0,
    ];
    const last = this.segments[this.segments.length - 1];
    if (!last || last.slice(1).some((v, i) => v !== seg[i + 1])) this.segments.push(seg);
    this.ticks++;
  }

  finish(
    levelId: string,
    extra: Partial<
      Pick<Replay, 'ghost' | 'ghostEvery' | 'result' | 'water' | 'waterQuality' | 'waterBudget'>
    > = {},
  ): Replay {
    return {
      format: REPLAY_FORMAT,
      version: REPLAY_VERSION,
      water: 'analytic',
      levelId,
      tickRate: TICK_RATE,
      ticks: this.ticks,
      segments: this.segments.map((s) => [...s] as ReplaySegment),
      ...(this.states.length > 0 ? { states: [...this.states] } : {}),
      ...extra,
    };
  }
}

/** The recorded ball after tick `tick` (0-based), or null where the replay holds no states. */
export function recordedState(replay: Replay, tick: number): BallStateRecord | null {
  const s = replay.states;
  if (!s || (tick + 1) * STATE_STRIDE > s.length) return null;
  const o = tick * STATE_STRIDE;
  return {
    position: [s[o] / 1000, s[o + 1] / 1000, s[o + 2] / 1000],
    orientation: [s[o + 3] / 1e4, s[o + 4] / 1e4, s[o + 5] / 1e4, s[o + 6] / 1e4],
    velocity: [s[o + 7] / 1000, s[o + 8] / 1000, s[o + 9] / 1000],
  };
}

/**
 * How far a playback's ball strays from the recording: the largest position error so far and the
 * first tick it passed `tolerance` (m). A run that drifts is reported, never silently wrong.
 */
export class DriftMeter {
  maxError = 0;
  firstTickOver: number | null = null;
  private tick = 0;

  constructor(
    readonly replay: Replay,
    readonly tolerance: number,
  ) {}

  /** The ball's position after the next tick of playback. */
  observe(position: readonly number[]): void {
    const recorded = recordedState(this.replay, this.tick);
    if (recorded) {
      const e = Math.hypot(...recorded.position.map((v, a) => v - position[a]));
      this.maxError = Math.max(this.maxError, e);
      if (e > this.tolerance && this.firstTickOver === null) this.firstTickOver = this.tick;
    }
    this.tick++;
  }
}

/** Reads a replay's per-tick inputs in order. */
export class ReplayPlayer {
  private index = 0;
  private tick = 0;

  constructor(readonly replay: Replay) {}

  get done(): boolean {
    return this.tick >= this.replay.ticks;
  }

  next(): InputFrame {
    const segs = this.replay.segments;
    while (this.index + 1 < segs.length && segs[this.index + 1][0] <= this.tick) this.index++;
    this.tick++;
    const s = segs[this.index];
    if (!s || s[0] > this.tick - 1) return { ...NEUTRAL_INPUT };
    return { moveX: s[1], moveY: s[2], rotateView: s[3], raiseView: s[4] === 1, restart: s[5] === 1 };
  }
}

/** Validates a replay (e.g. from a file); throws with the JSON path of the first problem. */
export function parseReplay(json: unknown): Replay {
  const value = typeof json === 'string' ? JSON.parse(json) : json;
  const result = replaySchema.safeParse(value);
  if (result.success && result.data.states && result.data.states.length % STATE_STRIDE !== 0)
    throw new Error(`replay: states: expected ${STATE_STRIDE} integers per tick`);
  if (!result.success) {
    const issue = result.error.issues[0];
    throw new Error(`replay: ${z.core.toDotPath(issue.path) || '(root)'}: ${issue.message}`);
  }
  return result.data;
}
