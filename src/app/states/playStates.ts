import { medalFor } from '../../game/rules';
import { FixedStepLoop } from '../fixedStepLoop';
import { gameOverScreen, levelCompleteScreen, pauseScreen } from '../../ui/screens';
import type { GameContext } from '../gameContext';
import { showSettings } from '../settingsWiring';
import type { LevelSession } from '../levelSession';
import type { GameState } from './gameState';
import { reactToEvents, refreshHud, type SessionTransition } from './sessionEvents';
import { TICK_RATE } from '../../core/constants';
import { NEUTRAL_INPUT } from '../../core/input';

/**
 * States with a level loaded. Ticks come from the wall clock through the
 * fixed-step accumulator, except in test mode, where only the test API's
 * `step` advances the simulation.
 */
abstract class SessionState implements GameState {
  abstract readonly name: 'playing' | 'gameOver' | 'levelComplete' | 'paused';
  protected readonly loop = new FixedStepLoop({ tickRate: TICK_RATE, maxBacklogSeconds: 0.25 });

  abstract enter(ctx: GameContext): void;

  exit(ctx: GameContext): void {
    ctx.overlay.clear();
  }

  protected session(ctx: GameContext): LevelSession {
    if (!ctx.session) throw new Error(`${this.name} state without a level`);
    return ctx.session;
  }

  /** Runs the ticks this frame owes (none in test mode) and reacts to their events. */
  protected advance(ctx: GameContext, dt: number): void {
    const session = this.session(ctx);
    if (!ctx.testMode) this.loop.advance(dt, () => session.tick(ctx.input.nextTick()));
    this.afterTicks(ctx);
  }

  afterTicks(ctx: GameContext): void {
    if (!ctx.session) return;
    const ballSounds = ctx.session.ballSounds;
    ctx.sounds.ballCues(ballSounds.rolling, ballSounds.drain());
    const transition = reactToEvents(ctx, ctx.session.takeEvents());
    refreshHud(ctx);
    if (transition) this.onTransition(ctx, transition);
  }

  protected onTransition(_ctx: GameContext, _transition: NonNullable<SessionTransition>): void {}

  frame(ctx: GameContext, dt: number): void {
    this.advance(ctx, dt);
  }

  render(ctx: GameContext, dt: number): void {
    // In test mode no time is banked: draw the latest tick as it is.
    ctx.session?.render(dt, ctx.testMode ? 1 : this.loop.alpha);
  }
}

export class PlayingState extends SessionState {
  readonly name = 'playing';

  enter(ctx: GameContext): void {
    ctx.overlay.clear();
    ctx.hud.setVisible(true);
    ctx.input.restartEnabled = ctx.progress.settings.restartFromCheckpoint;
    ctx.input.clearPending();
    this.loop.reset();
    refreshHud(ctx);
  }

  override frame(ctx: GameContext, dt: number): void {
    if (ctx.input.pollFrame().pause) {
      ctx.states.switchTo(new PausedState());
      return;
    }
    this.advance(ctx, dt);
  }

  protected override onTransition(ctx: GameContext, transition: NonNullable<SessionTransition>): void {
    if (transition.kind === 'gameOver') ctx.states.switchTo(new GameOverState());
    if (transition.kind === 'complete')
      ctx.states.switchTo(new LevelCompleteState(transition.elapsedSeconds));
  }
}

/** Nothing moves: no ticks, and the camera holds still (render with dt = 0). */
export class PausedState extends SessionState {
  readonly name = 'paused';
  private inSettings = false;

  enter(ctx: GameContext): void {
    ctx.input.clearPending();
    this.showMenu(ctx);
  }

  private showMenu(ctx: GameContext): void {
    this.inSettings = false;
    const click = () => ctx.sounds.play('menu');
    ctx.overlay.show(
      pauseScreen(
        {
          resume: () => ctx.states.switchTo(new PlayingState()),
          restart: () => ctx.play.restart(),
          settings: () => this.showSettings(ctx),
          quit: () => ctx.play.quit(),
          quitLabel: ctx.play.quitLabel,
        },
        click,
      ),
    );
  }

