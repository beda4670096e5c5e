import { z } from 'zod';
import { TICK_RATE } from '../../core/constants';

/**
 * The ghost of a best run: the ball's centre every GHOST_EVERY level ticks, in millimetres, from
 * the level's (re)start to the goal. Played by level time, interpolated between samples, so it
 * needs no simulation and no particular engine or device.
 */
export const GHOST_EVERY = 2;

export const ghostTrackSchema = z.strictObject({
  /** The run's time (s): the ghost of the best time is kept. */
  seconds: z.number().positive(),
  every: z.number().int().positive(),
  /** x, y, z (mm) per sample. */
  positions: z
    .array(z.number().int())
    .refine((p) => p.length % 3 === 0 && p.length > 0, 'expected x, y, z per sample'),
});

export type GhostTrack = z.output<typeof ghostTrackSchema>;

/** Builds a ghost from the ball's position at each level tick. */
export class GhostRecorder {
  private positions: number[] = [];
  private lastTick = -1;

  /** The ball at level tick `tick` (the level timer × TICK_RATE); ticks already seen are ignored. */
  record(tick: number, position: readonly number[]): void {
    if (tick <= this.lastTick) return;
    this.lastTick = tick;
    if (tick % GHOST_EVERY !== 0) return;
    for (const v of position) this.positions.push(Math.round(v * 1000));
  }

  /** The level restarted: the run starts over. */
  reset(): void {
    this.positions = [];
    this.lastTick = -1;
  }

  finish(seconds: number): GhostTrack | null {
    if (this.positions.length === 0) return null;
    return { seconds, every: GHOST_EVERY, positions: [...this.positions] };
  }
}

/** The ghost's centre at level tick `tick`, or null before its start or after its end. */
export function ghostPosition(track: GhostTrack, tick: number): [number, number, number] | null {
  const samples = track.positions.length / 3;
  const at = tick / track.every;
  if (at < 0 || at > samples - 1 || tick > track.seconds * TICK_RATE + track.every) return null;
  const i = Math.min(Math.floor(at), samples - 2);
  const f = samples === 1 ? 0 : at - i;
  const p = track.positions;
  const j = Math.min(i + 1, samples - 1);
  return [0, 1, 2].map((a) => ((1 - f) * p[3 * i + a] + f * p[3 * j + a]) / 1000) as [number, number, number];
}
