import type { AbstractEngine } from '@babylonjs/core/Engines/abstractEngine';
import { Scene } from '@babylonjs/core/scene';
import { Quaternion, Vector3 } from '@babylonjs/core/Maths/math.vector';
import { GameSimulation, type GameSnapshot } from '../game/simulation';
import { countWaterIncident, type GameEvent, type WaterIncidents } from '../game/rules';
import { LevelError, type LevelData } from '../game/levels';
import { BallSoundTracker } from '../audio/ballSounds';
import type { GameSettings } from '../game/save';
import { cameraOptionsFrom, FollowCamera } from '../render/followCamera';
import { createEnvironment, type EnvironmentOptions } from '../render/environment';
import { BallLook } from '../render/ballLook';
import { highlightMaterial } from '../render/cameraTestHooks';
import { decorateLevel } from '../render/levelDecor';
import { NatureLayer, natureOptionsFrom } from '../render/nature/natureLayer';
import {
  surfaceQuality,
  WaterView,
  type WaterRenderMode,
  type WaterViewSource,
} from '../render/waterSurface/waterView';
import { WaterInstances } from '../render/waterInstances';
import { JetStreams } from '../render/waterSurface/jetStreams';
import type { JetShape } from '../render/waterSurface/jetParticles';
import type { WebGPUEngine } from '@babylonjs/core/Engines/webgpuEngine';
import type { AbstractMesh } from '@babylonjs/core/Meshes/abstractMesh';
import { WorkerFluidPool } from '../game/water/workerFluidPool';
import { GpuFluidPool } from '../game/water/gpuFluidPool';
import { waterMode, type WaterChoice } from './waterSetup';
import { WORKER_POOL_BUDGET } from '../game/water/particleBudget';
import { GhostRecorder, type GhostTrack } from '../game/replay/ghost';
import { GhostLook } from '../render/ghostLook';
import { releaseSceneGpuCaches } from '../render/gpuCaches';
import { TICK_SECONDS, TICK_RATE, GRAVITY } from '../core/constants';
import type { InputFrame } from '../core/input';
import type { Quality, WaterQuality } from '../core/quality';

export interface GhostOptions {
  /** The level's best run, if one was kept. */
  track?: GhostTrack;
  show: boolean;
}

export interface WaterOptions {
  choice: WaterChoice;
  /** 'auto': timed at the level's start (autoQuality.ts). */
  quality: WaterQuality;
  /** How the GPU pools are drawn (default 'surface'); worker pools always draw instances. */
  render?: WaterRenderMode;
  /** The graphics preset, for the surface's cost (default 'medium'). */
  graphicsQuality?: Quality;
  /** Whether GPU pools run spray, foam and bubbles (default true; wantsDiffuse). */
  diffuse?: boolean;
}

function toVector(v: readonly [number, number, number]): Vector3 {
  return new Vector3(v[0], v[1], v[2]);
}

/**
 * What draws the water (tests): its mode, whether it binds only the solvers' and the jets' own
 * buffers, how many dry-land jets it draws as water, and how many of their stand-in cylinders show.
 */
export interface WaterViewInfo {
  mode: WaterRenderMode;
  bindsSolverBuffers: boolean;
  jets: number;
  jetStandInsShown: number;
}

/**
 * One level being played: its own scene (disposed as a whole when the level
 * ends), the simulation that owns the rules and physics, and what the player
 * sees around it: light, camera, the ball's look. `tick` is the fixed step;
 * `render` draws with the camera eased toward the ball position interpolated
 * between the last two ticks by `alpha` (MarbleBlast's tick/render split).
 */
export class LevelSession {
  private previousBall = new Vector3();
  private currentBall = new Vector3();
  private latest: GameSnapshot;
  private raised = false;
  private readonly savedBall = new Vector3();
  private readonly previousSpin = Quaternion.Identity();
  private readonly currentSpin = Quaternion.Identity();
  private readonly savedSpin = Quaternion.Identity();
  private readonly events: GameEvent[] = [];
  private readonly ballLook: BallLook;
  private waterView: WaterView | null = null;
  /** The dry-land geysers drawn as water with the pools (WebGPU only), and the stand-ins they hide. */
  private jets: JetStreams | null = null;
  private jetStandIns: AbstractMesh[] = [];
  private waterRenderMode: WaterRenderMode;
  private workerLooks: { pool: WorkerFluidPool; look: WaterInstances }[] = [];
  private readonly restoreObserver: { remove(): void } | null;
  /** This run, for the ghost if it becomes the best. */
  readonly ghostRecorder = new GhostRecorder();
  private readonly ghostLook: GhostLook | null;
  /** Where the ghost was drawn last (tests). */
  ghostAt: [number, number, number] | null = null;
  private disposed = false;
  /** The rebuild after the last device loss (resolved when there was none). */
  private waterRestoring: Promise<void> = Promise.resolve();
  /** The simulation's waterGeneration the view was built for. */
  private shownGeneration = -1;
  /** The ball's rolling, impacts and splashes, followed tick by tick (src/audio/ballSounds.ts). */
  readonly ballSounds: BallSoundTracker;
  /** Pools rebuilt, the non-finite values behind it, failed rebuilds: since the level was loaded (tests, soak). */
  readonly waterIncidents: WaterIncidents = { resets: 0, nonFiniteValues: 0, failures: 0 };

