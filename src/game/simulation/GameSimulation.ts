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
import { FluidUnstableError } from '../../fluid/cpuSolver';
import { loadFluidKernels } from '../../fluid/wasm/wasmKernels';
import {
  CpuFluidPool,
  FluidPoolError,
  NO_FORCE,
  RESIDENT_DAMPING_RATE,
  type FluidPool,
  type PoolInfo,
} from '../water/fluidPool';
import type { ArrivedForce } from '../water/coupling';
import type { CoupledShape } from '../water/addedMass';
import { WaterCoupling, type CouplingOptions } from '../water/coupling';
import { dryGeysers, poolScenes, type PoolScene } from '../water/poolScene';
import { GAME_WORLD } from '../rules/world';
import { boxAround, type Box } from '../../core/box';
import type { Vec3 } from '../../core/vec';
import { TICK_RATE, TICK_SECONDS } from '../../core/constants';
import type { InputFrame } from '../../core/input';
import type { Quality } from '../../core/quality';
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

/**
 * How pools run: 'cpu' is the SPH reference solver in this thread (Node tests, tools); a function
 * builds each pool itself (the page: GpuFluidPool on Babylon's device); 'analytic' is the
 * labelled fallback where no fluid runs (Archimedes on the submerged cap, a drag, the geysers'
 * column push).
 */
export type WaterMode = 'analytic' | 'cpu' | PoolFactory;
export type PoolFactory = (pool: PoolScene) => Promise<FluidPool>;

/** A GPU that keeps falling behind is reported at most this often (ticks). */
const SLOW_REPORT_TICKS = 10 * TICK_RATE;

// The WASM kernels compiled first (asynchronously: a page's main thread may not compile them
// synchronously); where they do not load, the pool runs the TypeScript kernels.
const cpuPools: PoolFactory = (pool) => loadFluidKernels().then(() => new CpuFluidPool(pool));

export interface GameSimulationOptions {
  scene: Scene;
  /** A HavokPhysics instance (loadHavokNode() / loadHavokBrowser()). */
  havok: unknown;
  level: LevelData;
  settings?: Partial<GameSettings>;
  /** Default 'analytic'. */
  water?: WaterMode;
  waterQuality?: Quality;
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
  private readonly poolScenes: PoolScene[];
  private readonly pools: FluidPool[];
  private makePool: PoolFactory;
  private readonly fallbackPool: PoolFactory;
  /** Why pool k has no water (its rebuild and the fallback's both failed), for the overlay. */
  private readonly failures = new Map<number, string>();
  /** Pools being rebuilt after going unstable: they sit out until ready. */
  private readonly rebuilding = new Set<number>();
  /** Per pool: whether it was behind last tick (to report each slow-down once). */
  private readonly waterBehind: boolean[] = [];
  /** Havok's gravity lead per dynamic body (0: the ball, then the floaters). */
  private readonly movingVelocities = new MovingVelocities(GAME_WORLD.gravity, GAME_WORLD.stepSeconds);
  /** The ball's and the floaters' forces from the pools, made implicit (coupling.ts). */
  private readonly coupling: WaterCoupling;
  private readonly waterQuality: Quality | undefined;
  private readonly waterBudget: number | undefined;
  private lastSlowReport = -Infinity;
  /** Wall milliseconds the pools took in the last tick (on the GPU: recording and submitting only). */
  fluidMsPerTick = 0;
  private events: GameEvent[] = [];
  private disposed = false;
  private heading: number;
  private raiseView = false;

  static async create(opts: GameSimulationOptions): Promise<GameSimulation> {
    const mode = opts.water ?? 'analytic';
    const makePool = mode === 'cpu' ? cpuPools : mode === 'analytic' ? null : mode;
    const scenes = makePool ? poolScenes(opts.level, opts.waterQuality, undefined, opts.waterBudget) : [];
    const pools: FluidPool[] = [];
    try {
      for (const scene of scenes) pools.push(await makePool!(scene));
    } catch (error) {
      for (const pool of pools) pool.dispose();
      throw error;
    }
    return new GameSimulation(opts, scenes, pools, makePool ?? cpuPools);
  }

