import { rebind, type KeyAction, type KeyBindings } from '../game/save/keyBindings';

export type CaptureResult =
  | { kind: 'bound'; code: string; bindings: KeyBindings; swappedWith?: KeyAction }
  | { kind: 'refused'; reason: string }
  | { kind: 'cancelled' };

/**
 * Waits for the next key press and rebinds `action` to it. The press is taken in the capture
 * phase at the window and stopped there, so neither the menu nor the game sees it (Esc cancels
 * instead of leaving the screen). Presses older than the call are ignored, so the Enter that
 * chose the row is not taken as the new key. Stops by itself once `owner` leaves the document.
 * Returns a function that stops waiting.
 */
export function captureKey(
  owner: HTMLElement,
  bindings: KeyBindings,
  action: KeyAction,
  done: (result: CaptureResult) => void,
): () => void {
  let active = true;
  const since = performance.now();
  const stop = () => {
    active = false;
    window.removeEventListener('keydown', onKey, true);
  };
  const onKey = (e: KeyboardEvent) => {
    if (!active || e.timeStamp < since) return;
    if (!owner.isConnected) {
      stop();
      return;
    }
    e.preventDefault();
    e.stopImmediatePropagation();
    if (e.repeat) return;
    stop();
    if (e.code === 'Escape') {
      done({ kind: 'cancelled' });
      return;
    }
    const result = rebind(bindings, action, e.code);
    if (result.ok)
      done({ kind: 'bound', code: e.code, bindings: result.bindings, swappedWith: result.swappedWith });
    else done({ kind: 'refused', reason: result.reason });
  };
  window.addEventListener('keydown', onKey, true);
  return stop;
}
