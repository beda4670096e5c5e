import type { Scene } from '@babylonjs/core/scene';
import type { Mesh } from '@babylonjs/core/Meshes/mesh';
import { TransformNode } from '@babylonjs/core/Meshes/transformNode';
import { PhysicsWorld } from '../../physics/physicsWorld';
import { MovingVelocities } from '../../physics/movingVelocity';
import { elementsOfType, type LevelData } from '../levels/levelSchema';
import {
  ballForces,
  boxWaterForce,
  clampHorizontalSpeed,
  pushDirection,
  type GeyserZone,
} from '../rules/ballForces';
import type { GameEvent, GameStatus } from '../rules/events';
import { GameRules } from '../rules/gameRules';
import { BALL_MATERIALS, ballMass } from '../rules/materials';
import { fanColumn, type FanColumn } from '../rules/airFlow';
import { padLaunchSpeed, padStruck, padSurface, type PadSurface } from '../rules/bouncePad';
import type { BouncePadEntity } from './entities/bouncePad';
import { DEFAULT_SETTINGS, type GameSettings } from '../save/saveData';
import { BallEntity } from './entities/ballEntity';
import { buildLevel } from './entities/buildLevel';
import type { LevelEntity } from './entities/levelEntity';
import { LookCache } from '../../render/materials/lookCache';
import type {
  BodyPose,
  FloatingBodyEntity,
  MovingSolidEntity,
  PushBoxEntity,
} from './entities/movingElements';
import { floatingBodies, type FloatingBody } from '../levels/floatingBodies';
import { RESIDENT_DAMPING_RATE, type FluidPool, type PoolInfo } from '../water/fluidPool';
import type { CoupledShape } from '../water/addedMass';
import type { CouplingOptions } from '../water/coupling';
import { dryGeysers } from '../water/poolScene';
import { LevelWater, type PoolFactory, type WaterMode } from '../water/levelWater';
import { GAME_WORLD } from '../rules/world';
import { boxAround, type Box } from '../../core/box';
import type { Vec3 } from '../../core/vec';
import { TICK_RATE, TICK_SECONDS } from '../../core/constants';
import type { InputFrame } from '../../core/input';
import type { WaterQuality } from '../../core/quality';
import type { BallMaterialName } from '../levels/ballMaterialNames';

export interface GameSnapshot {
  ball: { position: Vec3; velocity: Vec3; material: BallMaterialName; radius: number; opacity: number };
  lives: number;
  activeCheckpoint: string | null;
  status: GameStatus;
  /** Ticks since the simulation was created. */
  tick: number;
  /** Level timer: seconds since the level (re)started, frozen on completion. */
  elapsedSeconds: number;
  /** View heading in quarter turns, 0..3 (0 looks along +z, 1 along +x). */
  viewHeading: number;
  /** Whether the raise-view input is held this tick (for the camera). */
  raiseView: boolean;
  levelId: string;
  /** One entry per water element: which solver runs it, its particles and fluid time. */
  water: PoolInfo[];
}

export interface GameSimulationOptions {
  scene: Scene;
  /** A HavokPhysics instance (loadHavokNode() / loadHavokBrowser()). */
  havok: unknown;
  level: LevelData;
  settings?: Partial<GameSettings>;
  /** Default 'analytic'. */
  water?: WaterMode;
  /** 'auto': timed at the start and rebuilt at the finest spacing that fits (autoQuality.ts). */
  waterQuality?: WaterQuality;
  /** How the pools' lagged forces are made implicit (game/water/coupling.ts); default: all of it. */
  coupling?: CouplingOptions;
  /** Particles per pool at most (the CPU worker's budget); default: the quality's spacing alone. */
  waterBudget?: number;
  /**
   * What rebuilds a pool when `water`'s factory rejects (a lost or refused GPU): the app passes its
   * CPU worker; default a CPU pool in this thread.
   */
  fallbackWater?: PoolFactory;
}

/**
 * The whole game in one fixed step: input → forces → Havok step → rules →
 * events. It builds the level's meshes (built-in StandardMaterials only) in
 * the given scene; the browser adds camera, lights, sky and HUD and calls
 * tick() at TICK_RATE, rendering in between. Node runs it on a NullEngine.
 */
