import { existsSync, readFileSync } from 'node:fs';
import type { Browser, CDPSession, Page } from 'playwright-core';
import { collectErrors, launchChromium } from '../../testing/chromium';
import { shippedLevelIds } from '../../testing/shippedLevels';
import type { EoeState } from '../../src/app/testApi';
import { parseReplay, ReplayPlayer } from '../../src/game/replay/replayFormat';
import { QUALITY_PRESETS } from '../../src/game/save/settingsPresets';
import { QUALITIES, type Quality } from '../../src/core/quality';
import type { InputFrame } from '../../src/core/input';
import { exitWithUsageError, parseCli } from '../cli';
import { describeMachine } from '../bench/machine';
import { serveBuild } from '../servedBuild';
import { gpuTallyScript, type GpuTally } from './gpuTally';
import { memoryVerdict, ParticleWatch, type LapStart, type LevelEnd } from './soakChecks';
import { PeriodStats, SoakTable } from './soakTable';

/**
 * `npm run soak -- --minutes N`: plays the shipped routes in a loop in headless Chromium (the
 * production build, `?test`: fixed steps, no wall clock) and watches the page for leaks: the JS heap,
 * the GPU buffers we allocate and Babylon's, the particles in every pool, the water's resets, and
 * the cost of a frame and of a tick. A row per sample period; exits 1 when memory grows more than
 * 10% after the first lap (soakChecks.ts), a pool loses particles or the page reports an error.
 * A tool, not a test: an hour of play is far beyond `npm test`.
 */
const USAGE =
  'usage: npm run soak -- [--minutes 60] [--every M] [--quality low|medium|high] ' +
  '[--water gpu|worker|cpu|analytic] [--ticks N] [--render-every K] [--diffuse] [level-id…]';
const WATERS = ['gpu', 'worker', 'cpu', 'analytic'] as const;
type Water = (typeof WATERS)[number];
const VIEWPORT = { width: 640, height: 400 };
/** One page.evaluate plays about this long (ms), so the clock is checked often. */
const CHUNK_MS = 5_000;

interface Options {
  minutes: number;
  everyMinutes: number;
  quality: Quality;
  water: Water;
  /** At most this many ticks of each level's replay (the replay's own length when Infinity). */
  ticks: number;
  renderEvery: number;
  diffuse: boolean;
  levels: string[];
}

function positive(name: string, text: string, integer = false): number {
  const value = Number(text);
  if (!Number.isFinite(value) || value <= 0 || (integer && !Number.isInteger(value)))
    exitWithUsageError(`--${name} ${text}: expected a positive ${integer ? 'integer' : 'number'}\n${USAGE}`);
  return value;
}

function oneOf<T extends string>(name: string, text: string, allowed: readonly T[]): T {
  if (!(allowed as readonly string[]).includes(text))
    exitWithUsageError(`--${name} ${text}: expected one of ${allowed.join(', ')}\n${USAGE}`);
  return text as T;
}

function readOptions(): Options {
  const cli = parseCli(USAGE, {
    allowPositionals: true,
    options: {
      minutes: { type: 'string', default: '60' },
      every: { type: 'string' },
      quality: { type: 'string', default: 'high' },
      water: { type: 'string', default: 'gpu' },
      ticks: { type: 'string' },
      'render-every': { type: 'string', default: '2' },
      diffuse: { type: 'boolean', default: false },
    },
  });
  const v = cli.values;
  const minutes = positive('minutes', v.minutes);
  const water = oneOf('water', v.water, WATERS);
  const shipped = shippedLevelIds();
  for (const id of cli.positionals)
    if (!shipped.includes(id))
      exitWithUsageError(`${id}: not a shipped level (${shipped.join(', ')})\n${USAGE}`);
  return {
    minutes,
    // Six rows whatever the length (ten minutes for an hour), unless asked.
    everyMinutes: v.every === undefined ? minutes / 6 : positive('every', v.every),
    quality: oneOf('quality', v.quality, QUALITIES),
    water,
    ticks: v.ticks === undefined ? defaultTicks(water) : positive('ticks', v.ticks, true),
    renderEvery: positive('render-every', v['render-every'], true),
    diffuse: v.diffuse,
    levels: cli.positionals.length > 0 ? cli.positionals : shipped,
  };
}

/**
 * Ticks per level when not asked. The analytic water plays every route whole (a lap of the four
 * levels is a few minutes here). SPH water on SwiftShader costs seconds a tick at high quality,
 * so a route would take hours: each level plays its first 10 s of game time (the ball reaches the
 * water on none of them, but the pools are built, relaxed, stepped and drawn; `--ticks` for more).
 */
function defaultTicks(water: Water): number {
  return water === 'analytic' ? Infinity : 1200;
}

/** The replay a level is played with: on SPH water the route recorded on SPH where there is one. */
function replayFile(level: string, water: Water): string {
  const sph = `replays/sph/${level}.json`;
  return water !== 'analytic' && existsSync(sph) ? sph : `replays/${level}.json`;
}

