/**
 * A full-screen colour over the canvas (a DOM layer just above it, under the HUD and menus):
 * black for the fade after a fall, blue for the view under water. No GPU work, no shader.
 */
export class ScreenVeil {
  private readonly element: HTMLDivElement | null;
  private shown = '';
  /** The last opacity and colour set (tests read them). */
  opacity = 0;
  color = 'rgb(0, 0, 0)';

  constructor(canvas: HTMLCanvasElement | OffscreenCanvas | null) {
    if (typeof document === 'undefined' || !canvas || !('insertAdjacentElement' in canvas)) {
      this.element = null;
      return;
    }
    const el = document.createElement('div');
    el.className = 'screen-veil';
    el.style.cssText = 'position:fixed;inset:0;pointer-events:none;opacity:0;background:#000;';
    canvas.insertAdjacentElement('afterend', el);
    this.element = el;
  }

  set(color: string, opacity: number): void {
    this.color = color;
    this.opacity = Math.min(1, Math.max(0, opacity));
    if (!this.element) return;
    const key = `${color}|${this.opacity.toFixed(3)}`;
    if (key === this.shown) return;
    this.shown = key;
    this.element.style.background = color;
    this.element.style.opacity = this.opacity.toFixed(3);
  }

  dispose(): void {
    this.element?.remove();
  }
}