  private constructor(
    readonly level: LevelData,
    readonly scene: Scene,
    readonly simulation: GameSimulation,
    readonly camera: FollowCamera,
    readonly water: WaterOptions,
    ghost: GhostOptions,
    look: EnvironmentOptions,
  ) {
    this.latest = simulation.snapshot();
    this.ballSounds = new BallSoundTracker(1 / TICK_RATE, level);
    this.currentBall = toVector(this.latest.ball.position);
    this.previousBall.copyFrom(this.currentBall);
    this.readSpin(this.currentSpin);
    this.previousSpin.copyFrom(this.currentSpin);
    this.ballLook = new BallLook(scene, simulation.ballMesh, this.latest.ball.material, {
      reducedMotion: look.reducedMotion,
    });
    camera.snapTo(this.currentBall, this.latest.viewHeading);
    this.waterRenderMode = water.render ?? 'surface';
    this.showWater();
    this.ghostLook =
      ghost.show && ghost.track ? new GhostLook(scene, ghost.track, this.latest.ball.radius) : null;
    this.ghostRecorder.record(this.levelTick(), this.latest.ball.position);
    // Babylon re-creates a lost device by itself; our pools' buffers died with the old one.
    const observer =
      water.choice === 'gpu'
        ? scene.getEngine().onContextRestoredObservable.add(() => {
            this.waterRestoring = this.restoreWater();
          })
        : null;
    this.restoreObserver = observer
      ? { remove: () => scene.getEngine().onContextRestoredObservable.remove(observer) }
      : null;
  }

  static async create(
    engine: AbstractEngine,
    havok: unknown,
    level: LevelData,
    settings: Partial<GameSettings>,
    water: WaterOptions = { choice: 'analytic', quality: 'medium' },
    ghost: GhostOptions = { show: false },
    /** Shadows, post-process, reduced motion and quality (from the settings; defaults when left out). */
    look: EnvironmentOptions = {},
  ): Promise<LevelSession> {
    const scene = new Scene(engine);
    try {
      const environment = createEnvironment(scene, level.timeOfDay, look);
      const camera = new FollowCamera(scene, cameraOptionsFrom(settings));
      scene.activeCamera = camera.camera;
      const build = (choice: WaterChoice) =>
        GameSimulation.create({
          scene,
          havok,
          level,
          settings,
          water: waterMode(engine, choice, water.diffuse ?? true),
          // The worker's CPU carries the low budget whatever the setting says.
          waterQuality: choice === 'worker' && water.quality !== 'auto' ? 'low' : water.quality,
          waterBudget: choice === 'worker' ? WORKER_POOL_BUDGET : undefined,
          // A GPU pool that cannot be rebuilt goes on in the CPU worker (at the worker's budget).
          fallbackWater: (pool) => WorkerFluidPool.create(pool),
        });
      let used = water;
      let simulation: GameSimulation;
      try {
        simulation = await build(water.choice);
      } catch (error) {
        // The GPU solver could not start on this device (its limits, checked before any pool):
        // the pools run on the CPU solver in a worker rather than the level failing. (A single
        // pool that fails to start goes to `fallbackWater` inside LevelWater instead.)
        if (water.choice !== 'gpu' || error instanceof LevelError) throw error;
        console.warn(`GPU water failed to start, running the pools in a worker: ${(error as Error).message}`);
        used = { ...water, choice: 'worker' };
        simulation = await build('worker');
      }
      decorateLevel(scene, level, simulation.fluidWater);
      environment.dress({
        camera: camera.camera,
        levelRoot: simulation.levelRoot,
        ball: simulation.ballMesh,
      });
      camera.setCourse(level, simulation.ballMesh);
      new NatureLayer(scene, level, natureOptionsFrom(settings)); // disposed with the scene
      return new LevelSession(level, scene, simulation, camera, used, ghost, environment.options);
    } catch (error) {
      scene.dispose();
      throw error;
    }
  }

