import type { AbstractEngine } from '@babylonjs/core/Engines/abstractEngine';
import { GamepadInput, type PadFrame } from './gamepadInput';
import { KeyboardInput } from './keyboardInput';
import type { KeyBindings } from '../game/save/keyBindings';
import { clampToUnitDisc } from './inputFrame';
import type { InputFrame } from '../core/input';

/** The settings input reads (plain values, so input does not depend on the save format). */
export interface InputOptions {
  keyBindings: Readonly<KeyBindings>;
  /** Swap the view turn directions (keys, shoulders and right stick). */
  invertX: boolean;
  /** Swap the right stick's up and down. */
  invertY: boolean;
}

/**
 * Merges keyboard and gamepad into one InputFrame per tick. Edge-triggered
 * parts (turn, restart) are handed to the first tick after the press only.
 */
export class PlayerInput {
  readonly keyboard: KeyboardInput;
  private readonly gamepad: GamepadInput;
  private padState: PadFrame = {
    x: 0,
    y: 0,
    turn: 0,
    raise: false,
    pause: false,
    menuMove: 0,
    confirm: false,
    back: false,
  };
  private padTurn: -1 | 0 | 1 = 0;
  restartEnabled = true;
  private invertX = false;

  constructor(engine: AbstractEngine) {
    this.keyboard = new KeyboardInput();
    this.gamepad = new GamepadInput(engine);
  }

  configure(options: InputOptions): void {
    this.keyboard.setBindings(options.keyBindings);
    this.gamepad.invertY = options.invertY;
    this.invertX = options.invertX;
  }

  /**
   * Once per rendered frame: reads the pad; reports whether pause (or "back")
   * was asked for, and the pad's menu presses (the keyboard drives menus natively).
   */
  pollFrame(): { pause: boolean; back: boolean; menuMove: -1 | 0 | 1; confirm: boolean } {
    this.padState = this.gamepad.poll();
    if (this.padState.turn !== 0) this.padTurn = this.padState.turn;
    const pad = this.padState;
    return {
      pause: this.keyboard.takePause() || pad.pause,
      back: pad.back,
      menuMove: pad.menuMove,
      confirm: pad.confirm,
    };
  }

  /** The input of the next tick. */
  nextTick(): InputFrame {
    const key = this.keyboard.move();
    const move = clampToUnitDisc(key.x + this.padState.x, key.y + this.padState.y);
    const keyTurn = this.keyboard.takeTurn();
    const turn = keyTurn !== 0 ? keyTurn : this.padTurn;
    const rotateView = this.invertX && turn !== 0 ? (-turn as -1 | 1) : turn;
    this.padTurn = 0;
    const restart = this.keyboard.takeRestart() && this.restartEnabled;
    const raiseView = this.keyboard.raiseView || this.padState.raise;
    return { moveX: move.x, moveY: move.y, rotateView, raiseView, restart };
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
