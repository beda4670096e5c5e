import type { AbstractEngine } from '@babylonjs/core/Engines/abstractEngine';
import { GamepadInput } from './gamepadInput';
import { KeyboardInput } from './keyboardInput';
import { clampToUnitDisc, type TickInput } from './inputFrame';

/**
 * Merges keyboard and gamepad into one TickInput per tick. Edge-triggered
 * parts (turn, restart) are handed to the first tick after the press only.
 */
export class PlayerInput {
  readonly keyboard: KeyboardInput;
  private readonly gamepad: GamepadInput;
  private padState = { x: 0, y: 0, turn: 0 as -1 | 0 | 1, pause: false };
  private padTurn: -1 | 0 | 1 = 0;
  restartEnabled = true;

  constructor(engine: AbstractEngine) {
    this.keyboard = new KeyboardInput();
    this.gamepad = new GamepadInput(engine);
  }

  /** Once per rendered frame: reads the pad and reports whether pause was asked for. */
  pollFrame(): { pause: boolean } {
    this.padState = this.gamepad.poll();
    if (this.padState.turn !== 0) this.padTurn = this.padState.turn;
    return { pause: this.keyboard.takePause() || this.padState.pause };
  }

  /** The input of the next tick. */
  nextTick(): TickInput {
    const key = this.keyboard.move();
    const move = clampToUnitDisc(key.x + this.padState.x, key.y + this.padState.y);
    const keyTurn = this.keyboard.takeTurn();
    const rotateView = keyTurn !== 0 ? keyTurn : this.padTurn;
    this.padTurn = 0;
    const restart = this.keyboard.takeRestart() && this.restartEnabled;
    return { moveX: move.x, moveY: move.y, rotateView, raiseView: this.keyboard.raiseView, restart };
  }

  clearPending(): void {
    this.keyboard.clearPending();
    this.padTurn = 0;
  }

  dispose(): void {
    this.keyboard.dispose();
    this.gamepad.dispose();
  }
}