  /** One fixed step of rules and physics. */
  tick(input: InputFrame): void {
    this.simulation.tick(input);
    this.raised = input.raiseView;
    this.latest = this.simulation.snapshot();
    this.observeBallSound();
    this.previousBall.copyFrom(this.currentBall);
    this.currentBall = toVector(this.latest.ball.position);
    this.previousSpin.copyFrom(this.currentSpin);
    this.readSpin(this.currentSpin);
    for (const event of this.simulation.drainEvents()) {
      this.events.push(event);
      countWaterIncident(this.waterIncidents, event);
      if (event.type === 'levelRestarted') this.ghostRecorder.reset();
      // A respawn moves the ball across the level: cut, do not ease.
      if (event.type === 'respawn') {
        this.camera.respawned(this.latest.ball.position);
        this.previousBall.copyFrom(this.currentBall);
        this.previousSpin.copyFrom(this.currentSpin);
        this.camera.snapTo(this.currentBall, this.latest.viewHeading);
      }
      if (event.type === 'materialChanged') this.ballLook.setMaterial(event.to, true);
    }
    this.camera.observe(this.latest.ball.position);
    this.ghostRecorder.record(this.levelTick(), this.latest.ball.position);
  }

  private observeBallSound(): void {
    const { position, velocity, material, radius } = this.latest.ball;
    const pools = this.simulation.fluidPools;
    // SPH pools: particles touch the ball; the analytic water: the tracker checks the level's boxes.
    const inWater = pools.length > 0 ? pools.some((p) => p.ballContacts > 0) : undefined;
    this.ballSounds.observe({ position, velocity, material, radius, inWater });
  }

  /** The level timer in ticks (it restarts with the level and stops at the goal). */
  private levelTick(): number {
    return Math.round(this.latest.elapsedSeconds * TICK_RATE);
  }

  /** The ball's orientation after the last tick (identity before physics has set one). */
  private readSpin(target: Quaternion): void {
    const q = this.simulation.ballMesh.rotationQuaternion;
    if (q) target.copyFrom(q);
    else target.copyFrom(Quaternion.Identity());
  }

  /** Puts the camera on the ball at once (respawns, test screenshots). */
  snapCamera(): void {
    this.camera.snapTo(this.currentBall, this.latest.viewHeading);
  }

  snapshot(): GameSnapshot {
    return this.latest;
  }

  /** Events since the last call, oldest first. */
  takeEvents(): GameEvent[] {
    return this.events.splice(0, this.events.length);
  }

  /**
   * Draws a frame. `dtSeconds` eases the camera (0 keeps it where it is, as
   * while paused); `alpha` is the fraction of the next tick already banked.
   */
  render(dtSeconds: number, alpha: number): void {
    // A pool replaced since the view was built (a rebuild, `auto` quality): draw the new buffers.
    if (this.shownGeneration !== this.simulation.waterGeneration) this.showWater();
    const ball = Vector3.Lerp(this.previousBall, this.currentBall, Math.min(1, Math.max(0, alpha)));
    if (dtSeconds > 0) this.camera.update(ball, this.latest.viewHeading, this.raised, dtSeconds);
    // Draw the ball where (and as turned as) it is between ticks, then put the mesh back exactly:
    // the simulation reads the mesh transform, so the next tick must see the true one.
    const mesh = this.simulation.ballMesh;
    const spin = mesh.rotationQuaternion;
    this.savedBall.copyFrom(mesh.position);
    mesh.position.copyFrom(ball);
    if (spin) {
      this.savedSpin.copyFrom(spin);
      Quaternion.SlerpToRef(this.previousSpin, this.currentSpin, Math.min(1, Math.max(0, alpha)), spin);
    }
    this.ballLook.update(this.latest.ball.opacity);
    this.jets?.update(this.latest.tick * TICK_SECONDS);
    if (this.ghostLook) this.ghostAt = this.ghostLook.update(this.levelTick());
    for (const { pool, look } of this.workerLooks) if (pool.positions) look.update(pool.positions);
    try {
      this.scene.render();
    } finally {
      mesh.position.copyFrom(this.savedBall);
      if (spin) spin.copyFrom(this.savedSpin);
    }
  }

  /** The cylinders the level built for its dry-land geysers (markers.ts tags them with their element). */
  private dryGeyserStandIns(): AbstractMesh[] {
    return this.simulation.levelRoot
      .getChildMeshes(false)
      .filter((mesh) => (mesh.metadata as { dryGeyser?: JetShape } | null)?.dryGeyser);
  }

