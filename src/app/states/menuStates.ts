import { medalFor } from '../../game/rules';
import { h } from '../../ui/dom';
import { Overlay } from '../../ui/overlay';
import {
  errorScreen,
  levelSelectScreen,
  titleScreen,
  type LevelCard,
  type LevelListEntry,
} from '../../ui/screens';
import { skyCard } from '../../render/sky/skyCard';
import type { Rgb } from '../../render/sky/preetham';
import type { GameContext, PlayOrigin } from '../gameContext';
import { checkDraft } from '../../editor/model/validation';
import { customProgressId, type SavedLevel } from '../../editor/model/levelStore';
import { showSettings } from '../settingsWiring';
import type { GameState, StateName } from './gameState';

/** Screens shown over the backdrop scene, with no level loaded. */
abstract class MenuState implements GameState {
  abstract readonly name: StateName;
  abstract enter(ctx: GameContext): void;

  exit(ctx: GameContext): void {
    ctx.overlay.clear();
  }

  frame(ctx: GameContext, _dt: number): void {
    // Esc (or the pad's back button) in a menu goes one screen back.
    const input = ctx.input.pollFrame();
    if (input.pause || input.back) this.back(ctx);
    else ctx.overlay.padInput(input.menuMove, input.confirm);
  }

  protected back(_ctx: GameContext): void {}

  render(ctx: GameContext, _dt: number): void {
    ctx.backdrop.render();
  }
}

export class TitleState extends MenuState {
  readonly name = 'title';
  private inSettings = false;

  enter(ctx: GameContext): void {
    ctx.endSession();
    ctx.hud.setVisible(false);
    this.showTitle(ctx);
  }

  protected override back(ctx: GameContext): void {
    if (this.inSettings) this.showTitle(ctx);
  }

  private showTitle(ctx: GameContext): void {
    this.inSettings = false;
    const click = () => ctx.sounds.play('menu');
    const screen = titleScreen(
      {
        // Play continues with the furthest level unlocked.
        play: () => void ctx.startLevel(furthestUnlocked(ctx)),
        levels: () => ctx.showMenu('levelSelect'),
        editor: () => ctx.openEditor(),
        settings: () => {
          this.inSettings = true;
          showSettings(ctx, () => this.showTitle(ctx));
        },
      },
      click,
    );
    if (ctx.progress.problems.length > 0) {
      const text = ctx.progress.problems.map((p) => `${p.key}: ${p.reason}`).join('\n');
      screen.querySelector('.panel')?.append(
        h('p', {
          class: 'save-warning',
          id: 'save-warning',
          text: `Saved data was unreadable and has been reset:\n${text}`,
        }),
      );
    }
    ctx.overlay.show(screen);
  }
}

/** Whether the level select opens a level: the first always, the others once the one before is finished, or all with the setting. */
function isOpen(ctx: GameContext, id: string, index: number): boolean {
  return index === 0 || ctx.progress.settings.unlockAllLevels || ctx.progress.isUnlocked(id);
}

function css([r, g, b]: Rgb): string {
  const byte = (v: number) => Math.round(255 * Math.min(1, Math.max(0, v)));
  return `rgb(${byte(r)}, ${byte(g)}, ${byte(b)})`;
}

/** The level's sky at its hour as the level select's card. */
function levelCard(hour: number): LevelCard {
  const card = skyCard(hour);
  return {
    bands: [css(card.bands[0]), css(card.bands[1]), css(card.bands[2])],
    body: card.body && { ...card.body, color: css(card.body.color) },
    stars: card.stars,
  };
}

function furthestUnlocked(ctx: GameContext): string {
  const playable = ctx.levels.entries.filter((e, i) => isOpen(ctx, e.id, i));
  const unfinished = playable.find((e) => ctx.progress.bestTime(e.id) === undefined);
  return (unfinished ?? playable[playable.length - 1] ?? ctx.levels.entries[0]).id;
}

export class LevelSelectState extends MenuState {
  readonly name = 'levelSelect';

