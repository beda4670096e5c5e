import { type GameEvent } from '../../game/rules';
import type { GameContext } from '../gameContext';
import { TICK_RATE } from '../../core/constants';

export type SessionTransition =
  | { kind: 'gameOver' }
  | { kind: 'complete'; elapsedSeconds: number; medal: string | null }
  | { kind: 'restarted' }
  | null;

/**
 * Turns the simulation's events into what the player notices (HUD messages,
 * sounds) and reports the one event that should change the screen.
 */
export function reactToEvents(ctx: GameContext, events: GameEvent[]): SessionTransition {
  const now = gameClockMs(ctx);
  let transition: SessionTransition = null;
  for (const event of events) {
    switch (event.type) {
      case 'checkpoint':
        ctx.hud.flash('Checkpoint reached', now);
        ctx.sounds.play('checkpoint');
        break;
      case 'lifeLost':
        ctx.hud.flash(event.cause === 'water' ? 'The paper ball dissolved' : 'You fell!', now);
        ctx.sounds.play('life-lost');
        break;
      case 'materialChanged':
        ctx.hud.flash(`You are ${event.to} now`, now, 1.8);
        ctx.sounds.play(`material-${event.to}`);
        break;
      case 'extraLife':
        ctx.hud.flash('Extra life!', now);
        ctx.sounds.play('extra-life');
        break;
      case 'gateOpened':
        ctx.hud.flash('A gate opened', now);
        ctx.sounds.play('gate');
        break;
      case 'bridgeCollapsed':
        ctx.hud.flash('The bridge gave way', now);
        ctx.sounds.play('bridge');
        break;
      case 'dissolving':
        ctx.hud.flash('The paper is soaking up water…', now, 1.2);
        ctx.sounds.play('dissolve');
        break;
      case 'waterSlowed':
        ctx.hud.flash('The GPU is behind: the water slows down (try a lower water quality)', now, 2.5);
        break;
      case 'waterReset':
        ctx.hud.flash(
          event.reason
            ? `The water stopped (${event.reason}) and was reset`
            : 'The water went unstable and was reset',
          now,
          2,
        );
        break;
      case 'waterFailed':
        ctx.hud.flash(
          event.fallback === 'cpu'
            ? `The water could not be built on its solver (${event.reason}): it runs on the CPU now`
            : event.fallback === 'analytic'
              ? `The water could not start (${event.reason}): the pools run without fluid (the simple buoyancy)`
              : `The water could not be rebuilt (${event.reason}): this pool's water is gone`,
          now,
          3,
        );
        break;
      case 'waterBudget':
        ctx.hud.flash(event.message, now, 5);
        break;
      case 'gameOver':
        ctx.sounds.play('game-over');
        transition = { kind: 'gameOver' };
        break;
      case 'levelRestarted':
        ctx.hud.flash('Back to the start', now);
        transition = { kind: 'restarted' };
        break;
      case 'levelComplete':
        ctx.sounds.play('level-complete');
        transition = { kind: 'complete', elapsedSeconds: event.elapsedSeconds, medal: event.medal };
        break;
      default:
        break;
    }
  }
  return transition;
}

/**
 * HUD messages last a span of game time, not wall time: they wait while the
 * game is paused, and in test mode they follow `step` rather than the clock.
 */
function gameClockMs(ctx: GameContext): number {
  return ((ctx.session?.snapshot().tick ?? 0) / TICK_RATE) * 1000;
}

/** Refreshes the HUD from the session's latest snapshot. */
export function refreshHud(ctx: GameContext): void {
  const session = ctx.session;
  if (!session) return;
  const snap = session.snapshot();
  ctx.hud.update(
    {
      lives: snap.lives,
      material: snap.ball.material,
      elapsedSeconds: snap.elapsedSeconds,
      levelName: session.level.name,
    },
    gameClockMs(ctx),
  );
}
