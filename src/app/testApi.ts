import { parseReplay, ReplayPlayer } from '../game/replay';
import { DriftMeter } from '../game/replay/replayFormat';
import type { BallSoundStats, SoundName } from '../audio/soundEffects';
import type { MusicState } from '../audio/music/musicDirector';
import type { MusicRenderOptions } from '../audio/music/offlineRender';
import type { GameApp } from './gameApp';
import type { StateName } from './states/gameState';
import { CpuFluidPool, type PoolInfo } from '../game/water/fluidPool';
import { GpuFluidPool } from '../game/water/gpuFluidPool';
import { kineticEnergy } from '../fluid/diagnostics';
import { addOccluder, ballOnScreen } from '../render/cameraTestHooks';
import { Vector3 } from '@babylonjs/core/Maths/math.vector';

/** What `window.eoe.camera()` returns: the follow camera after its last placement. */
export interface EoeCamera {
  position: number[];
  target: number[];
  /** Held at the fall edge (the ball left the course). */
  falling: boolean;
  /** Pulled in toward the ball by something in the way. */
  occluded: boolean;
  underwater: boolean;
  /** The full-screen veil: black while fading after a fall, blue under water. */
  veil: { color: string; opacity: number };
  /** The ball on screen, CSS pixels from the canvas's top left. */
  ballScreen: { x: number; y: number; radius: number };
}
import type { WaterRenderMode } from '../render/waterSurface/waterView';
import type { WaterViewInfo } from './levelSession';
import { readEnvironment, type EnvironmentReport } from '../render/sky/skyProbe';
import type { SkyShot, SkyView } from '../render/sky/skyShot';
import { NEUTRAL_INPUT, type InputFrame } from '../core/input';
import type { GameSettings } from '../game/save';
import type { EditorProbe } from '../editor/levelEditor';

/** What `window.eoe.state()` returns (docs/test-api.md). */
export interface EoeState {
  screen: StateName | undefined;
  level: string | null;
  status: string | null;
  tick: number;
  elapsedSeconds: number;
  lives: number;
  material: string | null;
  activeCheckpoint: string | null;
  viewHeading: number;
  ball: { position: number[]; velocity: number[]; radius: number; opacity: number } | null;
  /** One entry per pool: which solver runs it (gpu, cpu or the analytic fallback), particles, fluid time. */
  water: PoolInfo[];
  /** Wall milliseconds the pools took in the last tick (on the GPU: recording and submitting only). */
  fluidMsPerTick: number;
  /** Where the best run's ghost was drawn in the last frame, or null (none kept, hidden, or not started). */
  ghost: number[] | null;
  error?: string;
}

export interface StepOptions {
  /** Ask for a frame after the steps (drawn by the next loop iteration, camera snapped onto the ball). */
  render?: boolean;
  /** Take each tick's input from the real keyboard and gamepad instead of `setInput`. */
  keyboard?: boolean;
}

