import { controlsLine, DEFAULT_KEY_BINDINGS } from '../game/save/keyBindings';
import { formatTime, h } from './dom';

export interface HudState {
  lives: number;
  material: string;
  elapsedSeconds: number;
  levelName: string;
}

/**
 * Lives, material, timer and a short message line (checkpoints, lost lives).
 * Writes to the DOM only when a value changes: it is updated every frame.
 */
export class Hud {
  readonly element: HTMLElement;
  private readonly lives = h('span', { class: 'hud-lives', id: 'hud-lives' });
  private readonly material = h('span', { class: 'hud-material', id: 'hud-material' });
  private readonly timer = h('span', { class: 'hud-timer', id: 'hud-timer' });
  private readonly level = h('span', { class: 'hud-level', id: 'hud-level' });
  private readonly message = h('div', {
    class: 'hud-message',
    id: 'hud-message',
    attrs: { 'aria-live': 'polite' },
  });
  private readonly help = h('div', {
    class: 'hud-help',
    text: controlsLine(DEFAULT_KEY_BINDINGS),
  });
  private messageUntil = 0;
  private last = { lives: -1, material: '', time: '', level: '' };

  constructor(parent: HTMLElement) {
    this.element = h('div', { id: 'hud', class: 'hud hidden' }, [
      h('div', { class: 'hud-bar' }, [this.level, this.lives, this.material, this.timer]),
      this.message,
      this.help,
    ]);
    parent.append(this.element);
  }

  /** The controls reminder (keyBindings' controlsLine: it follows rebound keys). */
  setHelp(text: string): void {
    if (this.help.textContent !== text) this.help.textContent = text;
  }

  setVisible(visible: boolean): void {
    this.element.classList.toggle('hidden', !visible);
  }

  update(state: HudState, nowMs: number): void {
    if (state.lives !== this.last.lives) {
      this.lives.textContent = `♥ ${state.lives}`;
      this.last.lives = state.lives;
    }
    if (state.material !== this.last.material) {
      this.material.textContent = state.material;
      this.material.dataset.material = state.material;
      this.material.classList.remove('pulse');
      void this.material.offsetWidth; // restart the CSS animation
      this.material.classList.add('pulse');
      this.last.material = state.material;
    }
    const time = formatTime(state.elapsedSeconds);
    if (time !== this.last.time) {
      this.timer.textContent = time;
      this.last.time = time;
    }
    if (state.levelName !== this.last.level) {
      this.level.textContent = state.levelName;
      this.last.level = state.levelName;
    }
    if (this.messageUntil > 0 && nowMs > this.messageUntil) {
      this.message.classList.remove('visible');
      this.messageUntil = 0;
    }
  }

  /** A new level: no message left over from the last one. */
  clearMessage(): void {
    this.message.classList.remove('visible');
    this.messageUntil = 0;
  }

  flash(text: string, nowMs: number, seconds = 2.5): void {
    this.message.textContent = text;
    this.message.classList.add('visible');
    this.messageUntil = nowMs + seconds * 1000;
  }
}