export class GameSimulation {
  readonly levelRoot: TransformNode;
  private readonly world: PhysicsWorld;
  private readonly rules: GameRules;
  private readonly ball: BallEntity;
  private readonly looks: LookCache;
  private readonly entities: LevelEntity[];
  private readonly pushBoxes: PushBoxEntity[];
  /** Push boxes and floating planks: bodies 1… of every pool (floatingBodies order). */
  private readonly floaters: FloatingBodyEntity[];
  private readonly floaterShapes: FloatingBody[];
  /** Moving platforms and gates that reach into a pool: the pools' last bodies, moved by script. */
  private readonly solids: MovingSolidEntity[];
  /** Water boxes that the analytic fallback serves (all of them when no fluid runs). */
  private readonly waters: Box[];
  private readonly geysers: GeyserZone[];
  private readonly fans: FanColumn[];
  private readonly pads: PadSurface[];
  private readonly padEntities: BouncePadEntity[];
  /** The level's pools and their coupling to the ball and the floaters (game/water/levelWater.ts). */
  private readonly water: LevelWater;
  /** Havok's gravity lead per dynamic body (0: the ball, then the floaters). */
  private readonly movingVelocities = new MovingVelocities(GAME_WORLD.gravity, GAME_WORLD.stepSeconds);
  private readonly events: GameEvent[];
  private heading: number;
  private raiseView = false;

  static async create(opts: GameSimulationOptions): Promise<GameSimulation> {
    const events: GameEvent[] = [];
    const shapes: CoupledShape[] = [
      { shape: 'sphere', radius: BALL_MATERIALS.wood.radius },
      ...floatingBodies(opts.level).map((b) => ({
        shape: 'box' as const,
        halfSize: b.size.map((v) => v / 2) as Vec3,
      })),
    ];
    const water = await LevelWater.create({ ...opts, shapes, emit: (e) => events.push(e) });
    return new GameSimulation(opts, water, events);
  }

  private constructor(opts: GameSimulationOptions, water: LevelWater, events: GameEvent[]) {
    const { scene, level } = opts;
    this.water = water;
    this.events = events;
    const scenes = water.scenes;
    const settings = { ...DEFAULT_SETTINGS, ...opts.settings };
    this.world = new PhysicsWorld(scene, opts.havok, GAME_WORLD);
    this.looks = new LookCache(scene);
    this.levelRoot = new TransformNode(`level-${level.id}`, scene);
    const fluidElements = new Set<object>(
      scenes.flatMap((p) => [p.elementIndex, ...p.geyserElements]).map((i) => level.elements[i]),
    );
    const built = buildLevel(level, {
      scene,
      world: this.world,
      root: this.levelRoot,
      looks: this.looks,
      fluidElements,
    });
    this.entities = built.entities;
    this.pushBoxes = built.pushBoxes;
    this.floaters = built.floaters;
    this.floaterShapes = floatingBodies(level);
    // The moving platforms and gates that the pools' scenes made bodies (every pool has the same).
    const poolBodies = new Set(scenes[0]?.bodyIds ?? []);
    this.solids = built.solids.filter((b) => poolBodies.has(b.id));
    this.rules = new GameRules(level, { restartFromCheckpoint: settings.restartFromCheckpoint });
    this.ball = new BallEntity(this.world, this.looks, level.spawn.position, level.spawn.material);
    this.heading = level.spawn.heading;
    const fluid = water.fluid;
    this.waters = fluid ? [] : elementsOfType(level, 'water').map((w) => boxAround(w.position, w.size));
    this.geysers = fluid ? dryGeysers(level) : elementsOfType(level, 'geyser');
    this.fans = elementsOfType(level, 'fan').map(fanColumn);
    this.pads = elementsOfType(level, 'bouncePad').map(padSurface);
    this.padEntities = built.pads;
  }

  /** Havok's pose of each push box and floating plank (floatingBodies order): for tests and tools. */
  floatingBodyStates(): BodyPose[] {
    return this.floaters.map((b) => b.state());
  }

  /** Whether the pools run a fluid solver (not the analytic fallback). */
  get fluidWater(): boolean {
    return this.water.fluid;
  }

  /** The pools' fluid (empty under the analytic fallback): for tests, tools and the debug overlay. */
  get fluidPools(): readonly FluidPool[] {
    return this.water.fluidPools;
  }

