import { elementsOfType, type ElementOf, type LevelData } from '../levels/levelSchema';
import type { GameEvent, GameStatus, Medal } from './events';
import { BALL_MATERIALS, ballMass } from './materials';
import { boxAround, insideBox, sphereOverlapsBox, type Box } from '../../core/box';
import { spheresOverlap, type Vec3 } from '../../core/vec';
import { TICK_RATE } from '../../core/constants';
import type { BallMaterialName } from '../levels/ballMaterialNames';

export const START_LIVES = 3;
export const MAX_LIVES = 9;
/** Paper fades out for about a second in water before the life is lost. */
export const DISSOLVE_TICKS = TICK_RATE;
/** How long "game over" shows before the level restarts by itself (restart input skips it). */
export const GAME_OVER_TICKS = 3 * TICK_RATE;

export interface RulesSettings {
  /** Whether the restart input respawns at the last checkpoint. */
  restartFromCheckpoint: boolean;
}

/** What the rules need to know about the world each tick (measured by physics). */
export interface RulesObservation {
  ballPosition: Vec3;
  /** Centres of the pushable boxes by id. */
  blockPositions?: ReadonlyMap<string, Vec3>;
  restartPressed: boolean;
  /**
   * Whether fluid particles touch the ball, where a fluid solver runs. Absent: the analytic
   * fallback, where touching a water element's box counts.
   */
  touchingWater?: boolean;
}

export function medalFor(seconds: number, medals: LevelData['medals']): Medal {
  if (seconds <= medals.gold) return 'gold';
  if (seconds <= medals.silver) return 'silver';
  if (seconds <= medals.bronze) return 'bronze';
  return null;
}

/**
 * The game rules as a state machine advanced once per physics tick:
 * checkpoints, lives, switchers, pickups, gates, bridges, the goal, and the
 * playing → dying → (respawn | gameOver → restart) and → complete transitions.
 * It never touches the engine; the simulation applies its events.
 */
export class GameRules {
  status: GameStatus = 'playing';
  lives = START_LIVES;
  material: BallMaterialName;
  activeCheckpoint: string | null = null;
  /** Ticks since the level (re)started, frozen on completion: the level timer. */
  levelTicks = 0;
  tick = 0;
  /** 1 normally, fading to 0 while paper dissolves. */
  opacity = 1;
  readonly activatedCheckpoints = new Set<string>();
  readonly collectedLives = new Set<string>();
  readonly openGates = new Set<string>();
  readonly collapsedBridges = new Set<string>();
  private respawnPosition: Vec3;
  private respawnMaterial: BallMaterialName;
  private dyingTicks = 0;
  private gameOverTicks = 0;
  private readonly checkpoints: ElementOf<'checkpoint'>[];
  private readonly switchers: ElementOf<'switcher'>[];
  private readonly extraLives: ElementOf<'extraLife'>[];
  private readonly gates: ElementOf<'gate'>[];
  private readonly bridges: ElementOf<'bridge'>[];
  private readonly waters: Box[];

  constructor(
    readonly level: LevelData,
    readonly settings: RulesSettings,
  ) {
    this.checkpoints = elementsOfType(level, 'checkpoint');
    this.switchers = elementsOfType(level, 'switcher');
    this.extraLives = elementsOfType(level, 'extraLife');
    this.gates = elementsOfType(level, 'gate');
    this.bridges = elementsOfType(level, 'bridge');
    this.waters = elementsOfType(level, 'water').map((w) => boxAround(w.position, w.size));
    this.material = level.spawn.material;
    this.respawnPosition = level.spawn.position;
    this.respawnMaterial = level.spawn.material;
  }

  get elapsedSeconds(): number {
    return this.levelTicks / TICK_RATE;
  }

  get radius(): number {
    return BALL_MATERIALS[this.material].radius;
  }

  /** Advances one tick and returns what happened in it. */
  step(obs: RulesObservation): GameEvent[] {
    const events: GameEvent[] = [];
    this.tick++;
    switch (this.status) {
      case 'complete':
        break;
      case 'gameOver':
        this.gameOverTicks--;
        if (this.gameOverTicks <= 0 || obs.restartPressed) this.restartLevel(events);
        break;
      case 'dying':
        this.dyingTicks++;
        this.opacity = Math.max(0, 1 - this.dyingTicks / DISSOLVE_TICKS);
        if (this.dyingTicks >= DISSOLVE_TICKS) this.loseLife('water', events);
        break;
      case 'playing':
        this.levelTicks++;
        this.stepPlaying(obs, events);
        break;
    }
    return events;
  }

