/**
 * The keyboard actions a player can rebind, their default keys (KeyboardEvent.code) and the
 * rules of rebinding. Pure data and functions: no DOM, so the save schema and Node tests use it.
 * Arrow keys always roll as well (and Shift+←/→ turn the view), and Escape always pauses and
 * goes back in menus: those keys are reserved, so no binding can take them away.
 */
export const KEY_ACTIONS = [
  'forward',
  'back',
  'left',
  'right',
  'turnLeft',
  'turnRight',
  'raiseView',
  'restart',
  'pause',
] as const;
export type KeyAction = (typeof KEY_ACTIONS)[number];
export type KeyBindings = Record<KeyAction, string>;

export const DEFAULT_KEY_BINDINGS: Readonly<KeyBindings> = Object.freeze({
  forward: 'KeyW',
  back: 'KeyS',
  left: 'KeyA',
  right: 'KeyD',
  turnLeft: 'KeyQ',
  turnRight: 'KeyE',
  raiseView: 'Space',
  restart: 'KeyR',
  pause: 'KeyP',
});

export const ACTION_LABELS: Record<KeyAction, string> = {
  forward: 'Roll forward',
  back: 'Roll back',
  left: 'Roll left',
  right: 'Roll right',
  turnLeft: 'Turn the view left',
  turnRight: 'Turn the view right',
  raiseView: 'Look from above (hold)',
  restart: 'Back to the checkpoint',
  pause: 'Pause (Esc always pauses)',
};

/** Keys no action can be bound to: menus, the fixed arrow controls and the debug overlay use them. */
export const RESERVED_KEYS: ReadonlySet<string> = new Set([
  'Escape',
  'Enter',
  'NumpadEnter',
  'Tab',
  'F3',
  'ArrowUp',
  'ArrowDown',
  'ArrowLeft',
  'ArrowRight',
  'ShiftLeft',
  'ShiftRight',
  'MetaLeft',
  'MetaRight',
]);

/** "KeyW" → "W", "Digit3" → "3", "Space" → "Space", "Numpad4" → "Num 4". */
export function keyLabel(code: string): string {
  if (/^Key[A-Z]$/.test(code)) return code.slice(3);
  if (/^Digit\d$/.test(code)) return code.slice(5);
  if (code.startsWith('Numpad')) return `Num ${code.slice(6)}`;
  return code.replace(/(Left|Right)$/, ' ($1)');
}

export type RebindResult =
  { ok: true; bindings: KeyBindings; swappedWith?: KeyAction } | { ok: false; reason: string };

/**
 * Binds `code` to `action`. A key that another action already has is swapped: that action
 * takes this one's old key, so every action keeps exactly one key and no two share one.
 */
export function rebind(bindings: KeyBindings, action: KeyAction, code: string): RebindResult {
  if (RESERVED_KEYS.has(code)) return { ok: false, reason: `${keyLabel(code)} is reserved` };
  const next = { ...bindings };
  const holder = KEY_ACTIONS.find((a) => a !== action && bindings[a] === code);
  if (holder) next[holder] = bindings[action];
  next[action] = code;
  return holder ? { ok: true, bindings: next, swappedWith: holder } : { ok: true, bindings: next };
}

/** The action a key triggers, if any (reverse lookup of the bindings). */
export function actionFor(bindings: KeyBindings, code: string): KeyAction | undefined {
  return KEY_ACTIONS.find((a) => bindings[a] === code);
}

/** The HUD's one-line reminder of the controls, with the player's own keys. */
export function controlsLine(bindings: KeyBindings): string {
  const k = (action: KeyAction) => keyLabel(bindings[action]);
  const move = ['forward', 'left', 'back', 'right'] as const;
  return `${move.map(k).join('')} roll · ${k('turnLeft')}/${k('turnRight')} turn · ${k('raiseView')} look · ${k('restart')} checkpoint · Esc pause`;
}
