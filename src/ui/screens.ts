import { formatTime, h, menu, type MenuItem } from './dom';
import { Overlay } from './overlay';

/** Each function builds one screen's DOM; the states decide when to show it. */

export function titleScreen(
  actions: { play: () => void; levels: () => void; editor: () => void; settings: () => void },
  click?: () => void,
): HTMLElement {
  return Overlay.panel(
    'title-screen',
    'Edge of Equilibrium',
    [
      h('p', { class: 'tagline', text: 'Roll, balance, and change what you are made of.' }),
      menu(
        [
          { id: 'play', label: 'Play', action: actions.play },
          { id: 'levels', label: 'Level select', action: actions.levels },
          { id: 'editor', label: 'Level editor', action: actions.editor },
          { id: 'settings', label: 'Settings', action: actions.settings },
        ],
        click,
      ),
      h('p', { class: 'keys', text: 'Arrow keys or W/S to choose · Enter to confirm' }),
    ],
    'title',
  );
}

/** A level's sky at its hour, as the level select draws it (app/ turns render/sky/skyCard into CSS colours). */
export interface LevelCard {
  /** Zenith, horizon and haze, top to bottom. */
  bands: [string, string, string];
  body: { kind: 'sun' | 'moon'; x: number; y: number; color: string } | null;
  stars: { x: number; y: number }[];
}

export interface LevelListEntry {
  id: string;
  name: string;
  unlocked: boolean;
  bestSeconds?: number;
  medal?: string;
  broken?: boolean;
  /** The times for gold, silver and bronze (absent for a broken file). */
  medals?: { gold: number; silver: number; bronze: number };
  card?: LevelCard;
}

const percent = (v: number) => `${(v * 100).toFixed(1)}%`;

/** The level's sky as a small card: its colour bands, the sun or moon, a few stars at night. */
function skyCardElement(card: LevelCard): HTMLElement {
  const [top, middle, bottom] = card.bands;
  const element = h('span', {
    class: 'sky-card',
    attrs: { 'aria-hidden': 'true' },
    style: { background: `linear-gradient(to bottom, ${top} 0%, ${middle} 62%, ${bottom} 100%)` },
  });
  for (const star of card.stars)
    element.append(
      h('span', { class: 'sky-card-star', style: { left: percent(star.x), top: percent(star.y) } }),
    );
  if (card.body)
    element.append(
      h('span', {
        class: `sky-card-${card.body.kind}`,
        style: { left: percent(card.body.x), top: percent(card.body.y), background: card.body.color },
      }),
    );
  return element;
}

/** "best 0:31.20 · gold", or the times to beat while it is unfinished. */
function levelHint(level: LevelListEntry): string {
  if (level.broken) return 'broken level file';
  if (!level.unlocked) return 'finish the previous level';
  const targets = level.medals
    ? `gold ${formatTime(level.medals.gold)} · silver ${formatTime(level.medals.silver)} · bronze ${formatTime(level.medals.bronze)}`
    : '';
  if (level.bestSeconds === undefined) return targets ? `not finished yet · ${targets}` : 'not finished yet';
  const best = `best ${formatTime(level.bestSeconds)} · ${level.medal ?? 'no medal'}`;
  // The next medal up and the time it takes.
  const next =
    level.medals &&
    (['gold', 'silver', 'bronze'] as const).filter((m) => level.bestSeconds! > level.medals![m]).pop();
  return next && level.medals ? `${best} · ${next} at ${formatTime(level.medals[next])}` : best;
}