export interface EoeTestApi {
  levels(): { id: string; name: string; fileName: string; error?: string }[];
  loadLevel(id: string): Promise<EoeState>;
  loadLevelText(text: string, fileName: string): Promise<EoeState>;
  state(): EoeState;
  setInput(input: Partial<InputFrame>): void;
  /** Runs n ticks; each waits for the fluid's read-backs first, so results do not depend on the GPU's speed. */
  step(n: number, options?: StepOptions): Promise<EoeState>;
  /**
   * Plays a replay's inputs; `drift` is how far the ball strayed from the recorded states (m),
   * and the first tick it passed `driftTolerance` (default 0.05 m), or null.
   */
  playReplay(
    data: unknown,
    options?: { renderEvery?: number; stopAtGoal?: boolean; maxTicks?: number; driftTolerance?: number },
  ): Promise<EoeState & { ticksPlayed: number; drift: { maxError: number; firstTickOver: number | null } }>;
  /** Draws a frame with the camera on the ball; resolves once it is on screen. */
  render(): Promise<void>;
  /** What this tab holds of the save now (its own changes and what it merged from other tabs). */
  progress(): { unlocked: string[]; bestTimes: Record<string, number>; settings: GameSettings };
  sounds(): SoundName[];
  /** What reached the ball's sounds since the page opened: impacts, splashes, the loudest rolling. */
  ballSounds(): BallSoundStats;
  /** The soundtrack's state: started (after a gesture, with `?music`), volume, mood hour. */
  music(): MusicState;
  /** Sets the music volume as the settings screen does (0..1, applied live; not saved). */
  setMusicVolume(volume: number): void;
  /** Renders seconds of the soundtrack in an OfflineAudioContext; samples as base64 float32 (mono). */
  renderMusic(options: MusicRenderOptions): Promise<{ sampleRate: number; base64: string; renderMs: number }>;
  /**
   * Destroys the WebGPU device as a driver reset would, waits for Babylon to restore it and for
   * the pools to be rebuilt on the new device; resolves with the state then.
   */
  loseGpuDevice(): Promise<EoeState>;
  /** The follow camera after its last placement (null with no level). */
  camera(): EoeCamera | null;
  /**
   * Camera test set-up: `occluder` puts an opaque box of that size (m) halfway between the ball and
   * where the camera would be with nothing in the way; `highlightBall` draws the ball in unlit
   * magenta; `avoidOcclusion: false` switches the camera's occlusion test off. Snaps the camera.
   */
  cameraSetup(options: {
    occluder?: number;
    highlightBall?: boolean;
    avoidOcclusion?: boolean;
  }): EoeCamera | null;
  /**
   * Draws the GPU pools as a surface or as particles from now on; returns what draws them and
   * whether it binds exactly the solvers' own buffers (null without a level or GPU pools).
   */
  setWaterRender(mode: WaterRenderMode): WaterViewInfo | null;
  /** Moves the ball and sets its velocity (a body set down by hand); the state after. */
  placeBall(position: number[], velocity?: number[]): EoeState;
  /**
   * Each pool's kinetic energy per kilogram of water, ½·mean(|v|²) (J/kg), read back from its
   * solver; null for a pool whose particles stay in a worker.
   */
  waterEnergy(): Promise<(number | null)[]>;
  /** The environment light: the sky's cube map read back (mean colour per face) and the materials reflecting it; null without one. */
  environment(): Promise<EnvironmentReport | null>;
  /**
   * The sky alone (no course) at each hour, in scenes of their own: per hour one RGBA image (base64)
   * per view (azimuth from +x toward +z, elevation, degrees) of `width` × `height`, with the sun's
   * and moon's elevations and the stars drawn.
   */
  skyShots(hours: number[], views: SkyView[], width: number, height: number): Promise<SkyShot[]>;
  /** The level editor's state: its draft, selection, first problem, grid, camera, status line. */
  editor(): EditorProbe;
  /** Where a world point is drawn in the open editor, CSS pixels from the page's top left (null when closed). */
  editorScreenPoint(point: number[]): { x: number; y: number } | null;
}

declare global {
  interface Window {
    eoe?: EoeTestApi;
  }
}

