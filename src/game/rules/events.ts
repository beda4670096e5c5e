import type { Vec3 } from '../../core/vec';
import type { BallMaterialName } from '../levels/ballMaterialNames';

export type GameStatus = 'playing' | 'dying' | 'gameOver' | 'complete';
export type Medal = 'gold' | 'silver' | 'bronze' | null;

/**
 * What happened in one tick, for the UI and audio to react to (and for the
 * simulation to apply: `respawn` and `levelRestarted` move the ball).
 */
export type GameEvent =
  | { type: 'checkpoint'; tick: number; id: string }
  | { type: 'lifeLost'; tick: number; cause: 'fall' | 'water'; livesLeft: number }
  | { type: 'dissolving'; tick: number }
  | {
      type: 'respawn';
      tick: number;
      position: Vec3;
      material: BallMaterialName;
      reason: 'lifeLost' | 'restart' | 'levelRestart';
    }
  | { type: 'materialChanged'; tick: number; from: BallMaterialName; to: BallMaterialName }
  | { type: 'extraLife'; tick: number; id: string; lives: number }
  | { type: 'gameOver'; tick: number }
  | { type: 'levelRestarted'; tick: number }
  | { type: 'gateOpened'; tick: number; id: string }
  | { type: 'bridgeCollapsed'; tick: number; id: string }
  | { type: 'viewRotated'; tick: number; heading: number }
  /** A pool's fluid went unstable, or its solver failed (`reason`), and was rebuilt at rest (the ball keeps its state). */
  | { type: 'waterReset'; tick: number; pool: string; reason?: string }
  /**
   * A pool could not be built or rebuilt by its water mode (`reason`): it runs on the fallback now
   * ('cpu'), or, where that failed too, the pool's water is gone for this attempt ('none'); a pool
   * that cannot start at all leaves the level's water to the analytic fallback ('analytic').
   */
  | {
      type: 'waterFailed';
      tick: number;
      pool: string;
      reason: string;
      fallback: 'cpu' | 'none' | 'analytic';
    }
  /** The level's water is over the quality's particle budget: made coarser, or refused (analytic water); `message` says which. */
  | { type: 'waterBudget'; tick: number; verdict: 'scaled' | 'refused'; message: string }
  /** A pool's GPU fell behind: its water slows down until it catches up (the game does not wait). */
  | { type: 'waterSlowed'; tick: number; pool: string }
  /** `auto` water quality timed the pools and chose a spacing (× medium's), saying why. */
  | { type: 'waterQualityChosen'; tick: number; spacingScale: number; reason: string }
  | { type: 'levelComplete'; tick: number; elapsedSeconds: number; medal: Medal };