  private stepPlaying(obs: RulesObservation, events: GameEvent[]): void {
    const p = obs.ballPosition;
    const r = this.radius;
    const tick = this.tick;
    if (p[1] < this.level.killHeight) {
      this.loseLife('fall', events);
      return;
    }
    const wet = obs.touchingWater ?? this.waters.some((w) => sphereOverlapsBox(p, r, w));
    if (this.material === 'paper' && wet) {
      this.status = 'dying';
      this.dyingTicks = 0;
      events.push({ type: 'dissolving', tick });
      return;
    }
    if (obs.restartPressed && this.settings.restartFromCheckpoint) {
      this.respawn('restart', events);
      return;
    }
    for (const cp of this.checkpoints) {
      if (this.activatedCheckpoints.has(cp.id) || !spheresOverlap(p, r, cp.position, cp.radius)) continue;
      this.activatedCheckpoints.add(cp.id);
      this.activeCheckpoint = cp.id;
      this.respawnPosition = cp.position;
      this.respawnMaterial = this.material;
      events.push({ type: 'checkpoint', tick, id: cp.id });
    }
    for (const sw of this.switchers) {
      if (sw.material === this.material || !spheresOverlap(p, r, sw.position, sw.radius)) continue;
      events.push({ type: 'materialChanged', tick, from: this.material, to: sw.material });
      this.material = sw.material;
    }
    for (const life of this.extraLives) {
      if (this.collectedLives.has(life.id) || !spheresOverlap(p, r, life.position, life.radius)) continue;
      this.collectedLives.add(life.id);
      this.lives = Math.min(MAX_LIVES, this.lives + 1);
      events.push({ type: 'extraLife', tick, id: life.id, lives: this.lives });
    }
    this.stepGates(obs, events);
    this.stepBridges(p, events);
    if (insideBox(p, boxAround(this.level.goal.position, this.level.goal.size))) {
      this.status = 'complete';
      const seconds = this.elapsedSeconds;
      events.push({
        type: 'levelComplete',
        tick,
        elapsedSeconds: seconds,
        medal: medalFor(seconds, this.level.medals),
      });
    }
  }

  private stepGates(obs: RulesObservation, events: GameEvent[]): void {
    const mass = ballMass(BALL_MATERIALS[this.material]);
    for (const gate of this.gates) {
      if (this.openGates.has(gate.id)) continue;
      const t = gate.trigger;
      const zone = boxAround(t.position, t.size);
      let fired = false;
      if (t.by === 'ball') {
        fired = sphereOverlapsBox(obs.ballPosition, this.radius, zone) && mass >= (t.minMass ?? 0);
      } else {
        const block = obs.blockPositions?.get(t.blockId as string);
        fired = block !== undefined && insideBox(block, zone);
      }
      if (fired) {
        this.openGates.add(gate.id);
        events.push({ type: 'gateOpened', tick: this.tick, id: gate.id });
      }
    }
  }

  /** A bridge breaks when a ball heavier than its load limit rests on its deck. */
  private stepBridges(p: Vec3, events: GameEvent[]): void {
    const mass = ballMass(BALL_MATERIALS[this.material]);
    for (const bridge of this.bridges) {
      if (this.collapsedBridges.has(bridge.id) || mass <= bridge.maxLoad) continue;
      if (isOnBridgeDeck(p, this.radius, bridge)) {
        this.collapsedBridges.add(bridge.id);
        events.push({ type: 'bridgeCollapsed', tick: this.tick, id: bridge.id });
      }
    }
  }

  private loseLife(cause: 'fall' | 'water', events: GameEvent[]): void {
    this.lives--;
    events.push({ type: 'lifeLost', tick: this.tick, cause, livesLeft: this.lives });
    if (this.lives <= 0) {
      this.status = 'gameOver';
      this.gameOverTicks = GAME_OVER_TICKS;
      events.push({ type: 'gameOver', tick: this.tick });
      return;
    }
    this.respawn('lifeLost', events);
  }

  private respawn(reason: 'lifeLost' | 'restart' | 'levelRestart', events: GameEvent[]): void {
    this.status = 'playing';
    this.opacity = 1;
    // Broken bridges are rebuilt on every respawn (as Ballance resets a sector): crossing a fragile
    // bridge as the wrong material costs a life, not the level. Opened gates stay open.
    this.collapsedBridges.clear();
    if (this.material !== this.respawnMaterial) {
      events.push({
        type: 'materialChanged',
        tick: this.tick,
        from: this.material,
        to: this.respawnMaterial,
      });
    }
    this.material = this.respawnMaterial;
    events.push({
      type: 'respawn',
      tick: this.tick,
      position: this.respawnPosition,
      material: this.material,
      reason,
    });
  }

  /** Game over: back to the initial spawn with every checkpoint, pickup and gate reset too. */
  private restartLevel(events: GameEvent[]): void {
    this.lives = START_LIVES;
    this.levelTicks = 0;
    this.activeCheckpoint = null;
    this.activatedCheckpoints.clear();
    this.collectedLives.clear();
    this.openGates.clear();
    this.collapsedBridges.clear();
    this.respawnPosition = this.level.spawn.position;
    this.respawnMaterial = this.level.spawn.material;
    events.push({ type: 'levelRestarted', tick: this.tick });
    this.respawn('levelRestart', events);
  }
}

/** Whether a ball centre at p rests on (or just above) the bridge's deck between its ends. */
export function isOnBridgeDeck(p: Vec3, radius: number, bridge: ElementOf<'bridge'>): boolean {
  const dx = bridge.to[0] - bridge.from[0];
  const dz = bridge.to[2] - bridge.from[2];
  const len2 = dx * dx + dz * dz;
  const t = ((p[0] - bridge.from[0]) * dx + (p[2] - bridge.from[2]) * dz) / len2;
  if (t < 0 || t > 1) return false;
  const lateral = Math.abs((p[0] - bridge.from[0]) * dz - (p[2] - bridge.from[2]) * dx) / Math.sqrt(len2);
  if (lateral > bridge.width / 2) return false;
  const deckY = bridge.from[1] + (bridge.to[1] - bridge.from[1]) * t;
  const height = p[1] - deckY;
  return height >= 0 && height <= radius + 0.15;
}