interface Route {
  level: string;
  file: string;
  frames: InputFrame[];
  /** The replay's whole length (ticks). */
  length: number;
}

function loadRoute(level: string, options: Options): Route {
  const file = replayFile(level, options.water);
  if (!existsSync(file)) exitWithUsageError(`${level}: no replay (${file})`);
  const replay = parseReplay(readFileSync(file, 'utf8'));
  const player = new ReplayPlayer(replay);
  const frames: InputFrame[] = [];
  while (!player.done && frames.length < options.ticks) frames.push(player.next());
  return { level, file, frames, length: replay.ticks };
}

/** What one chunk of play measured in the page. */
interface ChunkResult {
  stepMs: number[];
  renderMs: number[];
  state: EoeState;
}

/**
 * Plays frames one tick each (a frame every `renderEvery` ticks of the level), timing each call,
 * until they run out, the level ends, or about `budgetMs` has passed (at least one tick).
 */
function playChunk(
  page: Page,
  frames: InputFrame[],
  firstTick: number,
  renderEvery: number,
  budgetMs: number,
): Promise<ChunkResult> {
  return page.evaluate(
    async ({ frames, firstTick, renderEvery, budgetMs }) => {
      const eoe = window.eoe!;
      const chunkStarted = performance.now();
      const stepMs: number[] = [];
      const renderMs: number[] = [];
      let state = eoe.state();
      for (let i = 0; i < frames.length && performance.now() - chunkStarted < budgetMs; i++) {
        eoe.setInput(frames[i]);
        const started = performance.now();
        state = await eoe.step(1);
        stepMs.push(performance.now() - started);
        if ((firstTick + i + 1) % renderEvery === 0) {
          const drawStarted = performance.now();
          await eoe.render();
          renderMs.push(performance.now() - drawStarted);
        }
        if (state.status === 'complete' || state.status === 'gameOver') break;
      }
      return { stepMs, renderMs, state };
    },
    { frames, firstTick, renderEvery, budgetMs },
  );
}

/** Memory after a forced garbage collection (the tally drops collected buffers on the next task). */
async function readMemory(page: Page, cdp: CDPSession): Promise<{ heapBytes: number; gpu: GpuTally }> {
  await cdp.send('HeapProfiler.collectGarbage');
  await page.evaluate(() => new Promise((resolve) => setTimeout(resolve, 50)));
  const heap = await cdp.send('Runtime.getHeapUsage');
  const gpu = await page.evaluate(() => window.eoeGpuTally!());
  return { heapBytes: heap.usedSize, gpu };
}

async function openPage(
  browser: Browser,
  url: string,
  options: Options,
): Promise<{ page: Page; errors: string[] }> {
  const context = await browser.newContext({ viewport: VIEWPORT });
  const settings = { graphicsQuality: options.quality, ...QUALITY_PRESETS[options.quality] };
  await context.addInitScript(
    (data) => localStorage.setItem('eoe.settings', JSON.stringify({ version: 1, data })),
    settings,
  );
  await context.addInitScript({ content: gpuTallyScript() });
  const page = await context.newPage();
  const errors = await collectErrors(page);
  const query = `test&water=${options.water}${options.diffuse ? '&diffuse' : ''}`;
  await page.goto(`${url}?${query}`);
  await page.waitForFunction(
    () => document.body.dataset.state === 'title' && (window.eoeBoot?.framesRendered ?? 0) >= 1,
    undefined,
    { timeout: 180_000 },
  );
  return { page, errors };
}

interface LevelOutcome {
  lap: number;
  level: string;
  ticks: number;
  status: string;
}

