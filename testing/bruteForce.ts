/**
 * O(n²) neighbour search: the reference the grid is tested against (and timed against in the
 * benchmark). Never used by a solver. `countOnly` skips building the lists.
 */
export function bruteForceNeighbours(
  positions: Float32Array,
  n: number,
  radius: number,
  countOnly = false,
): number[][] {
  const r2 = radius * radius;
  const out: number[][] = [];
  for (let i = 0; i < n; i++) {
    const list: number[] = [];
    let count = 0;
    for (let j = 0; j < n; j++) {
      const dx = positions[4 * i] - positions[4 * j];
      const dy = positions[4 * i + 1] - positions[4 * j + 1];
      const dz = positions[4 * i + 2] - positions[4 * j + 2];
      if (dx * dx + dy * dy + dz * dz < r2) {
        if (countOnly) count++;
        else list.push(j);
      }
    }
    out.push(countOnly ? [count] : list);
  }
  return out;
}
