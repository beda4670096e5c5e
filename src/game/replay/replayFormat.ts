import { z } from 'zod';
import { TICK_RATE } from '../rules/tickRate';

/**
 * Input replays: the input of every physics tick, run-length encoded as
 * segments keyed by the tick where they start (a segment holds until the next
 * one). Deterministic on one engine build and device; the optional ghost
 * (ball position every `ghostEvery` ticks) lets a playback be drawn without
 * re-simulating.
 */
export const REPLAY_FORMAT = 'eoe-replay';
export const REPLAY_VERSION = 1;

/** One input frame (same fields as the simulation's InputFrame). */
export interface ReplayInput {
  moveX: number;
  moveY: number;
  rotateView: -1 | 0 | 1;
  raiseView: boolean;
  restart: boolean;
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
  version: z.literal(REPLAY_VERSION),
  levelId: z.string().min(1),
  tickRate: z.literal(TICK_RATE),
  /** Number of ticks to play. */
  ticks: z.number().int().positive(),
  segments: z.array(segment),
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

const NEUTRAL: ReplayInput = { moveX: 0, moveY: 0, rotateView: 0, raiseView: false, restart: false };

/**
 * Rounds stick values to 1/1000 so a recording stores exactly what it fed the
 * simulation (and -0 becomes 0, which JSON could not keep apart anyway).
 */
export function quantizeAxis(v: number): number {
  return Math.round(Math.max(-1, Math.min(1, v)) * 1000) / 1000 || 0;
}

/** Builds the segments of a replay from per-tick inputs (already quantized). */
export class ReplayRecorder {
  private readonly segments: ReplaySegment[] = [];
  private ticks = 0;

  record(input: ReplayInput): void {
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

  finish(levelId: string, extra: Partial<Pick<Replay, 'ghost' | 'ghostEvery' | 'result'>> = {}): Replay {
    return {
      format: REPLAY_FORMAT,
      version: REPLAY_VERSION,
      levelId,
      tickRate: TICK_RATE,
      ticks: this.ticks,
      segments: this.segments.map((s) => [...s] as ReplaySegment),
      ...extra,
    };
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

  next(): ReplayInput {
    const segs = this.replay.segments;
    while (this.index + 1 < segs.length && segs[this.index + 1][0] <= this.tick) this.index++;
    this.tick++;
    const s = segs[this.index];
    if (!s || s[0] > this.tick - 1) return { ...NEUTRAL };
    return { moveX: s[1], moveY: s[2], rotateView: s[3], raiseView: s[4] === 1, restart: s[5] === 1 };
  }
}

/** Validates a replay (e.g. from a file); throws with the JSON path of the first problem. */
export function parseReplay(json: unknown): Replay {
  const value = typeof json === 'string' ? JSON.parse(json) : json;
  const result = replaySchema.safeParse(value);
  if (!result.success) {
    const issue = result.error.issues[0];
    throw new Error(`replay: ${issue.path.join('.') || '(root)'}: ${issue.message}`);
  }
  return result.data;
}
