import { h } from './dom';

/** How long a notice stays on screen, wall-clock seconds. */
const NOTICE_SECONDS = 10;

/**
 * A short message at the top of the screen above every screen and the HUD (a toast), for what the
 * player should know but need not act on, such as saves failing. It goes by itself after a few
 * seconds or when clicked; it never takes the keyboard focus, so play and menus go on under it.
 */
export function showNotice(parent: HTMLElement, id: string, title: string, detail: string): HTMLElement {
  const notice = h('div', { class: 'notice', id, attrs: { role: 'status', 'aria-live': 'polite' } }, [
    h('strong', { text: title }),
    h('span', { text: detail }),
  ]);
  const remove = () => notice.remove();
  notice.addEventListener('click', remove);
  setTimeout(remove, NOTICE_SECONDS * 1000);
  parent.append(notice);
  return notice;
}
