import { describe, expect, it } from 'vitest';
import type { GameContext } from '../../../src/app/gameContext';
import { reactToEvents } from '../../../src/app/states/sessionEvents';
import type { GameEvent } from '../../../src/game/rules/events';

/** The HUD messages a list of events puts up (a context with only the HUD and the sounds). */
function flashes(events: GameEvent[]): string[] {
  const shown: string[] = [];
  const ctx = {
    hud: { flash: (text: string) => shown.push(text) },
    sounds: { play: () => undefined },
    session: undefined,
  } as unknown as GameContext;
  reactToEvents(ctx, events);
  return shown;
}

describe('what the player reads when the water cannot run as asked', () => {
  it("the particle budget's verdict, in its own words", () => {
    const message =
      'The water needs about 3,125,000 particles at low quality, over its budget of 65,536: scaled down';
    expect(flashes([{ type: 'waterBudget', tick: 0, verdict: 'scaled', message }])).toEqual([message]);
  });

  it('a pool that could not start, and what runs instead', () => {
    const failed = (fallback: 'cpu' | 'analytic' | 'none'): GameEvent => ({
      type: 'waterFailed',
      tick: 0,
      pool: 'moat',
      reason: 'GPU device lost',
      fallback,
    });
    expect(flashes([failed('cpu'), failed('analytic'), failed('none')])).toEqual([
      'The water could not be built on its solver (GPU device lost): it runs on the CPU now',
      'The water could not start (GPU device lost): the pools run without fluid (the simple buoyancy)',
      "The water could not be rebuilt (GPU device lost): this pool's water is gone",
    ]);
  });
});
