import type { AbstractEngine } from '@babylonjs/core/Engines/abstractEngine';
import { loadHavokBrowser } from '../physics/havokBrowser';
import { SoundEffects } from '../audio/soundEffects';
import { MusicDirector } from '../audio/music/musicDirector';
import { PlayerInput } from '../input/playerInput';
import { createTitleBackdrop } from '../render/titleBackdrop';
import { Hud } from '../ui/hud';
import { DebugOverlay } from '../ui/debugOverlay';
import { Overlay } from '../ui/overlay';
import { showNotice } from '../ui/notice';
import { LevelCatalog, parseEntry, type LevelEntry } from './levelCatalog';
import { LevelSession } from './levelSession';
import { chooseWater, wantsDiffuse, waterQualityFor } from './waterSetup';
import { ProgressStore } from './progressStore';
import { FrameClock } from './frameClock';
import { applySettings } from './settingsWiring';
import { lookOptions } from '../game/save/settingsPresets';
import { StateSwitcher } from './states/gameState';
import { ErrorState, LevelSelectState, LoadingState, TitleState } from './states/menuStates';
import { PausedState, PlayingState } from './states/playStates';
import { EditorState } from './states/editorState';
import { LevelEditor } from '../editor/levelEditor';
import { CustomLevelStore } from '../editor/model/levelStore';
import { importLevelText } from '../editor/model/levelFile';
import { decodeShareFragment, isShareFragment } from '../editor/model/shareLink';
import type { LevelData } from '../game/levels';
import type { GameContext, PlayOrigin } from './gameContext';

/** A level of the player's own as the loader takes it. */
function customEntry(level: LevelData): LevelEntry {
  return { id: level.id, fileName: `my-levels/${level.id}.json`, name: level.name, level };
}

/** In test mode the page draws at most this often on its own (tests ask for frames when they need them). */
const TEST_MODE_FRAME_MS = 1000;

/**
 * The composition root (SpacePirates' Game.ts): builds the managers once,
 * runs one state at a time, and owns the render loop. The loop gives each
 * frame to the current state; the state decides whether ticks run.
 */
export class GameApp {
  readonly ctx: GameContext;
  private readonly clock = new FrameClock(performance.now());
  private lastDrawMs = 0;
  private drawRequested = true;
  private loadToken = 0;
  private readonly drawWaiters: (() => void)[] = [];
  framesRendered = 0;

  private readonly debug: DebugOverlay;
  /** Made on the first visit, then kept: the editor's level and history outlast its screen. */
  private levelEditor: LevelEditor | undefined;

  constructor(
    engine: AbstractEngine,
    canvas: HTMLCanvasElement,
    testMode: boolean,
    private readonly deviceLabel = '',
  ) {
    const overlay = new Overlay();
    this.debug = new DebugOverlay(overlay.root);
    window.addEventListener('keydown', (event) => {
      if (event.code !== 'F3') return;
      event.preventDefault();
      this.debug.toggle();
    });
    const levels = new LevelCatalog();
    const sounds = new SoundEffects();
    const progress = new ProgressStore(levels.entries[0]?.id ?? 'level-1');
    sounds.volume = progress.settings.sfxVolume;
    // Under ?test the music stays off (it would take CPU from the tests) unless ?music asks for it.
    const music = new MusicDirector({
      volume: progress.settings.musicVolume,
      enabled: !testMode || new URLSearchParams(window.location.search).has('music'),
      audioContext: () => sounds.unlockedContext(),
    });
    const states = new StateSwitcher(() => this.ctx);
    this.ctx = {
      engine,
      canvas,
      overlay,
      hud: new Hud(overlay.root),
      input: new PlayerInput(engine),
      sounds,
      music,
      progress,
      levels,
      states,
      testMode,
      water: chooseWater(engine, window.location.search),
      // Under ?test at low quality: every test page builds it, and SwiftShader draws it slowly.
      backdrop: createTitleBackdrop(engine, {
        quality: testMode ? 'low' : progress.settings.graphicsQuality,
        reducedMotion: progress.settings.reducedMotion,
      }),
      session: undefined,
      play: this.shippedOrigin(levels.entries[0]?.id ?? 'level-1'),
      customLevels: new CustomLevelStore(),
      startLevel: (id) => this.startLevel(id),
      startCustomLevel: (level, origin) => this.startEntry(customEntry(level), origin),
      openEditor: () => states.switchTo(new EditorState(this.editor)),
      requestDraw: () => this.requestDraw(),
      showMenu: (name) => states.switchTo(name === 'title' ? new TitleState() : new LevelSelectState()),
      endSession: () => this.endSession(),
    };
    applySettings(this.ctx);
    this.watchSaves();
    document.addEventListener('visibilitychange', () => this.onVisibilityChange());
    states.switchTo(new TitleState());
    // A shared link (#level=…) opens its level in the editor.
    if (isShareFragment(window.location.hash)) void this.openSharedLevel(window.location.hash);
  }