/** Installs `window.eoe` (only with `?test` in the URL). */
export function installTestApi(app: GameApp): EoeTestApi {
  const ctx = app.ctx;
  let held: InputFrame = { ...NEUTRAL_INPUT };

  const state = (): EoeState => {
    const screen = ctx.states.current?.name;
    const session = ctx.session;
    if (!session) {
      const error = document.getElementById('error-detail')?.textContent ?? undefined;
      return {
        screen,
        level: null,
        status: null,
        tick: 0,
        elapsedSeconds: 0,
        lives: 0,
        material: null,
        activeCheckpoint: null,
        viewHeading: 0,
        ball: null,
        water: [],
        fluidMsPerTick: 0,
        ghost: null,
        error,
      };
    }
    const snap = session.snapshot();
    return {
      screen,
      level: session.level.id,
      status: snap.status,
      tick: snap.tick,
      elapsedSeconds: snap.elapsedSeconds,
      lives: snap.lives,
      material: snap.ball.material,
      activeCheckpoint: snap.activeCheckpoint,
      viewHeading: snap.viewHeading,
      ball: {
        position: [...snap.ball.position],
        velocity: [...snap.ball.velocity],
        radius: snap.ball.radius,
        opacity: snap.ball.opacity,
      },
      water: snap.water.map((w) => ({ ...w })),
      fluidMsPerTick: session.simulation.fluidMsPerTick,
      ghost: session.ghostAt && [...session.ghostAt],
    };
  };

  const render = (): Promise<void> => {
    ctx.session?.snapCamera();
    return app.nextDraw();
  };

  /**
   * Runs `n` ticks with `next()` as the input, then lets the current screen react. Before each
   * tick the pools' read-backs are awaited: the coupling's fixed lag then holds exactly.
   */
  const runTicks = async (n: number, next: () => InputFrame, afterTick?: (position: number[]) => void) => {
    const session = ctx.session;
    if (!session) throw new Error('eoe.step: no level loaded');
    const fluid = session.snapshot().water.some((w) => w.solver !== 'analytic');
    for (let i = 0; i < n; i++) {
      if (fluid) await session.simulation.awaitWaterForces();
      session.tick(next());
      afterTick?.(session.simulation.ballState().position);
    }
    ctx.states.current?.afterTicks?.(ctx);
  };

  const cameraState = (): EoeCamera | null => {
    const session = ctx.session;
    if (!session) return null;
    const ball = session.snapshot().ball;
    const centre = new Vector3(...ball.position);
    return { ...session.camera.probe(), ballScreen: ballOnScreen(session.scene, centre, ball.radius) };
  };

  const api: EoeTestApi = {
    levels: () =>
      ctx.levels.entries.map((e) => ({
        id: e.id,
        name: e.name,
        fileName: e.fileName,
        error: e.error?.message,
      })),
    async loadLevel(id) {
      await app.startLevel(id);
      return state();
    },
    async loadLevelText(text, fileName) {
      await app.startLevelText(text, fileName);
      return state();
    },
    state,
    setInput(input) {
      held = { ...held, ...input };
    },
    async step(n, options = {}) {
      const count = Math.max(0, Math.floor(n));
      if (options.keyboard) await runTicks(count, () => ctx.input.nextTick());
      else
        await runTicks(count, () => {
          const frame = { ...held };
          // Turns and restarts are presses: they apply to one tick only.
          held = { ...held, rotateView: 0, restart: false };
          return frame;
        });
      if (options.render) void render();
      return state();
    },
    async playReplay(data, options = {}) {
      const replay = parseReplay(data);
      await app.startLevel(replay.levelId);
      const player = new ReplayPlayer(replay);
      const drift = new DriftMeter(replay, options.driftTolerance ?? 0.05);
      const chunk = 240;
      let played = 0;
      let chunks = 0;
      const limit = Math.min(replay.ticks, options.maxTicks ?? Infinity);
      while (!player.done && played < limit) {
        const count = Math.min(chunk, limit - played);
        await runTicks(
          count,
          () => player.next(),
          (p) => drift.observe(p),
        );
        played += count;
        chunks++;
        if (options.stopAtGoal !== false && ctx.session?.snapshot().status === 'complete') break;
        // Let the page breathe between chunks (input events, the render loop).
        if (options.renderEvery && chunks % options.renderEvery === 0) await render();
        else await new Promise((resolve) => setTimeout(resolve, 0));
      }
      return {
        ...state(),
        ticksPlayed: played,
        drift: { maxError: drift.maxError, firstTickOver: drift.firstTickOver },
      };
    },
    render,
    progress: () => {
      const data = ctx.progress.data;
      return structuredClone({
        unlocked: data.progress.unlocked,
        bestTimes: data.bestTimes,
        settings: data.settings,
      });
    },
    sounds: () => [...ctx.sounds.played],
    camera: cameraState,
    cameraSetup(options) {
      const session = ctx.session;
      if (!session) return null;
      if (options.avoidOcclusion !== undefined) session.camera.avoidOcclusion = options.avoidOcclusion;
      if (options.highlightBall) session.highlightBall();
      session.snapCamera();
      if (options.occluder) {
        const camera = session.camera;
        addOccluder(session.scene, camera.lookPoint(), camera.unobstructedPosition(), options.occluder);
        session.snapCamera();
      }
      return cameraState();
    },
    environment: async () => (ctx.session ? readEnvironment(ctx.session.scene) : null),
    skyShots: async (hours, views, width, height) =>
      (await import('../render/sky/skyShot')).renderSkyShots(ctx.engine, hours, views, width, height),
    placeBall: (position, velocity = [0, 0, 0]) => {
      const session = ctx.session;
      if (!session) throw new Error('eoe.placeBall: no level loaded');
      const v3 = (v: number[]): [number, number, number] => [v[0], v[1], v[2]];
      session.simulation.placeBall(v3(position), v3(velocity));
      return state();
    },
    waterEnergy: async () => {
      const session = ctx.session;
      if (!session) throw new Error('eoe.waterEnergy: no level loaded');
      return Promise.all(
        session.simulation.fluidPools.map(async (pool) => {
          const fluid =
            pool instanceof GpuFluidPool
              ? await pool.solver.readState()
              : pool instanceof CpuFluidPool
                ? pool.solver
                : null;
          // Every particle has the same mass: a unit mass over the count is the energy per kg.
          return fluid ? kineticEnergy(fluid, 1) / Math.max(1, fluid.count) : null;
        }),
      );
    },
    ballSounds: () => ({ ...ctx.sounds.ballStats }),
    music: () => ctx.music.state(),
    setMusicVolume: (volume) => ctx.music.setVolume(volume),
    renderMusic: async (options) => (await import('../audio/music/offlineRender')).renderMusicBase64(options),
    async loseGpuDevice() {
      const engine = ctx.engine;
      if (!engine.isWebGPU) throw new Error('eoe.loseGpuDevice: the engine is not WebGPU');
      const restored = new Promise<void>((resolve) =>
        engine.onContextRestoredObservable.addOnce(() => resolve()),
      );
      (engine as unknown as { _device: GPUDevice })._device.destroy();
      await restored;
      await ctx.session?.whenWaterRestored();
      return state();
    },
    setWaterRender(mode) {
      ctx.session?.setWaterRender(mode);
      return ctx.session?.waterViewInfo() ?? null;
    },
    editor: () => app.editor.probe(),
    editorScreenPoint: (point) => app.editor.screenPoint([point[0], point[1], point[2]]),
  };
  window.eoe = api;
  return api;
}
