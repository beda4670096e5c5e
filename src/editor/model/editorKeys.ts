/** What a key press does in the editor (docs/editor.md lists them). */
export type EditorAction =
  | { kind: 'undo' }
  | { kind: 'redo' }
  | { kind: 'copy' }
  | { kind: 'cut' }
  | { kind: 'paste' }
  | { kind: 'duplicate' }
  | { kind: 'delete' }
  | { kind: 'selectAll' }
  | { kind: 'deselect' }
  | { kind: 'save' }
  | { kind: 'toggleGrid' }
  | { kind: 'toggleCamera' }
  | { kind: 'focus' }
  | { kind: 'play'; fromSelection: boolean }
  /** Grid steps: x and z on the ground, y up. */
  | { kind: 'nudge'; steps: [number, number, number] }
  /** Rotation steps (quarter turns on the grid, 15° off it); positive turns +z toward +x. */
  | { kind: 'rotate'; steps: number }
  | { kind: 'resize'; axis: 'horizontal' | 'vertical'; steps: number };

/** The parts of a KeyboardEvent the mapping reads. */
export interface KeyPress {
  code: string;
  ctrlKey: boolean;
  metaKey: boolean;
  shiftKey: boolean;
  altKey: boolean;
}

/**
 * The editor's shortcut for a key press, or null. Ctrl (⌘ on a Mac) for the edits that every
 * editor binds so; single letters for the rest. Codes, not characters: the same keys on any layout.
 */
export function editorAction(press: KeyPress): EditorAction | null {
  const command = press.ctrlKey || press.metaKey;
  const shift = press.shiftKey;
  if (command) {
    switch (press.code) {
      case 'KeyZ':
        return shift ? { kind: 'redo' } : { kind: 'undo' };
      case 'KeyY':
        return { kind: 'redo' };
      case 'KeyC':
        return { kind: 'copy' };
      case 'KeyX':
        return { kind: 'cut' };
      case 'KeyV':
        return { kind: 'paste' };
      case 'KeyD':
        return { kind: 'duplicate' };
      case 'KeyA':
        return { kind: 'selectAll' };
      case 'KeyS':
        return { kind: 'save' };
      default:
        return null;
    }
  }
  if (press.altKey) return null;
  const sign = shift ? -1 : 1;
  switch (press.code) {
    case 'Delete':
    case 'Backspace':
      return { kind: 'delete' };
    case 'Escape':
      return { kind: 'deselect' };
    case 'KeyG':
      return { kind: 'toggleGrid' };
    case 'KeyC':
      return { kind: 'toggleCamera' };
    case 'KeyF':
      return { kind: 'focus' };
    case 'KeyP':
      return { kind: 'play', fromSelection: shift };
    case 'ArrowLeft':
      return { kind: 'nudge', steps: [-1, 0, 0] };
    case 'ArrowRight':
      return { kind: 'nudge', steps: [1, 0, 0] };
    case 'ArrowUp':
      return { kind: 'nudge', steps: [0, 0, 1] };
    case 'ArrowDown':
      return { kind: 'nudge', steps: [0, 0, -1] };
    case 'PageUp':
      return { kind: 'nudge', steps: [0, 1, 0] };
    case 'PageDown':
      return { kind: 'nudge', steps: [0, -1, 0] };
    case 'KeyR':
      return { kind: 'rotate', steps: sign };
    case 'BracketRight':
      return { kind: 'resize', axis: shift ? 'vertical' : 'horizontal', steps: 1 };
    case 'BracketLeft':
      return { kind: 'resize', axis: shift ? 'vertical' : 'horizontal', steps: -1 };
    default:
      return null;
  }
}