  /** Takes the jets away and shows their stand-ins again (the view is rebuilt, or the device lost). */
  private hideJets(): void {
    this.jets?.dispose();
    this.jets = null;
    for (const mesh of this.jetStandIns) if (!mesh.isDisposed()) mesh.setEnabled(true);
    this.jetStandIns = [];
  }

  /** Draws every GPU pool from its own buffers (surface or particles), and the worker pools' as instances. */
  private showWater(): void {
    this.shownGeneration = this.simulation.waterGeneration;
    this.waterView?.dispose();
    this.hideJets();
    for (const { look } of this.workerLooks) look.dispose();
    this.workerLooks = this.simulation.fluidPools
      .filter((pool): pool is WorkerFluidPool => pool instanceof WorkerFluidPool)
      .map((pool) => ({ pool, look: new WaterInstances(this.scene, pool.particles, pool.spacing, pool.id) }));
    const sources: WaterViewSource[] = this.gpuPools().map((pool) => ({
      id: pool.id,
      positions: pool.positions,
      velocities: pool.velocities,
      count: pool.solver.count,
      spacing: pool.spacing,
      diffuse: pool.diffuseSource,
    }));
    const engine = this.scene.getEngine() as WebGPUEngine;
    if (engine.isWebGPU && sources.length > 0) {
      this.jetStandIns = this.dryGeyserStandIns();
      const shapes = this.jetStandIns.map((mesh) => (mesh.metadata as { dryGeyser: JetShape }).dryGeyser);
      if (shapes.length > 0) {
        this.jets = new JetStreams(engine._device, shapes, GRAVITY);
        this.jets.update(this.latest.tick * TICK_SECONDS);
        for (const mesh of this.jetStandIns) mesh.setEnabled(false);
        sources.push(...this.jets.sources);
      }
    }
    this.waterView = new WaterView(this.scene, sources, {
      mode: this.waterRender,
      surface: surfaceQuality(this.water.graphicsQuality ?? 'medium'),
    });
  }

  private gpuPools(): GpuFluidPool[] {
    return this.simulation.fluidPools.filter((pool): pool is GpuFluidPool => pool instanceof GpuFluidPool);
  }

  /** The GPU pools' drawing mode; changing it rebuilds their view. */
  get waterRender(): WaterRenderMode {
    return this.waterRenderMode;
  }

  /** Tests: the ball in flat unlit magenta until the level ends, whatever its material's look. */
  highlightBall(): void {
    this.ballLook.override = highlightMaterial(this.scene);
  }

  setWaterRender(mode: WaterRenderMode): void {
    if (mode === this.waterRender && this.waterView) return;
    this.waterRenderMode = mode;
    if (this.waterView) this.showWater();
  }

  /** What draws the GPU pools, and whether it binds exactly the solvers' own buffers (tests). */
  waterViewInfo(): WaterViewInfo | null {
    if (!this.waterView) return null;
    const own = new Set(this.gpuPools().flatMap((pool) => [pool.positions, pool.velocities]));
    for (const jet of this.jets?.sources ?? []) own.add(jet.positions).add(jet.velocities);
    const bound = this.waterView.boundBuffers();
    return {
      mode: this.waterView.mode,
      bindsSolverBuffers: bound.length > 0 && bound.length >= own.size && bound.every((b) => own.has(b)),
      jets: this.jets?.sources.length ?? 0,
      jetStandInsShown: this.dryGeyserStandIns().filter((mesh) => mesh.isEnabled()).length,
    };
  }

  /** After a device loss: every pool re-seeded at rest on the new device; the ball keeps its state. */
  async restoreWater(): Promise<void> {
    this.waterView?.dispose();
    this.hideJets();
    this.waterView = null;
    const mode = waterMode(this.scene.getEngine(), this.water.choice, this.water.diffuse ?? true);
    if (typeof mode === 'function') await this.simulation.rebuildWater(mode);
    if (this.disposed) return;
    this.latest = this.simulation.snapshot();
    if (!this.disposed) this.showWater();
  }

  /** Resolves once the pools run again after the last device loss (tests). */
  whenWaterRestored(): Promise<void> {
    return this.waterRestoring;
  }

  dispose(): void {
    this.disposed = true;
    this.restoreObserver?.remove();
    this.waterView?.dispose();
    this.jets?.dispose();
    for (const { look } of this.workerLooks) look.dispose();
    this.ghostLook?.dispose();
    this.simulation.dispose();
    this.ballLook.dispose();
    const engine = this.scene.getEngine();
    this.scene.dispose();
    releaseSceneGpuCaches(engine);
  }
}