  /** The level editor (made on first use). */
  get editor(): LevelEditor {
    return (this.levelEditor ??= new LevelEditor());
  }

  private async openSharedLevel(hash: string): Promise<void> {
    let message: string;
    try {
      const text = await decodeShareFragment(hash);
      const outcome = importLevelText(text, new TextEncoder().encode(text).byteLength, 'shared link');
      if (outcome.ok) {
        this.editor.load(outcome.draft, 'Opened a shared level: Save keeps it in this browser');
        this.ctx.openEditor();
        return;
      }
      message = outcome.message;
    } catch (error) {
      message = (error as Error).message;
    }
    this.ctx.states.switchTo(new ErrorState('The shared level cannot be opened', message));
  }

  /** A level from levels/: its best time under its id, the next level after it. */
  private shippedOrigin(id: string): PlayOrigin {
    return {
      progressId: id,
      nextLevelId: this.ctx?.levels.next(id)?.id,
      restart: () => void this.startLevel(id),
      quit: () => this.ctx.showMenu('levelSelect'),
    };
  }

  /**
   * A tab sent to the background pauses a level being played (the player comes back to the pause
   * menu, not to a ball that rolled on), and the time it spent hidden never reaches the loop.
   */
  private onVisibilityChange(): void {
    if (document.visibilityState === 'hidden') {
      if (this.ctx.states.current?.name === 'playing') this.ctx.states.switchTo(new PausedState());
    } else this.clock.resume(performance.now());
  }

  /**
   * Another tab's saves are taken in as they happen (settings applied, the level list redrawn); a
   * save that fails is told once, in a notice, and the game goes on from memory.
   */
  private watchSaves(): void {
    const { progress, overlay, states } = this.ctx;
    progress.listenToOtherTabs(window);
    progress.onExternalChange((part) => {
      if (part === 'settings') applySettings(this.ctx);
      else if (states.current?.name === 'levelSelect') states.switchTo(new LevelSelectState());
    });
    progress.onSaveFailure((failure) =>
      showNotice(
        overlay.root,
        'save-notice',
        'Progress cannot be saved',
        `${failure.reason}. The game goes on, and this tab keeps your times and settings until it closes.`,
      ),
    );
  }

  /** Loads a level by id (from levels/) and starts playing it. */
  startLevel(id: string): Promise<void> {
    const entry = this.ctx.levels.find(id);
    if (!entry) {
      this.ctx.states.switchTo(new ErrorState('Unknown level', `No level with id "${id}" in levels/.`));
      return Promise.resolve();
    }
    return this.startEntry(entry, this.shippedOrigin(id));
  }

  /** Loads level text as if it were a file in levels/ (the test API uses this for broken levels). */
  startLevelText(text: string, fileName: string): Promise<void> {
    const entry = parseEntry(text, fileName);
    return this.startEntry(entry, this.shippedOrigin(entry.id));
  }

