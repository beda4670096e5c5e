/**
 * Keyboard state for play: held keys for rolling and raising the view, and
 * edge-triggered presses (view turns, restart, pause) queued until a tick or
 * a frame consumes them, so a press shorter than one frame is never lost.
 */
const MOVE_KEYS: Record<string, [number, number]> = {
  KeyW: [0, 1],
  ArrowUp: [0, 1],
  KeyS: [0, -1],
  ArrowDown: [0, -1],
  KeyA: [-1, 0],
  ArrowLeft: [-1, 0],
  KeyD: [1, 0],
  ArrowRight: [1, 0],
};

export class KeyboardInput {
  private readonly held = new Set<string>();
  private pendingTurn: -1 | 0 | 1 = 0;
  private pendingRestart = false;
  private pendingPause = false;
  private readonly onDown = (e: KeyboardEvent) => this.keyDown(e);
  private readonly onUp = (e: KeyboardEvent) => this.held.delete(e.code);
  private readonly onBlur = () => this.held.clear();

  constructor(private readonly target: Window = window) {
    target.addEventListener('keydown', this.onDown);
    target.addEventListener('keyup', this.onUp);
    target.addEventListener('blur', this.onBlur);
  }

  private keyDown(e: KeyboardEvent): void {
    this.held.add(e.code);
    if (e.repeat) return;
    // Ballance turns the view with Shift+arrows; Q/E do the same for one hand.
    if (e.code === 'KeyQ' || (e.shiftKey && e.code === 'ArrowLeft')) this.pendingTurn = -1;
    if (e.code === 'KeyE' || (e.shiftKey && e.code === 'ArrowRight')) this.pendingTurn = 1;
    if (e.code === 'KeyR') this.pendingRestart = true;
    if (e.code === 'Escape' || e.code === 'KeyP') this.pendingPause = true;
  }

  /** Roll direction from held keys; Shift+←/→ turn the view instead of rolling sideways. */
  move(): { x: number; y: number } {
    let x = 0;
    let y = 0;
    const shift = this.held.has('ShiftLeft') || this.held.has('ShiftRight');
    for (const code of this.held) {
      const dir = MOVE_KEYS[code];
      if (!dir) continue;
      if (shift && (code === 'ArrowLeft' || code === 'ArrowRight')) continue;
      x += dir[0];
      y += dir[1];
    }
    return { x: Math.sign(x), y: Math.sign(y) };
  }

  get raiseView(): boolean {
    return this.held.has('Space');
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
