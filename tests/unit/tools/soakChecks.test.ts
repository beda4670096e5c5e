import { describe, expect, it } from 'vitest';
import { memoryVerdict, type LapStart } from '../../../tools/soak/soakChecks';

const lap = (n: number, heapMb: number, bindGroups: number): LapStart => ({
  lap: n,
  heapBytes: heapMb * 2 ** 20,
  ourGpuBytes: 4 * 2 ** 20,
  bindGroups,
});

describe("the soak's memory verdict", () => {
  it('passes flat laps, and compares against lap 2 (the first lap warms the caches up)', () => {
    const verdict = memoryVerdict(
      [lap(1, 10, 200), lap(2, 19, 900), lap(3, 19.5, 905), lap(4, 19.4, 910)],
      [],
    );
    expect(verdict).toEqual({ checked: true, problems: [] });
  });

  it('names the heap and the bind groups when they grow past 10% of lap 2', () => {
    // Babylon's bind-group cache kept every level's groups: +146 a lap of two levels (src/render/gpuCaches.ts).
    const starts = [lap(1, 18, 700), lap(2, 19, 900), lap(3, 19.4, 1046), lap(4, 21.2, 1192)];
    const { problems } = memoryVerdict(starts, []);
    expect(problems).toHaveLength(3);
    expect(problems.filter((p) => p.startsWith('GPU bind groups at lap'))).toHaveLength(2);
    expect(problems.some((p) => p.startsWith("JS heap at lap 4's start"))).toBe(true);
  });

  it('checks nothing with fewer than three laps', () => {
    expect(memoryVerdict([lap(1, 10, 1), lap(2, 50, 100)], []).checked).toBe(false);
  });
});
