/** Tiny DOM builders for the overlay screens: no framework, nothing to download. */
export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  props: {
    class?: string;
    text?: string;
    id?: string;
    attrs?: Record<string, string>;
    /** Inline style properties, set through the CSSOM (the CSP refuses a `style` attribute). */
    style?: Record<string, string>;
  } = {},
  children: (Node | string | null | undefined | false)[] = [],
): HTMLElementTagNameMap[K] {
  const node = document.createElement(tag);
  if (props.class) node.className = props.class;
  if (props.id) node.id = props.id;
  if (props.text !== undefined) node.textContent = props.text;
  for (const [key, value] of Object.entries(props.attrs ?? {})) {
    // The Content Security Policy (style-src 'self') refuses style attributes; element.style is allowed.
    if (key === 'style') throw new Error('h(): pass inline styles as props.style, not a style attribute');
    node.setAttribute(key, value);
  }
  for (const [property, value] of Object.entries(props.style ?? {})) node.style.setProperty(property, value);
  for (const child of children) if (child) node.append(child);
  return node;
}

export interface MenuItem {
  label: string;
  action: () => void;
  disabled?: boolean;
  /** Stable hook for tests and styling. */
  id?: string;
  hint?: string;
  /** Drawn before the label (a level's sky card). */
  icon?: Node;
}

/**
 * A vertical list of buttons: ↑/↓ (and W/S) move the focus, Enter or Space
 * presses the focused one (native button behaviour). The first enabled item
 * takes the focus when the menu is shown, so a keyboard player never needs the mouse.
 */
export function menu(items: MenuItem[], onSelectSound?: () => void): HTMLElement {
  const list = h('div', { class: 'menu', attrs: { role: 'menu' } });
  const buttons = items.map((item) => {
    const button = h('button', { class: 'menu-item', text: item.label, attrs: { role: 'menuitem' } });
    if (item.id) button.dataset.id = item.id;
    if (item.icon) button.prepend(item.icon);
    if (item.hint) button.append(h('span', { class: 'hint', text: item.hint }));
    button.disabled = item.disabled ?? false;
    button.addEventListener('click', () => {
      onSelectSound?.();
      item.action();
    });
    list.append(button);
    return button;
  });
  list.addEventListener('keydown', (e) => {
    const enabled = buttons.filter((b) => !b.disabled);
    const index = enabled.indexOf(document.activeElement as HTMLButtonElement);
    let next = -1;
    if (e.code === 'ArrowDown' || e.code === 'KeyS') next = (index + 1) % enabled.length;
    if (e.code === 'ArrowUp' || e.code === 'KeyW') next = (index - 1 + enabled.length) % enabled.length;
    if (next >= 0) {
      e.preventDefault();
      enabled[next].focus();
    }
  });
  return list;
}

/** Focuses the first enabled button inside `root` once it is in the document. */
export function focusFirst(root: HTMLElement): void {
  const first = root.querySelector<HTMLButtonElement>('button:not([disabled])');
  first?.focus();
}

/** 83.456 s -> "1:23.45" */
export function formatTime(seconds: number): string {
  const safe = Math.max(0, seconds);
  const minutes = Math.floor(safe / 60);
  const rest = safe - minutes * 60;
  return `${minutes}:${rest.toFixed(2).padStart(5, '0')}`;
}

/** Gamepad menu navigation: moves the focus among the enabled buttons of `root`, wrapping around. */
export function moveFocus(root: HTMLElement, delta: -1 | 1): void {
  const buttons = [...root.querySelectorAll<HTMLButtonElement>('button:not([disabled])')];
  if (buttons.length === 0) return;
  const index = buttons.indexOf(document.activeElement as HTMLButtonElement);
  buttons[(index + delta + buttons.length) % buttons.length].focus();
}

/** Gamepad confirm: presses the focused button, as Enter would. */
export function pressFocused(root: HTMLElement): void {
  const focused = document.activeElement;
  if (focused instanceof HTMLButtonElement && root.contains(focused)) focused.click();
}