export function levelSelectScreen(
  levels: LevelListEntry[],
  actions: { start: (id: string) => void; back: () => void; startMine?: (key: string) => void },
  click?: () => void,
  /** The player's own levels (the editor's), listed under "My levels". */
  myLevels: LevelListEntry[] = [],
): HTMLElement {
  const items: MenuItem[] = levels.map((level, index) => {
    const icon = h('span', { class: 'level-icon' }, [
      level.card ? skyCardElement(level.card) : null,
      h('span', {
        class: `medal-badge medal-${level.medal ?? 'none'}`,
        attrs: { title: level.medal ?? 'no medal' },
      }),
    ]);
    return {
      id: `level-${level.id}`,
      label: `${index + 1}. ${level.name}${level.unlocked ? '' : ' 🔒'}`,
      hint: levelHint(level),
      disabled: !level.unlocked,
      action: () => actions.start(level.id),
      icon,
    };
  });
  for (const level of myLevels)
    items.push({
      id: `my-${level.id}`,
      label: level.name,
      hint: level.broken
        ? 'does not load'
        : level.bestSeconds !== undefined
          ? `best ${formatTime(level.bestSeconds)}${level.medal ? ` · ${level.medal}` : ''}`
          : 'not finished yet',
      action: () => actions.startMine?.(level.id),
    });
  items.push({ id: 'back', label: 'Back', action: actions.back });
  const list = menu(items, click);
  // One list, so ↑ ↓ run through both parts; the heading sits before the first of the player's own.
  const firstMine = myLevels.length > 0 ? list.children[levels.length] : null;
  if (firstMine)
    list.insertBefore(h('h2', { class: 'menu-heading', id: 'my-levels', text: 'My levels' }), firstMine);
  return Overlay.panel('level-select', 'Choose a level', [list]);
}

export function pauseScreen(
  actions: {
    resume: () => void;
    restart: () => void;
    settings: () => void;
    quit: () => void;
    quitLabel?: string;
  },
  click?: () => void,
): HTMLElement {
  return Overlay.panel('pause-menu', 'Paused', [
    menu(
      [
        { id: 'resume', label: 'Resume', action: actions.resume },
        { id: 'restart', label: 'Restart level', action: actions.restart },
        { id: 'settings', label: 'Settings', action: actions.settings },
        { id: 'quit', label: actions.quitLabel ?? 'Quit to level select', action: actions.quit },
      ],
      click,
    ),
  ]);
}

export function gameOverScreen(
  levelName: string,
  actions: { retry: () => void; quit: () => void; quitLabel?: string },
  click?: () => void,
): HTMLElement {
  return Overlay.panel('game-over', 'Game over', [
    h('p', { text: `No lives left on ${levelName}. The level starts again from the beginning.` }),
    menu(
      [
        { id: 'retry', label: 'Try again', action: actions.retry },
        { id: 'quit', label: actions.quitLabel ?? 'Level select', action: actions.quit },
      ],
      click,
    ),
  ]);
}

export interface CompletionSummary {
  levelName: string;
  seconds: number;
  bestSeconds: number;
  newBest: boolean;
  medal: string | undefined;
  /** Whether this was the last of the shipped levels (a level of the player's own is not). */
  finale?: boolean;
}

export function levelCompleteScreen(
  summary: CompletionSummary,
  actions: { next?: () => void; replay: () => void; quit: () => void; quitLabel?: string },
  click?: () => void,
): HTMLElement {
  const items: MenuItem[] = [];
  if (actions.next) items.push({ id: 'next', label: 'Next level', action: actions.next });
  items.push({ id: 'replay', label: 'Play again', action: actions.replay });
  items.push({ id: 'quit', label: actions.quitLabel ?? 'Level select', action: actions.quit });
  return Overlay.panel('level-complete', `${summary.levelName} complete`, [
    h('dl', { class: 'results' }, [
      h('dt', { text: 'Time' }),
      h('dd', { id: 'result-time', text: formatTime(summary.seconds) }),
      h('dt', { text: 'Best' }),
      h('dd', {
        id: 'result-best',
        text: formatTime(summary.bestSeconds) + (summary.newBest ? ' (new!)' : ''),
      }),
      h('dt', { text: 'Medal' }),
      h('dd', {
        id: 'result-medal',
        class: `medal medal-${summary.medal ?? 'none'}`,
        text: summary.medal ?? 'none',
      }),
    ]),
    actions.next || summary.finale === false
      ? null
      : h('p', { class: 'finale', text: 'That was the last level. Well rolled!' }),
    menu(items, click),
  ]);
}

/** Shown instead of a blank page when a level cannot be loaded: the text names the file, path and reason. */
export function errorScreen(title: string, detail: string, actions: { back: () => void }): HTMLElement {
  return Overlay.panel(
    'error-screen',
    title,
    [
      h('pre', { class: 'error-detail', id: 'error-detail', text: detail }),
      menu([{ id: 'back', label: 'Back', action: actions.back }]),
    ],
    'error',
  );
}
