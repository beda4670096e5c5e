import { focusFirst, h, moveFocus, pressFocused } from './dom';

/**
 * The HTML layer above the canvas. One screen at a time (title, menus,
 * results, errors) plus the HUD, which is shown only while a level is on.
 */
export class Overlay {
  readonly root: HTMLElement;
  private screen: HTMLElement | undefined;

  constructor(parent: HTMLElement = document.body) {
    this.root = h('div', { id: 'ui' });
    parent.append(this.root);
  }

  /** Replaces the current screen; its first button takes the keyboard focus. */
  show(screen: HTMLElement): void {
    this.screen?.remove();
    this.screen = screen;
    this.root.append(screen);
    focusFirst(screen);
  }

  /** Gamepad presses for the current screen's menu (the keyboard uses the buttons directly). */
  padInput(menuMove: -1 | 0 | 1, confirm: boolean): void {
    if (!this.screen) return;
    if (menuMove !== 0) moveFocus(this.screen, menuMove);
    if (confirm) pressFocused(this.screen);
  }

  clear(): void {
    this.screen?.remove();
    this.screen = undefined;
    // Give the keys back to the game, away from a removed button.
    (document.activeElement as HTMLElement | null)?.blur?.();
  }

  /** Screen helper: a centred panel with a title and content. */
  static panel(id: string, title: string, children: (Node | null | false)[], extraClass = ''): HTMLElement {
    return h('section', { class: `screen ${extraClass}`.trim(), id }, [
      h('div', { class: 'panel' }, [h('h1', { text: title }), ...children]),
    ]);
  }
}