  private async startEntry(entry: LevelEntry, origin: PlayOrigin): Promise<void> {
    const token = ++this.loadToken;
    if (!entry.level) {
      const error = entry.error;
      const detail = error
        ? `file: ${error.file}\npath: ${error.path}\nreason: ${error.reason}`
        : `${entry.fileName}: unknown problem`;
      this.ctx.states.switchTo(
        new ErrorState(`Level "${entry.fileName}" cannot be loaded`, detail, () => origin.quit()),
      );
      return;
    }
    this.ctx.states.switchTo(new LoadingState(entry.name));
    this.endSession();
    try {
      const havok = await loadHavokBrowser();
      const settings = this.ctx.progress.settings;
      const look = lookOptions(settings);
      const session = await LevelSession.create(
        this.ctx.engine,
        havok,
        entry.level,
        settings,
        {
          choice: this.ctx.water,
          diffuse: wantsDiffuse(this.ctx.testMode, window.location.search),
          quality: waterQualityFor(this.ctx.testMode, window.location.search, look.waterQuality),
          render: look.waterRender,
          graphicsQuality: look.graphicsQuality,
        },
        {
          track: origin.progressId === null ? undefined : this.ctx.progress.ghost(origin.progressId),
          show: settings.showGhost,
        },
        {
          shadows: look.shadows,
          postProcess: look.postProcess,
          reducedMotion: look.reducedMotion,
          quality: look.graphicsQuality,
        },
      );
      if (token !== this.loadToken) {
        session.dispose(); // a newer load started meanwhile
        return;
      }
      this.ctx.session = session;
      this.ctx.play = origin;
      applySettings(this.ctx);
      this.ctx.music.setMood(entry.level.timeOfDay);
      this.ctx.hud.clearMessage();
      this.ctx.hud.flash(entry.name, 0, 2); // game time 0: the level's first two seconds
      this.ctx.states.switchTo(new PlayingState());
    } catch (error) {
      console.error(error);
      this.ctx.states.switchTo(
        new ErrorState(
          `Level "${entry.fileName}" failed to start`,
          (error as Error)?.stack ?? String(error),
          () => origin.quit(),
        ),
      );
    }
  }

  private endSession(): void {
    this.ctx.session?.dispose();
    this.ctx.session = undefined;
  }

  /** Asks for the next loop iteration to draw even in test mode. */
  requestDraw(): void {
    this.drawRequested = true;
  }

  /** One iteration of the engine's render loop. */
  frame(): void {
    const now = performance.now();
    const dt = this.clock.next(now);
    const state = this.ctx.states.current;
    if (!state) return;
    state.frame(this.ctx, dt);
    const current = this.ctx.states.current ?? state;
    // Under SwiftShader a frame costs 150–300 ms of CPU: in test mode, draw only when asked (or rarely).
    const draw = !this.ctx.testMode || this.drawRequested || now - this.lastDrawMs > TEST_MODE_FRAME_MS;
    if (!draw) return;
    this.drawRequested = false;
    this.lastDrawMs = now;
    current.render(this.ctx, this.ctx.testMode ? 0 : dt);
    this.framesRendered++;
    const session = this.ctx.session;
    if (this.debug.visible && session)
      this.debug.update({
        fps: this.ctx.engine.getFps(),
        device: this.deviceLabel,
        fluidMsPerTick: session.simulation.fluidMsPerTick,
        pools: session.snapshot().water,
      });
    // Resolve after the engine ends this frame (the loop presents right after this callback).
    for (const resolve of this.drawWaiters.splice(0)) setTimeout(resolve, 0);
  }

  /**
   * Resolves once the render loop has drawn a frame. Drawing must happen
   * inside the loop: under WebGPU, a scene rendered outside the engine's
   * frame submits to a swap-chain texture that is already gone.
   */
  nextDraw(): Promise<void> {
    this.drawRequested = true;
    return new Promise((resolve) => this.drawWaiters.push(resolve));
  }
}