  enter(ctx: GameContext): void {
    ctx.endSession();
    ctx.hud.setVisible(false);
    const entries: LevelListEntry[] = ctx.levels.entries.map((entry, index) => {
      const best = ctx.progress.bestTime(entry.id);
      const medals = entry.level?.medals;
      const medal = best !== undefined && medals ? (medalFor(best, medals) ?? undefined) : undefined;
      return {
        id: entry.id,
        name: entry.name,
        // A broken file is listed open so its error can be read.
        unlocked: isOpen(ctx, entry.id, index) || entry.error !== undefined,
        bestSeconds: best,
        medal,
        broken: entry.error !== undefined,
        medals,
        card: entry.level ? levelCard(entry.level.timeOfDay) : undefined,
      };
    });
    const show = (mine: MyLevel[]) =>
      ctx.overlay.show(
        levelSelectScreen(
          entries,
          {
            start: (id) => void ctx.startLevel(id),
            back: () => this.back(ctx),
            startMine: (key) => playMine(ctx, mine, key),
          },
          () => ctx.sounds.play('menu'),
          mine.map((m) => m.entry),
        ),
      );
    show([]);
    // The player's own levels come from IndexedDB: listed once they have been read.
    void myLevels(ctx).then((mine) => {
      if (ctx.states.current === this && mine.length > 0) show(mine);
    });
  }

  protected override back(ctx: GameContext): void {
    ctx.showMenu('title');
  }
}

interface MyLevel {
  entry: LevelListEntry;
  check: ReturnType<typeof checkDraft>;
  fileName: string;
}

/** The saved levels, each checked by parseLevel, with its own best time (`custom:<id>`). */
async function myLevels(ctx: GameContext): Promise<MyLevel[]> {
  let saved: SavedLevel[];
  try {
    saved = await ctx.customLevels.list();
  } catch (error) {
    console.warn(`My levels cannot be read: ${(error as Error).message}`);
    return [];
  }
  return saved.map((record) => {
    const fileName = `my-levels/${record.key}.json`;
    const check = checkDraft(record.draft, fileName);
    const best = check.ok ? ctx.progress.bestTime(customProgressId(check.level.id)) : undefined;
    const medal =
      best !== undefined && check.ok ? (medalFor(best, check.level.medals) ?? undefined) : undefined;
    return {
      entry: {
        id: record.key,
        name: record.name,
        unlocked: true,
        bestSeconds: best,
        medal,
        broken: !check.ok,
      },
      check,
      fileName,
    };
  });
}

function playMine(ctx: GameContext, mine: MyLevel[], key: string): void {
  const chosen = mine.find((m) => m.entry.id === key);
  if (!chosen) return;
  const check = chosen.check;
  if (!check.ok) {
    const { path, reason } = check.problem;
    ctx.states.switchTo(
      new ErrorState(
        `Level "${chosen.fileName}" cannot be loaded`,
        `file: ${chosen.fileName}\npath: ${path}\nreason: ${reason}`,
      ),
    );
    return;
  }
  const origin: PlayOrigin = {
    progressId: customProgressId(check.level.id),
    restart: () => void ctx.startCustomLevel(check.level, origin),
    quit: () => ctx.showMenu('levelSelect'),
  };
  void ctx.startCustomLevel(check.level, origin);
}

export class LoadingState extends MenuState {
  readonly name = 'loading';

  constructor(private readonly levelName: string) {
    super();
  }

  enter(ctx: GameContext): void {
    ctx.hud.setVisible(false);
    ctx.overlay.show(Overlay.panel('loading', `Loading ${this.levelName}…`, []));
  }

  override frame(): void {}
}

/** A level that could not load: the file, the JSON path and the reason, never a blank page. */
export class ErrorState extends MenuState {
  readonly name = 'error';

  constructor(
    private readonly title: string,
    private readonly detail: string,
    /** Where Back goes (default: the level list). */
    private readonly backTo?: () => void,
  ) {
    super();
  }

  enter(ctx: GameContext): void {
    ctx.endSession();
    ctx.hud.setVisible(false);
    ctx.overlay.show(errorScreen(this.title, this.detail, { back: () => this.back(ctx) }));
  }

  protected override back(ctx: GameContext): void {
    if (this.backTo) this.backTo();
    else ctx.showMenu('levelSelect');
  }
}