  /** Wall milliseconds the pools took in the last tick (on the GPU: recording and submitting only). */
  /** Changes whenever a pool is replaced (a rebuild, `auto` quality's choice): views of their buffers rebind. */
  get waterGeneration(): number {
    return this.water.generation;
  }

  get fluidMsPerTick(): number {
    return this.water.msPerTick;
  }

  /**
   * Resolves once every pool's force for the next tick has arrived. Test mode awaits it before
   * each tick, so a result does not depend on how fast the GPU answers; play never waits.
   */
  async awaitWaterForces(): Promise<void> {
    await this.water.awaitForces();
  }

  get ballMesh(): Mesh {
    return this.ball.mesh;
  }

  /** The ball's pose and velocities (what replays record per tick). */
  ballState(): { position: Vec3; orientation: [number, number, number, number]; velocity: Vec3 } {
    const s = this.ball.state();
    return { position: s.position, orientation: s.orientation, velocity: s.velocity };
  }

  /** Moves the ball and sets its velocity (tests and tools: a throw or a run-up in one call). */
  placeBall(position: Vec3, velocity: Vec3 = [0, 0, 0]): void {
    this.ball.teleport(position);
    this.ball.setVelocity(velocity);
  }

  /** Moves push box or floating plank `index` (floatingBodies order) to `position`, at rest. */
  placeFloatingBody(index: number, position: Vec3): void {
    this.floaters[index].place(position);
  }

  /** Exactly one fixed physics + rules step. */
  tick(input: InputFrame): void {
    const rules = this.rules;
    const tick = rules.tick;
    if (input.rotateView !== 0) {
      this.heading = (this.heading + input.rotateView + 4) % 4;
      this.events.push({ type: 'viewRotated', tick: tick + 1, heading: this.heading });
    }
    this.raiseView = input.raiseView;
    const controllable = rules.status === 'playing';
    const push = controllable
      ? pushDirection(input.moveX, input.moveY, this.heading)
      : ([0, 0] as [number, number]);
    for (const entity of this.entities) entity.beforeStep?.(tick);
    if (rules.status === 'gameOver') {
      this.ball.teleport(this.level.spawn.position);
    } else {
      this.applyFluidForces();
      this.applyAnalyticFloat();
      this.ball.applyForce(
        ballForces({
          material: this.ball.material,
          position: this.ball.position(),
          velocity: this.ball.velocity(),
          push,
          waters: this.waters,
          geysers: this.geysers,
          fans: this.fans,
          seconds: tick / TICK_RATE,
        }),
      );
      this.strikePads(tick);
    }
    this.world.step();
    const v = this.ball.velocity();
    const capped = clampHorizontalSpeed(v, BALL_MATERIALS[this.ball.material].maxSpeed);
    if (capped !== v) this.ball.setVelocity(capped);

    const blockPositions = new Map(this.pushBoxes.map((b) => [b.id, b.position()] as [string, Vec3]));
    const events = rules.step({
      ballPosition: this.ball.position(),
      blockPositions,
      restartPressed: input.restart,
      touchingWater: this.water.ballTouching,
    });
    for (const event of events) this.apply(event);
    for (const entity of this.entities) entity.afterRules?.(rules);
    this.ball.mesh.visibility = rules.opacity;
    this.events.push(...events);
  }

  /**
   * A bounce pad the ball strikes in this step launches it (rules/bouncePad.ts): its vertical speed
   * is set before Havok steps, so the contact never happens and Havok adds no bounce of its own.
   */
  private strikePads(tick: number): void {
    if (this.pads.length === 0) return;
    const material = BALL_MATERIALS[this.ball.material];
    const v = this.ball.velocity();
    const hit = padStruck(this.pads, this.ball.position(), v, material.radius, TICK_SECONDS);
    if (hit < 0) return;
    this.ball.setVelocity([v[0], padLaunchSpeed(material.restitution, -v[1], this.pads[hit]), v[2]]);
    this.padEntities[hit].fired(tick + 1);
  }

