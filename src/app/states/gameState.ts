import type { GameContext } from '../gameContext';

export type StateName =
  | 'title'
  | 'levelSelect'
  | 'loading'
  | 'playing'
  | 'paused'
  | 'gameOver'
  | 'levelComplete'
  | 'error'
  | 'editor';

/**
 * One screen of the game (SpacePirates' States/): `enter` builds what it
 * shows, `exit` takes it down, `frame` runs the logic of one rendered frame
 * and `render` draws it (skipped on frames the page decides not to draw).
 */
export interface GameState {
  readonly name: StateName;
  enter(ctx: GameContext): void;
  exit(ctx: GameContext): void;
  /** Wall-clock seconds since the last frame. */
  frame(ctx: GameContext, dtSeconds: number): void;
  render(ctx: GameContext, dtSeconds: number): void;
  /** Called after ticks run outside `frame` (the test API's `step`), to handle their events. */
  afterTicks?(ctx: GameContext): void;
}

/** The single switcher: exits the old state before the new one enters. */
export class StateSwitcher {
  private state: GameState | undefined;

  constructor(private readonly ctx: () => GameContext) {}

  get current(): GameState | undefined {
    return this.state;
  }

  switchTo(next: GameState): void {
    const ctx = this.ctx();
    this.state?.exit(ctx);
    this.state = next;
    document.body.dataset.state = next.name;
    next.enter(ctx);
  }
}