  private constructor(
    opts: GameSimulationOptions,
    scenes: PoolScene[],
    pools: FluidPool[],
    makePool: PoolFactory,
  ) {
    const { scene, level } = opts;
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
    const fluid = scenes.length > 0;
    this.poolScenes = scenes;
    this.pools = pools;
    this.makePool = makePool;
    this.fallbackPool = opts.fallbackWater ?? cpuPools;
    this.waters = fluid ? [] : elementsOfType(level, 'water').map((w) => boxAround(w.position, w.size));
    this.geysers = fluid ? dryGeysers(level) : elementsOfType(level, 'geyser');
    this.waterQuality = opts.waterQuality;
    this.waterBudget = opts.waterBudget;
    const shapes: CoupledShape[] = [
      { shape: 'sphere', radius: BALL_MATERIALS.wood.radius },
      ...this.floaterShapes.map((b) => ({
        shape: 'box' as const,
        halfSize: b.size.map((v) => v / 2) as Vec3,
      })),
    ];
    this.coupling = new WaterCoupling(
      shapes,
      scenes.map((p) => p.water),
      opts.coupling,
    );
  }

  /** Havok's pose of each push box and floating plank (floatingBodies order): for tests and tools. */
  floatingBodyStates(): BodyPose[] {
    return this.floaters.map((b) => b.state());
  }

  /** Whether the pools run a fluid solver (not the analytic fallback). */
  get fluidWater(): boolean {
    return this.pools.length > 0;
  }

  /** The pools' fluid (empty under the analytic fallback): for tests, tools and the debug overlay. */
  get fluidPools(): readonly FluidPool[] {
    return this.pools;
  }

