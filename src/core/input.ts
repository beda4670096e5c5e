/**
 * The abstract input of one fixed tick (SpacePirates' one input record): the keyboard, a gamepad,
 * the test API, the autopilot and a replay all produce it, so the simulation never knows who
 * drives the ball.
 */
export interface InputFrame {
  /** [-1, 1], camera-relative: +x right. */
  moveX: number;
  /** [-1, 1], camera-relative: +y forward. */
  moveY: number;
  /** Edge-triggered quarter turn of the view: -1 left, +1 right. */
  rotateView: -1 | 0 | 1;
  raiseView: boolean;
  restart: boolean;
}

/** No stick, no button: frozen, so copy it (`{ ...NEUTRAL_INPUT }`) to build a frame. */
export const NEUTRAL_INPUT: Readonly<InputFrame> = Object.freeze({
  moveX: 0,
  moveY: 0,
  rotateView: 0,
  raiseView: false,
  restart: false,
});
