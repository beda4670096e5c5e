/**
 * The abstract input of one fixed tick (SpacePirates' one input record): the
 * keyboard, a gamepad, the test API and a replay all produce this, so the
 * simulation never knows who drives the ball. Mirrors the simulation's
 * `InputFrame`; kept here so input code does not depend on the game layer.
 */
export interface TickInput {
  /** [-1, 1], camera-relative: +x right. */
  moveX: number;
  /** [-1, 1], camera-relative: +y forward. */
  moveY: number;
  /** Edge-triggered quarter turn of the view. */
  rotateView: -1 | 0 | 1;
  raiseView: boolean;
  restart: boolean;
}

export const NEUTRAL_INPUT: TickInput = Object.freeze({
  moveX: 0,
  moveY: 0,
  rotateView: 0,
  raiseView: false,
  restart: false,
}) as TickInput;

/** Clamps a stick so diagonals are not faster than straight lines. */
export function clampToUnitDisc(x: number, y: number): { x: number; y: number } {
  const length = Math.hypot(x, y);
  return length > 1 ? { x: x / length, y: y / length } : { x, y };
}