  /**
   * Every pool advances one tick with the ball where Havok has it; the fluid's force and torque
   * from COUPLING_LAG_TICKS ago go to the ball and the floaters (LevelWater).
   */
  private applyFluidForces(): void {
    if (!this.water.fluid) return;
    // Body 0 is the ball, then the push boxes, planks and rafts in level order, then the moving
    // platforms and gates in water (PoolScene.bodyIds). Only the first two kinds feel the water.
    // The ball and the floaters go in at the velocity Havok will move them at (MovingVelocities).
    const moving = (s: BodyPose, b: number): BodyPose => ({
      ...s,
      velocity: this.movingVelocities.of(b, s.position, s.velocity),
    });
    const states = [
      moving(this.ball.state(), 0),
      ...this.floaters.map((f, k) => moving(f.state(), 1 + k)),
      ...this.solids.map((b) => b.state()),
    ];
    const masses = [ballMass(BALL_MATERIALS[this.ball.material]), ...this.floaterShapes.map((b) => b.mass)];
    const { forces, relaxingResidents } = this.water.tick(states, masses, this.rules.tick + 1);
    // A relaxing pool's resident floaters come to rest with its water (PoolRelaxation).
    const keep = Math.exp(-RESIDENT_DAMPING_RATE * TICK_SECONDS);
    for (const b of relaxingResidents) this.floaters[b - 1].damp(keep);
    forces.forEach(({ force, torque, extraMass }, b) => {
      if (b === 0) {
        this.ball.setExtraMass(extraMass);
        this.ball.applyForce(force);
        this.ball.applyTorque(torque);
      } else {
        this.floaters[b - 1].setExtraMass(extraMass);
        this.floaters[b - 1].applyForceAndTorque(force, torque);
      }
    });
  }

  /** Under the analytic fallback, push boxes, planks and rafts float on the water boxes (boxWaterForce). */
  private applyAnalyticFloat(): void {
    if (this.water.fluid || this.waters.length === 0) return;
    this.floaters.forEach((body, k) => {
      const { size, mass } = this.floaterShapes[k];
      const s = body.state();
      const { force, torque } = boxWaterForce(
        size,
        mass,
        s.position,
        s.velocity,
        s.angularVelocity,
        this.waters,
        s.orientation,
      );
      if (force[1] !== 0) body.applyForceAndTorque(force, torque);
    });
  }

  /**
   * Rebuilds every pool with `makePool` (a new GPU device after Babylon restored a lost one):
   * re-seeded at rest around the bodies where they are now, the ball keeps its state. Resolves
   * when all are running again.
   */
  async rebuildWater(makePool: PoolFactory): Promise<void> {
    await this.water.rebuildAll(makePool, [
      this.ball.position(),
      ...this.floaters.map((b) => b.position()),
      ...this.solids.map((b) => b.state().position),
    ]);
  }

  private get level(): LevelData {
    return this.rules.level;
  }

  private apply(event: GameEvent): void {
    switch (event.type) {
      case 'materialChanged':
        this.ball.setMaterial(event.to);
        break;
      case 'respawn':
        this.water.resetCoupling();
        this.ball.setMaterial(event.material);
        this.ball.teleport(event.position);
        if (event.reason === 'levelRestart') this.heading = this.level.spawn.heading;
        else for (const entity of this.entities) entity.respawned?.(this.rules);
        break;
      case 'levelRestarted':
        for (const entity of this.entities) entity.reset?.();
        break;
      case 'gameOver':
        this.ball.teleport(this.level.spawn.position);
        break;
      default:
        break;
    }
  }

  snapshot(): GameSnapshot {
    const rules = this.rules;
    return {
      ball: {
        position: this.ball.position(),
        velocity: this.ball.velocity(),
        material: this.ball.material,
        radius: BALL_MATERIALS[this.ball.material].radius,
        opacity: rules.opacity,
      },
      lives: rules.lives,
      activeCheckpoint: rules.activeCheckpoint,
      status: rules.status,
      tick: rules.tick,
      elapsedSeconds: rules.elapsedSeconds,
      viewHeading: this.heading,
      raiseView: this.raiseView,
      levelId: this.level.id,
      water: this.water.info(),
    };
  }

  /** The events since the last call, oldest first. */
  drainEvents(): GameEvent[] {
    // Emptied in place: the water's emit (LevelWater) pushes into this same array.
    return this.events.splice(0);
  }

  dispose(): void {
    this.water.dispose();
    for (const entity of this.entities) entity.dispose();
    this.ball.dispose();
    this.levelRoot.dispose();
    this.looks.dispose();
    this.world.dispose();
  }
}