  /**
   * Resolves once every pool's force for the next tick has arrived. Test mode awaits it before
   * each tick, so a result does not depend on how fast the GPU answers; play never waits.
   */
  async settleWater(): Promise<void> {
    await Promise.all(this.pools.map((p) => p.settle()));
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
        }),
      );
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
      touchingWater: this.pools.length > 0 ? this.pools.some((p) => p.ballContacts > 0) : undefined,
    });
    for (const event of events) this.apply(event);
    for (const entity of this.entities) entity.afterRules?.(rules);
    this.ball.mesh.visibility = rules.opacity;
    this.events.push(...events);
  }

  /**
   * Every pool advances one tick with the ball where Havok has it; the fluid's force and torque
   * from COUPLING_LAG_TICKS ago go to the ball. A pool that goes unstable is rebuilt at rest.
   */
  private applyFluidForces(): void {
    if (this.pools.length === 0) return;
    const started = performance.now();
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
    this.coupling.startTick(states);
    const masses = [ballMass(BALL_MATERIALS[this.ball.material]), ...this.floaterShapes.map((b) => b.mass)];
    const dynamics = masses.map((m, b) => this.coupling.dynamics(b, m));
    const arrived = states.slice(0, 1 + this.floaters.length).map(() => [] as ArrivedForce[]);
    this.pools.forEach((pool, k) => {
      if (!this.rebuilding.has(k)) {
        try {
          pool.tick(states, dynamics);
        } catch (error) {
          if (!(error instanceof FluidUnstableError || error instanceof FluidPoolError)) throw error;
          this.rebuildPool(k, error);
        }
      }
      // A pool sitting out (rebuilding) adds nothing; its place keeps the pools' order.
      const sittingOut = this.rebuilding.has(k);
      arrived.forEach((list, b) => list.push(sittingOut ? NO_FORCE : pool.bodyForce(b)));
      if (sittingOut || pool.behind === this.waterBehind[k]) return;
      this.waterBehind[k] = pool.behind;
      const tick = this.rules.tick + 1;
      if (pool.behind && tick - this.lastSlowReport >= SLOW_REPORT_TICKS) {
        this.lastSlowReport = tick;
        this.events.push({ type: 'waterSlowed', tick, pool: pool.id });
      }
    });
    // A relaxing pool's resident floaters come to rest with its water (PoolRelaxation).
    const keep = Math.exp(-RESIDENT_DAMPING_RATE * TICK_SECONDS);
    for (const b of new Set(this.pools.flatMap((p) => p.relaxingResidents))) this.floaters[b - 1].damp(keep);
    arrived.forEach((forces, b) => {
      const { force, torque, extraMass } = this.coupling.forBody(b, forces);
      if (b === 0) {
        this.ball.setExtraMass(extraMass);
        this.ball.applyForce(force);
        this.ball.applyTorque(torque);
      } else {
        this.floaters[b - 1].setExtraMass(extraMass);
        this.floaters[b - 1].applyForceAndTorque(force, torque);
      }
    });
    this.fluidMsPerTick = performance.now() - started;
  }

  /** Under the analytic fallback, push boxes, planks and rafts float on the water boxes (boxWaterForce). */
  private applyAnalyticFloat(): void {
    if (this.pools.length > 0 || this.waters.length === 0) return;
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

  /** Every pool's scene with its water seeded around where the bodies are now. */
  private scenesNow(): PoolScene[] {
    const at = [
      this.ball.position(),
      ...this.floaters.map((b) => b.position()),
      ...this.solids.map((b) => b.state().position),
    ];
    return poolScenes(this.level, this.waterQuality, at, this.waterBudget);
  }

  /** Replaces pool k by a new one at rest (after it went unstable or failed); the ball keeps its state. */
  private rebuildPool(k: number, cause: FluidUnstableError | FluidPoolError): void {
    const old = this.pools[k];
    this.rebuilding.add(k);
    this.events.push({
      type: 'waterReset',
      tick: this.rules.tick + 1,
      pool: old.id,
      ...(cause instanceof FluidPoolError ? { reason: cause.message } : {}),
    });
    old.dispose();
    const scene = this.scenesNow()[k];
    const failed = (error: unknown, fallback: 'cpu' | 'none'): void => {
      const reason = error instanceof Error ? error.message : String(error);
      this.events.push({ type: 'waterFailed', tick: this.rules.tick + 1, pool: old.id, reason, fallback });
      if (fallback === 'none') this.failures.set(k, reason);
    };
    // Each step's failure is reported; a pool that nothing can rebuild sits out (no water force)
    // while the level goes on.
    void this.makePool(scene)
      .catch((error: unknown) => {
        failed(error, 'cpu');
        return this.fallbackPool(scene);
      })
      .then(
        (pool) => {
          if (this.disposed) return pool.dispose();
          this.pools[k] = pool;
          this.rebuilding.delete(k);
          this.failures.delete(k);
        },
        (error: unknown) => failed(error, 'none'),
      );
  }

  /**
   * Rebuilds every pool with `makePool` (a new GPU device after Babylon restored a lost one):
   * re-seeded at rest, the ball keeps its state. Resolves when all are running again.
   */
  async rebuildWater(makePool: PoolFactory): Promise<void> {
    this.makePool = makePool;
    const fresh = await Promise.all(this.scenesNow().map((scene) => makePool(scene)));
    for (const pool of this.pools) pool.dispose();
    fresh.forEach((pool, k) => (this.pools[k] = pool));
    this.rebuilding.clear();
    this.failures.clear();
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
        this.coupling.reset();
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
      water: this.waterInfo(),
    };
  }

  private waterInfo(): PoolInfo[] {
    if (this.pools.length > 0)
      return this.pools.map((p, k) => {
        const failure = this.failures.get(k);
        return failure === undefined ? p.info() : { ...p.info(), particles: 0, failure };
      });
    return elementsOfType(this.level, 'water').map((w, i) => ({
      id: w.id ?? `water-${i}`,
      solver: 'analytic',
      particles: 0,
      simulatedSeconds: 0,
      subSteps: 0,
      heldTicks: 0,
    }));
  }

  /** The events since the last call, oldest first. */
  drainEvents(): GameEvent[] {
    const out = this.events;
    this.events = [];
    return out;
  }

  dispose(): void {
    this.disposed = true;
    for (const pool of this.pools) pool.dispose();
    for (const entity of this.entities) entity.dispose();
    this.ball.dispose();
    this.levelRoot.dispose();
    this.looks.dispose();
    this.world.dispose();
  }
}
