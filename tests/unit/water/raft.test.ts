import { describe, expect, it } from 'vitest';
import { BALL_MATERIALS } from '../../../src/game/rules/materials';
import { raftCablePoint } from '../../../src/game/simulation/entities/raft';
import type { ElementOf } from '../../../src/game/levels/levelSchema';
import { stickOver, withSim } from '../physics/harness';
import { levelWith, NONE } from './pools';
import { TICK_RATE } from '../../../src/core/constants';
import type { BallMaterialName } from '../../../src/game/levels/ballMaterialNames';

const SURFACE = 0;
const raft = {
  type: 'raft',
  id: 'ferry',
  from: [0, SURFACE, 0.5],
  to: [0, SURFACE, 11.5],
  size: [1.8, 0.5, 2],
  density: 600,
  period: 12,
} as const;
/** The deck's top at rest: 0.6 of its 0.5 m height under the surface, 0.2 m above it. */
const DECK = SURFACE + (1 - raft.density / 1000) * raft.size[1];

/** A 4 × 2 × 14 m pool between two shores, the raft at its near end, the ball on its deck. */
function ferryLevel(material: BallMaterialName) {
  return levelWith(
    [
      { type: 'box', position: [0, -2.25, 6], size: [5, 0.5, 15] },
      { type: 'water', position: [0, -1, 6], size: [4, 2, 14] },
      { type: 'box', position: [0, -0.5, -3], size: [4, 1, 4] },
      { type: 'box', position: [0, -0.5, 15], size: [4, 1, 4] },
      { ...raft, from: [...raft.from], to: [...raft.to], size: [...raft.size] },
    ],
    { position: [0, DECK + BALL_MATERIALS[material].radius + 0.02, raft.from[2]], material },
  );
}

/**
 * Half a period on the raft (the crossing), the stick keeping the ball over the deck (stickOver):
 * where the ball and raft end, and the ball's lowest bottom.
 */
const ride = (material: BallMaterialName) =>
  withSim(ferryLevel(material), ({ sim, tick, events }) => {
    let lowest = Infinity;
    let s = tick(NONE);
    for (let t = 1; t <= (raft.period / 2) * TICK_RATE; t++) {
      const deck = sim.floatingBodyStates()[0];
      s = tick({ ...NONE, moveX: stickOver(deck, s.ball, 0), moveY: stickOver(deck, s.ball, 2) });
      if (t > TICK_RATE) lowest = Math.min(lowest, s.ball.position[1] - s.ball.radius);
    }
    return {
      ball: s.ball.position,
      raft: sim.floatingBodyStates()[0].position,
      lowest,
      lost: events.some((e) => e.type === 'lifeLost'),
    };
  });

describe('a raft on a cable ferry (analytic fallback water)', () => {
  it('the cable runs from → to and back once a period, resting at each end', () => {
    const el = raft as unknown as ElementOf<'raft'>;
    expect(raftCablePoint(el, 0)).toEqual([0, 0.5]);
    expect(raftCablePoint(el, raft.period / 2)[1]).toBeCloseTo(11.5, 9);
    expect(raftCablePoint(el, raft.period)[1]).toBeCloseTo(0.5, 9);
    expect(raftCablePoint(el, raft.period / 4)[1]).toBeCloseTo(6, 9);
  });

  it('carries paper, which water would dissolve, across dry; rock, too heavy for it, sinks it', async () => {
    const paper = await ride('paper');
    console.log(
      `paper on the raft after half a period: z ${paper.ball[2].toFixed(2)} (raft ${paper.raft[2].toFixed(2)}), lowest bottom ${(paper.lowest - SURFACE).toFixed(2)} m from the surface`,
    );
    expect(paper.lost).toBe(false);
    expect(paper.raft[2]).toBeGreaterThan(raft.to[2] - 0.5);
    expect(Math.abs(paper.ball[2] - paper.raft[2])).toBeLessThan(raft.size[2] / 2);
    expect(paper.lowest).toBeGreaterThan(SURFACE);
    // 1,361 kg of rock on a raft with 0.2 m × 3.6 m² = 720 kg of reserve: the deck goes under.
    const rock = await ride('rock');
    console.log(`rock on the raft: lowest bottom ${(rock.lowest - SURFACE).toFixed(2)} m from the surface`);
    expect(rock.lowest).toBeLessThan(SURFACE - 0.2);
  });
});
