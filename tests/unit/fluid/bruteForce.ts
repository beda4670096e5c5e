/** O(n²) neighbour search: the reference the grid is tested against. Tests only. */
export function bruteForceNeighbours(positions: Float32Array, n: number, radius: number): number[][] {
  const r2 = radius * radius;
  const out: number[][] = [];
  for (let i = 0; i < n; i++) {
    const list: number[] = [];
    for (let j = 0; j < n; j++) {
      const dx = positions[4 * i] - positions[4 * j];
      const dy = positions[4 * i + 1] - positions[4 * j + 1];
      const dz = positions[4 * i + 2] - positions[4 * j + 2];
      if (dx * dx + dy * dy + dz * dz < r2) list.push(j);
    }
    out.push(list);
  }
  return out;
}