  private showSettings(ctx: GameContext): void {
    this.inSettings = true;
    showSettings(ctx, () => this.showMenu(ctx));
  }

  override frame(ctx: GameContext): void {
    const input = ctx.input.pollFrame();
    if (!input.pause && !input.back) {
      ctx.overlay.padInput(input.menuMove, input.confirm);
      return;
    }
    if (this.inSettings) this.showMenu(ctx);
    else ctx.states.switchTo(new PlayingState());
  }

  override render(ctx: GameContext): void {
    ctx.session?.render(0, 1);
  }
}

/**
 * No lives left. The simulation keeps ticking: it restarts the level from
 * the spawn by itself after a few seconds (or at once on "Try again").
 */
export class GameOverState extends SessionState {
  readonly name = 'gameOver';

  enter(ctx: GameContext): void {
    ctx.hud.setVisible(true);
    this.loop.reset();
    ctx.overlay.show(
      gameOverScreen(
        this.session(ctx).level.name,
        {
          // A press, not the clock: one tick with the restart input skips the wait (also in test mode).
          retry: () => {
            this.session(ctx).tick({ ...NEUTRAL_INPUT, restart: true });
            this.afterTicks(ctx);
          },
          quit: () => ctx.play.quit(),
          quitLabel: ctx.play.quitLabel,
        },
        () => ctx.sounds.play('menu'),
      ),
    );
  }

  protected override advance(ctx: GameContext, dt: number): void {
    const session = this.session(ctx);
    const input = ctx.input.pollFrame();
    if (input.pause) {
      ctx.play.quit();
      return;
    }
    ctx.overlay.padInput(input.menuMove, input.confirm);
    if (!ctx.testMode) this.loop.advance(dt, () => session.tick({ ...ctx.input.nextTick(), restart: false }));
    this.afterTicks(ctx);
  }

  protected override onTransition(ctx: GameContext, transition: NonNullable<SessionTransition>): void {
    if (transition.kind === 'restarted') ctx.states.switchTo(new PlayingState());
  }
}

/** The goal: the time, the best time and the medal; the next level is unlocked. */
export class LevelCompleteState extends SessionState {
  readonly name = 'levelComplete';

  constructor(private readonly seconds: number) {
    super();
  }

  enter(ctx: GameContext): void {
    const session = this.session(ctx);
    const level = session.level;
    const origin = ctx.play;
    const next = origin.nextLevelId ? ctx.levels.find(origin.nextLevelId) : undefined;
    // A play-test (no progress id) records nothing: its level may change before it is saved.
    const newBest =
      origin.progressId !== null &&
      ctx.progress.complete(
        origin.progressId,
        this.seconds,
        next?.id,
        session.ghostRecorder.finish(this.seconds),
      );
    const best = (origin.progressId !== null && ctx.progress.bestTime(origin.progressId)) || this.seconds;
    const medal = medalFor(this.seconds, level.medals) ?? undefined;
    ctx.overlay.show(
      levelCompleteScreen(
        {
          levelName: level.name,
          seconds: this.seconds,
          bestSeconds: best,
          newBest,
          medal,
          // The last shipped level; a level of the player's own has no finale.
          finale: origin.progressId !== null && ctx.levels.find(origin.progressId) !== undefined,
        },
        {
          next: next ? () => void ctx.startLevel(next.id) : undefined,
          replay: () => origin.restart(),
          quit: () => origin.quit(),
          quitLabel: origin.quitLabel,
        },
        () => ctx.sounds.play('menu'),
      ),
    );
  }

  override frame(ctx: GameContext): void {
    const input = ctx.input.pollFrame();
    if (input.pause) ctx.play.quit();
    else ctx.overlay.padInput(input.menuMove, input.confirm);
  }
}
