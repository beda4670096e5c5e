/**
 * npm run bench -- --game [--frames N] [--levels level-3,level-4] [--qualities low,medium,high]
 * Plays each level that has water in headless Chromium (the production build, WebGPU on the
 * browser's adapter: SwiftShader here) at each water quality, and prints per frame the ms of one
 * tick (Havok, rules and the pools; each tick first waits for the pools' GPU read-backs, as in
 * test mode, so it holds the GPU's time too), of which the pools' own recording and submitting,
 * and of drawing; with particles, sub-steps and fluid seconds simulated per wall second.
 */
import { readFileSync, readdirSync } from 'node:fs';
import { chromium } from 'playwright-core';
import { build, preview } from 'vite';
import { CHROMIUM_ARGS } from '../../testing/chromium';
import { describeMachine, printTable } from './machine';

/** The flags of `npm run bench -- --game` (tools/bench/main.ts reads them), as given. */
export interface GameBenchOptions {
  frames?: string;
  levels?: string;
  qualities?: string;
}

interface FrameStats {
  tickMs: number;
  fluidMs: number;
  drawMs: number;
  particles: number;
  subSteps: number;
  fluidSecondsPerSecond: number;
  solver: string;
}

export async function runGameBenchmark(options: GameBenchOptions): Promise<void> {
  const frames = Number(options.frames ?? 20);
  const qualities = (options.qualities ?? 'low,medium,high').split(',');
  const waterLevels = readdirSync('levels')
    .filter((f) => f.endsWith('.json'))
    .map(
      (f) => JSON.parse(readFileSync(`levels/${f}`, 'utf8')) as { id: string; elements: { type: string }[] },
    )
    .filter((l) => l.elements.some((e) => e.type === 'water'))
    .map((l) => l.id);
  const levels = options.levels?.split(',') ?? waterLevels;
  await build({ logLevel: 'error', build: { outDir: 'dist-bench', emptyOutDir: true } });
  const server = await preview({
    logLevel: 'error',
    build: { outDir: 'dist-bench' },
    preview: { host: '127.0.0.1', port: 0 },
  });
  const address = server.httpServer.address();
  if (!address || typeof address === 'string') throw new Error('no preview port');
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
    headless: true,
    args: CHROMIUM_ARGS,
  });
  try {
    const rows: (string | number)[][] = [];
    let adapter = '';
    for (const quality of qualities) {
      const context = await browser.newContext({ viewport: { width: 960, height: 540 } });
      await context.addInitScript((q) => {
        const settings = {
          version: 1,
          data: {
            restartFromCheckpoint: true,
            musicVolume: 0.7,
            sfxVolume: 0.8,
            invertCameraY: false,
            waterQuality: q,
          },
        };
        localStorage.setItem('eoe.settings', JSON.stringify(settings));
      }, quality);
      const page = await context.newPage();
      await page.goto(`http://127.0.0.1:${address.port}/?test`);
      await page.waitForFunction(() => document.body.dataset.state === 'title', undefined, {
        timeout: 120_000,
      });
      adapter = await page.evaluate(() => `${window.eoeBoot!.engine} · ${window.eoeBoot!.adapter}`);
      for (const id of levels) {
        await page.evaluate((level) => window.eoe!.loadLevel(level), id);
        await page.evaluate(() => window.eoe!.step(2));
        const stats = await page.evaluate(async (n): Promise<FrameStats> => {
          const eoe = window.eoe!;
          let tickMs = 0;
          let fluidMs = 0;
          let drawMs = 0;
          const first = eoe.state();
          const wall0 = performance.now();
          let last = first;
          for (let i = 0; i < n; i++) {
            const t0 = performance.now();
            last = await eoe.step(1);
            const t1 = performance.now();
            await eoe.render();
            tickMs += t1 - t0;
            drawMs += performance.now() - t1;
            fluidMs += last.fluidMsPerTick;
          }
          const wall = (performance.now() - wall0) / 1000;
          const simulated =
            last.water.reduce((s, w) => s + w.simulatedSeconds, 0) -
            first.water.reduce((s, w) => s + w.simulatedSeconds, 0);
          return {
            tickMs: tickMs / n,
            fluidMs: fluidMs / n,
            drawMs: drawMs / n,
            particles: last.water.reduce((s, w) => s + w.particles, 0),
            subSteps: last.water.reduce((s, w) => s + w.subSteps, 0),
            fluidSecondsPerSecond: simulated / Math.max(1, last.water.length) / wall,
            solver: [...new Set(last.water.map((w) => w.solver))].join('+'),
          };
        }, frames);
        rows.push([
          id,
          quality,
          stats.solver,
          stats.particles.toLocaleString('en'),
          stats.subSteps,
          (stats.tickMs + stats.drawMs).toFixed(1),
          stats.tickMs.toFixed(1),
          stats.fluidMs.toFixed(2),
          stats.drawMs.toFixed(1),
          stats.fluidSecondsPerSecond.toFixed(3),
        ]);
      }
      await context.close();
    }
    console.log(
      `\nadapter: ${adapter}${/swiftshader/i.test(adapter) ? ' (a CPU emulation of a GPU: not a GPU figure)' : ''}`,
    );
    console.log(`${frames} frames per row, each one tick (waiting for the pools' read-backs) and one draw`);
    printTable(
      [
        'level',
        'quality',
        'solver',
        'particles',
        'sub-steps',
        'ms/frame',
        'tick ms',
        'of it pools submit',
        'draw ms',
        'fluid s per wall s',
      ],
      rows,
    );
    console.log(`\nmachine after the run: ${describeMachine()}`);
  } finally {
    await browser.close();
    await server.close();
  }
}
