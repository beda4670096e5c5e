/**
 * Keyboard state for play: held keys for rolling and raising the view, and
 * edge-triggered presses (view turns, restart, pause) queued until a tick or
 * a frame consumes them, so a press shorter than one frame is never lost.
 */
import { DEFAULT_KEY_BINDINGS, type KeyAction, type KeyBindings } from '../game/save/keyBindings';

/** The arrow keys always roll, whatever the bindings (Shift+←/→ turn the view instead). */
const ARROWS: Record<string, [number, number]> = {
  ArrowUp: [0, 1],
  ArrowDown: [0, -1],
  ArrowLeft: [-1, 0],
  ArrowRight: [1, 0],
};
const MOVE_ACTIONS: [KeyAction, [number, number]][] = [
  ['forward', [0, 1]],
  ['back', [0, -1]],
  ['left', [-1, 0]],
  ['right', [1, 0]],
];

export class KeyboardInput {
  private readonly held = new Set<string>();
  private pendingTurn: -1 | 0 | 1 = 0;
  private pendingRestart = false;
  private pendingPause = false;
  private readonly onDown = (e: KeyboardEvent) => this.keyDown(e);
  private readonly onUp = (e: KeyboardEvent) => this.held.delete(e.code);
  private readonly onBlur = () => this.held.clear();
  private bindings: KeyBindings = { ...DEFAULT_KEY_BINDINGS };
  private moveKeys = new Map<string, [number, number]>();

  constructor(private readonly target: Window = window) {
    this.setBindings(DEFAULT_KEY_BINDINGS);
    target.addEventListener('keydown', this.onDown);
    target.addEventListener('keyup', this.onUp);
    target.addEventListener('blur', this.onBlur);
  }

  /** The keys of each action (settings); the arrows and Escape keep their fixed meaning. */
  setBindings(bindings: Readonly<KeyBindings>): void {
    this.bindings = { ...bindings };
    this.moveKeys = new Map(Object.entries(ARROWS));
    for (const [action, dir] of MOVE_ACTIONS) this.moveKeys.set(bindings[action], dir);
    this.held.clear();
  }

  private keyDown(e: KeyboardEvent): void {
    this.held.add(e.code);
    if (e.repeat) return;
    const b = this.bindings;
    // Ballance turns the view with Shift+arrows; Q/E (by default) do the same for one hand.
    if (e.code === b.turnLeft || (e.shiftKey && e.code === 'ArrowLeft')) this.pendingTurn = -1;
    if (e.code === b.turnRight || (e.shiftKey && e.code === 'ArrowRight')) this.pendingTurn = 1;
    if (e.code === b.restart) this.pendingRestart = true;
    if (e.code === 'Escape' || e.code === b.pause) this.pendingPause = true;
  }

  /** Roll direction from held keys; Shift+←/→ turn the view instead of rolling sideways. */
  move(): { x: number; y: number } {
    let x = 0;
    let y = 0;
    const shift = this.held.has('ShiftLeft') || this.held.has('ShiftRight');
    for (const code of this.held) {
      const dir = this.moveKeys.get(code);
      if (!dir) continue;
      if (shift && (code === 'ArrowLeft' || code === 'ArrowRight')) continue;
      x += dir[0];
      y += dir[1];
    }
    return { x: Math.sign(x), y: Math.sign(y) };
  }

  get raiseView(): boolean {
    return this.held.has(this.bindings.raiseView);
  }

  takeTurn(): -1 | 0 | 1 {
    const turn = this.pendingTurn;
    this.pendingTurn = 0;
    return turn;
  }

  takeRestart(): boolean {
    const restart = this.pendingRestart;
    this.pendingRestart = false;
    return restart;
  }

  takePause(): boolean {
    const pause = this.pendingPause;
    this.pendingPause = false;
    return pause;
  }

  /** Drops queued presses, e.g. when a menu opens, so they do not fire later in play. */
  clearPending(): void {
    this.pendingTurn = 0;
    this.pendingRestart = false;
    this.pendingPause = false;
  }

  dispose(): void {
    this.target.removeEventListener('keydown', this.onDown);
    this.target.removeEventListener('keyup', this.onUp);
    this.target.removeEventListener('blur', this.onBlur);
  }
}
