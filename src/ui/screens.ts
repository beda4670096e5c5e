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

export interface LevelListEntry {
  id: string;
  name: string;
  unlocked: boolean;
  bestSeconds?: number;
  medal?: string;
  broken?: boolean;
}

export function levelSelectScreen(
  levels: LevelListEntry[],
  actions: { start: (id: string) => void; back: () => void; startMine?: (key: string) => void },
  click?: () => void,
  /** The player's own levels (the editor's), listed under "My levels". */
  myLevels: LevelListEntry[] = [],
): HTMLElement {
  const items: MenuItem[] = levels.map((level, index) => ({
    id: `level-${level.id}`,
    label: `${index + 1}. ${level.name}${level.unlocked ? '' : ' 🔒'}`,
    hint: level.broken
      ? 'broken level file'
      : level.bestSeconds !== undefined
        ? `best ${formatTime(level.bestSeconds)}${level.medal ? ` · ${level.medal}` : ''}`
        : level.unlocked
          ? 'not finished yet'
          : 'finish the previous level',
    disabled: !level.unlocked,
    action: () => actions.start(level.id),
  }));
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
