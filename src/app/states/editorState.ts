import type { LevelEditor } from '../../editor/levelEditor';
import type { LevelData } from '../../game/levels';
import type { GameContext, PlayOrigin } from '../gameContext';
import type { GameState } from './gameState';

/**
 * The level editor's screen. The editor itself (its draft, undo history, selection, camera) is
 * the app's and outlives this state: a play-test leaves it and comes back to it as it was.
 */
export class EditorState implements GameState {
  readonly name = 'editor';

  constructor(private readonly editor: LevelEditor) {}

  enter(ctx: GameContext): void {
    ctx.endSession();
    ctx.hud.setVisible(false);
    this.editor.open({
      engine: ctx.engine,
      canvas: ctx.canvas,
      store: ctx.customLevels,
      show: (screen) => ctx.overlay.show(screen),
      playTest: (level) => void ctx.startCustomLevel(level, playTestOrigin(ctx, level)),
      exit: () => ctx.showMenu('title'),
      requestDraw: () => ctx.requestDraw(),
      shippedLevels: () =>
        ctx.levels.entries.flatMap((entry) =>
          entry.level ? [{ id: entry.id, name: entry.name, level: entry.level }] : [],
        ),
    });
  }

  exit(ctx: GameContext): void {
    this.editor.close();
    ctx.overlay.clear();
  }

  frame(ctx: GameContext, _dt: number): void {
    // Keep the devices' presses from piling up for the next level (the editor reads its own keys).
    ctx.input.pollFrame();
  }

  render(_ctx: GameContext, _dt: number): void {
    this.editor.render();
  }
}

/** A play-test records no best time, and every way out leads back to the editor. */
function playTestOrigin(ctx: GameContext, level: LevelData): PlayOrigin {
  const origin: PlayOrigin = {
    progressId: null,
    restart: () => void ctx.startCustomLevel(level, origin),
    quitLabel: 'Back to the editor',
    quit: () => ctx.openEditor(),
  };
  return origin;
}
