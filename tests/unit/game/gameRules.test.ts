import { describe, expect, it } from 'vitest';
import { DISSOLVE_TICKS, GAME_OVER_TICKS, GameRules, medalFor } from '../../../src/game/rules/gameRules';
import type { GameEvent } from '../../../src/game/rules/events';
import { testLevel } from './testLevels';
import type { Vec3 } from '../../../src/core/vec';

/** The pure rules, driven by hand-made ball positions (no physics). */
const level = testLevel([
  { type: 'checkpoint', id: 'cp-1', position: [0, 0.5, 10] },
  { type: 'checkpoint', id: 'cp-2', position: [0, 0.5, 20] },
  { type: 'switcher', position: [0, 0.5, 5], material: 'rock' },
  { type: 'switcher', position: [0, 0.5, 15], material: 'paper' },
  { type: 'extraLife', id: 'life-1', position: [5, 0.5, 0] },
  { type: 'water', position: [10, -1, 0], size: [4, 2, 4] },
  {
    type: 'gate',
    id: 'gate-1',
    position: [0, 1, 30],
    size: [4, 2, 0.5],
    trigger: { position: [0, 0.5, 28], size: [2, 1, 1], by: 'ball', minMass: 1000 },
  },
  { type: 'bridge', id: 'bridge-1', from: [0, 0, 35], to: [0, 0, 45], width: 2, planks: 5, maxLoad: 800 },
]);

const FAR: Vec3 = [-20, 0.5, -20];
const FALLEN: Vec3 = [0, -6, 0];

function make(restartFromCheckpoint = true): GameRules {
  return new GameRules(level, { restartFromCheckpoint });
}
function at(rules: GameRules, p: Vec3, restartPressed = false): GameEvent[] {
  return rules.step({ ballPosition: p, restartPressed });
}
function types(events: GameEvent[]): string[] {
  return events.map((e) => e.type);
}

