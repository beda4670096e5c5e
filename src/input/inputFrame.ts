/** Clamps a stick so diagonals are not faster than straight lines. */
export function clampToUnitDisc(x: number, y: number): { x: number; y: number } {
  const length = Math.hypot(x, y);
  return length > 1 ? { x: x / length, y: y / length } : { x, y };
}
