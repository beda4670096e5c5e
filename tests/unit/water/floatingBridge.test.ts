import { describe, expect, it } from 'vitest';
import { floatingBridgePlanks } from '../../../src/game/levels/floatingBodies';
import type { ElementOf } from '../../../src/game/levels/levelSchema';
import { levelWith, POOL_SURFACE, withFluidSim } from './pools';
import { TICK_RATE } from '../../../src/core/constants';

const d = 0.1;
const GAP = 0;
const halfPitch = ((3.4 - 4 * GAP) / 3 + GAP) / 2;

const add = (a: readonly number[], b: readonly number[]) => a.map((v, i) => v + b[i]);
/** v turned by the unit quaternion q = [x, y, z, w]. */
function rotate(q: readonly number[], v: readonly number[]): number[] {
  const [x, y, z, w] = q;
  const t = [2 * (y * v[2] - z * v[1]), 2 * (z * v[0] - x * v[2]), 2 * (x * v[1] - y * v[0])];
  return [
    v[0] + w * t[0] + (y * t[2] - z * t[1]),
    v[1] + w * t[1] + (z * t[0] - x * t[2]),
    v[2] + w * t[2] + (x * t[1] - y * t[0]),
  ];
}
const deck = {
  type: 'floatingBridge',
  id: 'deck',
  from: [-1.7, POOL_SURFACE, 0],
  to: [1.7, POOL_SURFACE, 0],
  width: 1.4,
  planks: 3,
  thickness: 0.4,
  density: 250,
  gap: GAP,
} as const;

/** A pool 0.8 m deep (y −1.3 to −0.5), 3.6 × 1.8 m, with the deck across its length. */
function bridgeLevel(material: 'wood' | 'rock') {
  return levelWith(
    [
      { type: 'box', position: [0, -1.55, 0], size: [4.6, 0.5, 2.8] },
      { type: 'water', position: [0, -0.9, 0], size: [3.6, 0.8, 1.8], spacing: d },
      { ...deck, from: [...deck.from], to: [...deck.to] },
    ],
    // On the middle plank's deck.
    { position: [0, POOL_SURFACE + deck.thickness * 0.3 + 0.5 + 0.02, 0], material },
  );
}

describe('a floating bridge: planks hinged to each other, floating by the pressure of the CPU fluid', () => {
  it('lays its planks evenly along the span with the gaps between them', () => {
    const planks = floatingBridgePlanks({ ...deck } as unknown as ElementOf<'floatingBridge'>);
    const length = (3.4 - 4 * GAP) / 3;
    expect(planks.map((p) => p.position[0])).toEqual(
      [-1, 0, 1].map((k) => expect.closeTo(k * (length + GAP), 9) as unknown as number),
    );
    expect(planks[0].size).toEqual([1.4, 0.4, expect.closeTo(length, 9)]);
    expect(planks[0].yaw).toBeCloseTo(90, 9); // local +z runs along +x
    expect(planks[0].mass).toBeCloseTo(250 * 1.4 * 0.4 * length, 6);
  });

  /** The ball's bottom and the middle plank's top from the surface over the last half second of 1.5 s. */
  const ride = (material: 'wood' | 'rock') =>
    withFluidSim(bridgeLevel(material), ({ sim, tick }) => {
      const ball = () => sim.ballState();
      const planks = () => sim.floatingBodyStates();
      let worstHinge = 0;
      let ballBottom = 0;
      let deckTop = 0;
      let samples = 0;
      for (let t = 1; t <= 1.5 * TICK_RATE; t++) {
        tick();
        // Each hinge joins the facing edge centres of two neighbours across the gap.
        const edges = sim
          .floatingBodyStates()
          .map((p) => [
            add(p.position, rotate(p.orientation, [0, 0, -halfPitch])),
            add(p.position, rotate(p.orientation, [0, 0, halfPitch])),
          ]);
        for (let k = 0; k + 1 < edges.length; k++) {
          const [p, q] = [edges[k][1], edges[k + 1][0]];
          worstHinge = Math.max(worstHinge, Math.hypot(q[0] - p[0], q[1] - p[1], q[2] - p[2]));
        }
        // The deck bobs: average the last half second.
        if (t <= TICK_RATE) continue;
        ballBottom += ball().position[1] - 0.5 - POOL_SURFACE;
        deckTop += planks()[1].position[1] + deck.thickness / 2 - POOL_SURFACE;
        samples++;
      }
      ballBottom /= samples;
      deckTop /= samples;
      console.log(
        `${material} ball on the deck: its bottom ${ballBottom.toFixed(3)} m and the middle plank's top ${deckTop.toFixed(3)} m from the surface; worst hinge gap ${worstHinge.toFixed(3)} m`,
      );
      return { ballBottom, deckTop, worstHinge };
    });

  it('carries a wood ball dry, while a rock ball pushes its deck under and sits in the water; its hinges hold', async () => {
    const wood = await ride('wood');
    const rock = await ride('rock');
    // Three planks of 250 kg/m³ float 1,430 kg beyond their own weight, the middle one alone 476 kg;
    // wood is 366 kg, rock 1,361 kg.
    expect(wood.ballBottom).toBeGreaterThan(d / 2);
    expect(wood.deckTop).toBeGreaterThan(d / 2);
    expect(rock.ballBottom).toBeLessThan(-d / 2);
    expect(wood.deckTop - rock.deckTop).toBeGreaterThan(d);
    // Neighbours stay linked: the two halves of each hinge within 3 cm of each other.
    expect(Math.max(wood.worstHinge, rock.worstHinge)).toBeLessThan(0.03);
  });
});