async function soak(options: Options): Promise<boolean> {
  const routes = options.levels.map((level) => loadRoute(level, options));
  console.log('building…');
  const served = await serveBuild('soak');
  const browser = await launchChromium();
  try {
    const { page, errors } = await openPage(browser, served.url, options);
    const cdp = await page.context().newCDPSession(page);
    const boot = await page.evaluate(() => window.eoeBoot!);
    const preset = QUALITY_PRESETS[options.quality];
    console.log(`command: npm run soak -- ${process.argv.slice(2).join(' ')}`.trimEnd());
    console.log(
      `machine: ${describeMachine()} · Chromium ${browser.version()} · ${boot.engine} on ${boot.adapter}`,
    );
    console.log(
      `ran: quality ${options.quality} (water ${preset.waterQuality}, ${preset.waterRender}, shadows ${preset.shadows ? 'on' : 'off'}, ` +
        `trees ${preset.trees}, post-process ${preset.postProcess ? 'on' : 'off'}), water ${options.water}` +
        `${options.diffuse ? ' with spray/foam/bubbles' : ' (no spray/foam/bubbles)'}, ${VIEWPORT.width}×${VIEWPORT.height}, ` +
        `a frame every ${options.renderEvery} ticks, ${options.minutes} min, a row every ${options.everyMinutes.toFixed(2)} min`,
    );
    for (const r of routes)
      console.log(`  ${r.level}: ${r.file}, ${r.frames.length} of its ${r.length} ticks a lap`);

    const started = performance.now();
    const elapsedMinutes = () => (performance.now() - started) / 60_000;
    const table = new SoakTable();
    const period = new PeriodStats();
    const particles = new ParticleWatch();
    const lapStarts: LapStart[] = [];
    const levelEnds: LevelEnd[] = [];
    const outcomes: LevelOutcome[] = [];
    let nextRow = options.everyMinutes;
    let lap = 0;
    let timeUp = false;
    table.printHeader();
    while (!timeUp) {
      lap++;
      for (const [index, route] of routes.entries()) {
        let state = await page.evaluate((id) => window.eoe!.loadLevel(id), route.level);
        if (state.screen !== 'playing')
          throw new Error(`${route.level}: on screen "${state.screen}" after loading`);
        particles.observe({ lap, level: route.level, tick: state.tick, pools: state.water });
        if (index === 0) {
          const memory = await readMemory(page, cdp);
          lapStarts.push({
            lap,
            heapBytes: memory.heapBytes,
            ourGpuBytes: memory.gpu.ourBufferBytes,
            bindGroups: memory.gpu.bindGroups,
          });
        }
        let played = 0;
        let seenIncidents = { ...state.waterIncidents };
        while (played < route.frames.length && !timeUp) {
          // A frame's inputs are a few bytes: the rest of the route goes each time, the page stops on time.
          const result = await playChunk(
            page,
            route.frames.slice(played, played + 2400),
            played,
            options.renderEvery,
            CHUNK_MS,
          );
          state = result.state;
          played += result.stepMs.length;
          const incidents = state.waterIncidents;
          period.add(result.stepMs, result.renderMs, {
            resets: incidents.resets - seenIncidents.resets,
            nonFiniteValues: incidents.nonFiniteValues - seenIncidents.nonFiniteValues,
            failures: incidents.failures - seenIncidents.failures,
          });
          seenIncidents = { ...incidents };
          particles.observe({ lap, level: route.level, tick: state.tick, pools: state.water });
          timeUp = elapsedMinutes() >= options.minutes;
          if (elapsedMinutes() >= nextRow || timeUp) {
            const memory = await readMemory(page, cdp);
            table.printRow({ minutes: elapsedMinutes(), lap, level: route.level, state, memory, period });
            period.reset();
            // A period that overran (a slow chunk) is one row, not several.
            nextRow = (Math.floor(elapsedMinutes() / options.everyMinutes) + 1) * options.everyMinutes;
          }
          if (state.status === 'complete' || state.status === 'gameOver') break;
        }
        outcomes.push({ lap, level: route.level, ticks: played, status: state.status ?? 'none' });
        if (timeUp) break;
        const memory = await readMemory(page, cdp);
        levelEnds.push({ lap, level: route.level, ourGpuBytes: memory.gpu.ourBufferBytes });
      }
    }
    await cdp.detach();
    return report(options, routes, outcomes, memoryVerdict(lapStarts, levelEnds), particles.problems, errors);
  } finally {
    await browser.close();
    await served.close();
  }
}

/** The levels' outcomes and the verdict; true when nothing grew, no pool lost particles and the page raised no error. */
function report(
  options: Options,
  routes: Route[],
  outcomes: LevelOutcome[],
  memory: ReturnType<typeof memoryVerdict>,
  particleProblems: string[],
  errors: string[],
): boolean {
  console.log('');
  const laps = Math.max(0, ...outcomes.map((o) => o.lap));
  console.log(`${laps} lap(s) started, ${outcomes.length} level plays:`);
  for (const route of routes) {
    const plays = outcomes.filter((o) => o.level === route.level);
    const complete = plays.filter((o) => o.status === 'complete').length;
    const statuses = [...new Set(plays.map((o) => `${o.status} after ${o.ticks} ticks`))].join('; ');
    console.log(
      `  ${route.level}: ${plays.length} play(s), ${complete} reached the goal (${statuses || 'not played'})`,
    );
  }
  const problems = [...memory.problems, ...particleProblems, ...errors.map((e) => `page: ${e}`)];
  if (!memory.checked)
    console.log(
      'memory growth: not checked (it needs a second lap to start, or a level played in a later lap: run longer or with fewer --ticks)',
    );
  for (const p of problems) console.log(`FAIL ${p}`);
  if (problems.length === 0)
    console.log(
      `ok: ${memory.checked ? 'no growth past 10% after the first lap, ' : ''}no pool lost particles, no page errors`,
    );
  return problems.length === 0;
}

const options = readOptions();
soak(options).then(
  (ok) => process.exit(ok ? 0 : 1),
  (error: unknown) => {
    console.error(error);
    process.exit(1);
  },
);