describe('GameRules', () => {
  it('starts playing at the spawn with 3 lives and no checkpoint', () => {
    const rules = make();
    expect(rules.status).toBe('playing');
    // The seed's three lives, as the player gets them (not START_LIVES against itself).
    expect(rules.lives).toBe(3);
    expect(rules.activeCheckpoint).toBeNull();
    expect(rules.material).toBe('wood');
  });

  it('activates a touched checkpoint once and makes it the active one', () => {
    const rules = make();
    expect(types(at(rules, [0, 0.5, 8.5]))).toContain('checkpoint'); // 1.5 m away: radii 0.5 + 1.2 overlap
    expect(rules.activeCheckpoint).toBe('cp-1');
    expect(types(at(rules, [0, 0.5, 10]))).not.toContain('checkpoint');
    at(rules, [0, 0.5, 20]);
    expect(rules.activeCheckpoint).toBe('cp-2');
  });

  it('does not activate a checkpoint the ball only passes near', () => {
    const rules = make();
    at(rules, [0, 0.5, 8.2 - 0.1]); // gap 0.1 m beyond touching distance 1.7
    expect(rules.activeCheckpoint).toBeNull();
  });

  it('loses a life on falling below the kill height and respawns at the spawn by default', () => {
    const rules = make();
    const events = at(rules, FALLEN);
    expect(events).toContainEqual(expect.objectContaining({ type: 'lifeLost', cause: 'fall', livesLeft: 2 }));
    expect(events).toContainEqual(
      expect.objectContaining({ type: 'respawn', position: level.spawn.position, material: 'wood' }),
    );
    expect(rules.lives).toBe(2);
  });

  it('respawns at the last active checkpoint with the material the ball had there', () => {
    const rules = make();
    at(rules, [0, 0.5, 5]); // rock switcher
    at(rules, [0, 0.5, 10]); // checkpoint as rock
    at(rules, [0, 0.5, 15]); // paper switcher
    expect(rules.material).toBe('paper');
    const events = at(rules, FALLEN);
    const respawn = events.find((e) => e.type === 'respawn');
    expect(respawn).toMatchObject({ position: [0, 0.5, 10], material: 'rock' });
    expect(events).toContainEqual(
      expect.objectContaining({ type: 'materialChanged', from: 'paper', to: 'rock' }),
    );
    expect(rules.material).toBe('rock');
  });

  it('switchers change the material once on touch', () => {
    const rules = make();
    const events = at(rules, [0, 0.5, 5]);
    expect(events).toContainEqual(
      expect.objectContaining({ type: 'materialChanged', from: 'wood', to: 'rock' }),
    );
    expect(types(at(rules, [0, 0.5, 5]))).not.toContain('materialChanged');
  });

  it('paper touching water fades out over DISSOLVE_TICKS, then a life is lost', () => {
    const rules = make();
    at(rules, [0, 0.5, 15]); // paper
    const inWater: Vec3 = [10, 0.3, 0]; // bottom at -0.2, water top at 0
    expect(types(at(rules, inWater))).toEqual(['dissolving']);
    expect(rules.status).toBe('dying');
    for (let i = 1; i < DISSOLVE_TICKS; i++) expect(types(at(rules, inWater))).not.toContain('lifeLost');
    expect(rules.opacity).toBeCloseTo(1 / DISSOLVE_TICKS, 9);
    const events = at(rules, inWater);
    expect(events).toContainEqual(
      expect.objectContaining({ type: 'lifeLost', cause: 'water', livesLeft: 2 }),
    );
    expect(rules.status).toBe('playing');
    expect(rules.opacity).toBe(1);
    // That it takes about a second of play is checked on the clock in simulationRules.test.ts.
  });

  it('where a fluid runs, paper dissolves on fluid contact, not on entering the water box', () => {
    const rules = make();
    at(rules, [0, 0.5, 15]); // paper
    const inBox: Vec3 = [10, 0.3, 0];
    // Inside the box but no particle near (the water splashed away): unharmed.
    expect(rules.step({ ballPosition: inBox, restartPressed: false, touchingWater: false })).toEqual([]);
    expect(rules.status).toBe('playing');
    // Far from every box, touched by particles (a splash): it dissolves.
    expect(types(rules.step({ ballPosition: FAR, restartPressed: false, touchingWater: true }))).toEqual([
      'dissolving',
    ]);
    expect(rules.status).toBe('dying');
  });

  it('wood in water is not harmed', () => {
    const rules = make();
    expect(at(rules, [10, 0.3, 0])).toEqual([]);
    expect(rules.status).toBe('playing');
  });

  it('game over after the last life restarts the level from the spawn with every checkpoint reset', () => {
    const rules = make();
    at(rules, [0, 0.5, 10]);
    at(rules, [5, 0.5, 0]); // extra life: 4
    at(rules, [0, 0.5, 28]); // not heavy enough: the gate stays shut
    for (let i = 0; i < 3; i++) at(rules, FALLEN);
    expect(rules.lives).toBe(1);
    const events = at(rules, FALLEN);
    expect(types(events)).toEqual(['lifeLost', 'gameOver']);
    expect(rules.status).toBe('gameOver');
    for (let i = 1; i < GAME_OVER_TICKS; i++) at(rules, FAR);
    expect(rules.status).toBe('gameOver');
    const restart = at(rules, FAR);
    expect(types(restart)).toContain('levelRestarted');
    expect(restart.find((e) => e.type === 'respawn')).toMatchObject({
      position: level.spawn.position,
      reason: 'levelRestart',
    });
    expect(rules.status).toBe('playing');
    expect(rules.lives).toBe(3);
    expect(rules.activeCheckpoint).toBeNull();
    expect(rules.activatedCheckpoints.size).toBe(0);
    expect(rules.collectedLives.size).toBe(0);
    expect(rules.levelTicks).toBe(0);
    // The checkpoint can be taken again.
    expect(types(at(rules, [0, 0.5, 10]))).toContain('checkpoint');
  });

  it('the restart input skips the game-over wait', () => {
    const rules = make();
    for (let i = 0; i < 3; i++) at(rules, FALLEN);
    expect(rules.status).toBe('gameOver');
    expect(types(at(rules, FAR, true))).toContain('levelRestarted');
  });

  it('an extra-life pickup adds one life, once', () => {
    const rules = make();
    expect(at(rules, [5, 0.5, 0])).toContainEqual(expect.objectContaining({ type: 'extraLife', lives: 4 }));
    at(rules, [5, 0.5, 0]);
    expect(rules.lives).toBe(4);
  });

  it('the goal completes the level with the time and medal, and freezes the timer', () => {
    const rules = make();
    for (let i = 0; i < 599; i++) at(rules, FAR);
    const events = at(rules, [0, 0.5, 50]);
    expect(events).toContainEqual({ type: 'levelComplete', tick: 600, elapsedSeconds: 5, medal: 'gold' });
    expect(rules.status).toBe('complete');
    at(rules, FALLEN);
    expect(rules.elapsedSeconds).toBe(5);
    expect(rules.lives).toBe(3);
  });

  it('medals follow the level times', () => {
    expect(medalFor(10, level.medals)).toBe('gold');
    expect(medalFor(10.01, level.medals)).toBe('silver');
    expect(medalFor(30, level.medals)).toBe('bronze');
    expect(medalFor(31, level.medals)).toBeNull();
  });

  it('R respawns at the checkpoint without costing a life, unless switched off', () => {
    const on = make(true);
    at(on, [0, 0.5, 10]);
    const events = at(on, FAR, true);
    expect(events.find((e) => e.type === 'respawn')).toMatchObject({
      position: [0, 0.5, 10],
      reason: 'restart',
    });
    expect(on.lives).toBe(3);
    const off = make(false);
    expect(at(off, FAR, true)).toEqual([]);
  });

  it('a weight-sensitive gate trigger opens only for a heavy ball', () => {
    const rules = make();
    at(rules, [0, 0.5, 28]);
    expect(rules.openGates.size).toBe(0);
    at(rules, [0, 0.5, 5]); // rock, 1361 kg
    expect(at(rules, [0, 0.5, 28])).toContainEqual(
      expect.objectContaining({ type: 'gateOpened', id: 'gate-1' }),
    );
  });

  it('a bridge collapses under a ball heavier than its load limit, not under a lighter one', () => {
    const rules = make();
    at(rules, [0, 0.5, 40]);
    expect(rules.collapsedBridges.size).toBe(0);
    at(rules, [0, 0.5, 5]);
    expect(at(rules, [0, 0.5, 40])).toContainEqual(
      expect.objectContaining({ type: 'bridgeCollapsed', id: 'bridge-1' }),
    );
  });

  it('a respawn rebuilds collapsed bridges but leaves opened gates open', () => {
    const rules = make();
    at(rules, [0, 0.5, 5]); // rock
    at(rules, [0, 0.5, 28]);
    at(rules, [0, 0.5, 40]);
    expect(rules.collapsedBridges.has('bridge-1')).toBe(true);
    expect(types(at(rules, FALLEN))).toEqual(['lifeLost', 'materialChanged', 'respawn']);
    expect(rules.collapsedBridges.size).toBe(0);
    expect(rules.openGates.has('gate-1')).toBe(true);
  });
});
