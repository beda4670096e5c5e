import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { inject } from 'vitest';
import { launchChromium, saveScreenshot } from '../../testing/chromium';
import { gameState, openTestPage, openWebGl2Page, stepWith, LIGHT_LOOK } from './gameHelpers';
import { decodePng } from './image';

/** Share of pixels of the particles' deep blue (the sky is a pale blue: its red is well above 60). */
function waterShare(png: Buffer): number {
  const { width, height, channels, pixels } = decodePng(png);
  let n = 0;
  for (let i = 0; i < width * height; i++) {
    const [r, g, b] = [pixels[i * channels], pixels[i * channels + 1], pixels[i * channels + 2]];
    if (r < 60 && b > 100 && b > g + 40) n++;
  }
  return n / (width * height);
}

/** A 2 × 1.5 × 2 m pool at d = 0.125 m (3,072 particles: SwiftShader runs it at several ticks a second). */
function poolLevel(material: string): string {
  return JSON.stringify({
    schemaVersion: 2,
    id: 'pool-test',
    name: 'Pool',
    timeOfDay: 12,
    spawn: { position: [0, 0.7, 0], material },
    goal: { position: [0, 1, 60], size: [2, 2, 2] },
    killHeight: -10,
    medals: { gold: 10, silver: 20, bronze: 30 },
    elements: [
      { type: 'box', position: [0, -1.75, 0], size: [3, 0.5, 3] },
      { type: 'water', position: [0, -0.75, 0], size: [2, 1.5, 2], spacing: 0.125 },
    ],
  });
}
const SURFACE = 0;
const FLOOR = -1.5;
const R = 0.5;

/** Counts GPUBuffer.mapAsync calls on the page (every read-back goes through it). */
function countMapAsync(): void {
  const original = GPUBuffer.prototype.mapAsync;
  (window as unknown as { mapAsyncCalls: number }).mapAsyncCalls = 0;
  GPUBuffer.prototype.mapAsync = function (...args: Parameters<GPUBuffer['mapAsync']>) {
    (window as unknown as { mapAsyncCalls: number }).mapAsyncCalls++;
    return original.apply(this, args);
  };
}

describe('SPH water in the game (GPU solver on Babylon’s device, SwiftShader)', () => {
  let browser: Browser;
  let page: Page;
  let errors: string[];
  beforeAll(async () => {
    browser = await launchChromium();
    ({ page, errors } = await openTestPage(browser, 'test', LIGHT_LOOK));
  });
  afterAll(async () => {
    await browser?.close();
  });

  it('a pool runs on the GPU: wood dropped in stays afloat, rock goes below the surface', async () => {
    const wood = await page.evaluate(
      (t) => window.eoe!.loadLevelText(t, 'levels/pool-test.json'),
      poolLevel('wood'),
    );
    expect(wood.water).toHaveLength(1);
    expect(wood.water[0]).toMatchObject({ id: 'water-0', solver: 'gpu' });
    expect(wood.water[0].particles).toBe(16 * 12 * 16);
    const floating = await stepWith(page, 180);
    console.log(
      `wood after 1.5 s: y = ${floating.ball!.position[1].toFixed(3)} m (surface ${SURFACE}), water ${JSON.stringify(floating.water[0])}`,
    );
    expect(floating.water[0].simulatedSeconds).toBeCloseTo(1.5, 6);
    expect(floating.water[0].subSteps).toBeGreaterThan(0);
    // Afloat: its centre within a radius of the surface, far above where a sunk ball would rest.
    expect(Math.abs(floating.ball!.position[1] - SURFACE)).toBeLessThan(R);
    expect(floating.ball!.position[1]).toBeGreaterThan(FLOOR + R + 0.3);

    await page.evaluate(() => window.eoe!.render());
    const png = await saveScreenshot(page, 'test-results/screenshots/pool-gpu.png');
    // The particles are drawn from the solver's buffer (no placeholder box under SPH water).
    const share = waterShare(png);
    console.log(`deep-blue water pixels: ${(share * 100).toFixed(1)}% of the frame`);
    expect(share).toBeGreaterThan(0.01);

    await page.evaluate((t) => window.eoe!.loadLevelText(t, 'levels/pool-test.json'), poolLevel('rock'));
    const sunk = await stepWith(page, 180);
    console.log(`rock after 1.5 s: y = ${sunk.ball!.position[1].toFixed(3)} m (floor ${FLOOR})`);
    // All of it below the surface, on the floor.
    expect(sunk.ball!.position[1] + R).toBeLessThan(SURFACE - 0.2);
    expect(sunk.ball!.position[1] - R).toBeLessThan(FLOOR + 0.05);
    expect(errors).toEqual([]);
  });

  it('a tick maps at most one read-back buffer per pool (the coupling ring), however many sub-steps it runs', async () => {
    await page.evaluate(countMapAsync);
    await page.evaluate((t) => window.eoe!.loadLevelText(t, 'levels/pool-test.json'), poolLevel('wood'));
    const before = await page.evaluate(() => (window as unknown as { mapAsyncCalls: number }).mapAsyncCalls);
    const perTick: number[] = [];
    for (let t = 0; t < 12; t++) {
      const start = await page.evaluate(() => (window as unknown as { mapAsyncCalls: number }).mapAsyncCalls);
      await stepWith(page, 1);
      perTick.push(
        (await page.evaluate(() => (window as unknown as { mapAsyncCalls: number }).mapAsyncCalls)) - start,
      );
    }
    const state = await gameState(page);
    console.log(
      `mapAsync per tick: ${perTick.join(' ')} (${state.water[0].subSteps} sub-steps in the last tick); ${before} before`,
    );
    expect(state.water[0].subSteps).toBeGreaterThan(1);
    expect(Math.max(...perTick)).toBeLessThanOrEqual(1);
    expect(perTick.reduce((a, b) => a + b, 0)).toBeGreaterThan(0);

    // F3 shows what runs: fps, the device, the pool's solver, particles and sub-steps.
    await page.keyboard.press('F3');
    await page.evaluate(() => window.eoe!.render());
    const overlay = await page.textContent('#debug-overlay');
    console.log(`F3 overlay:\n${overlay}`);
    expect(overlay).toContain('WebGPU');
    expect(overlay).toMatch(/water-0: gpu, 3,072 particles, \d+ sub-steps/);
    expect(overlay).toMatch(/fluid \d+\.\d\d ms\/tick/);
    await page.keyboard.press('F3');
  });

  it('auto water quality (the default): the GPU pool is timed while it settles, its spacing chosen from that, the pool rebuilt at it', async () => {
    const { page, errors } = await openTestPage(browser, 'test&autoQuality', LIGHT_LOOK);
    const loaded = await page.evaluate(
      (t) => window.eoe!.loadLevelText(t, 'levels/pool-test.json'),
      poolLevel('wood'),
    );
    // Medium's spacing (the level's 0.125 m) until it chooses.
    expect(loaded.water[0]).toMatchObject({ solver: 'gpu', particles: 16 * 12 * 16 });
    expect(loaded.water[0].auto).toBeUndefined();
    // 20 ticks' warm-up and the median of 60 (autoQuality.ts), then an asynchronous rebuild.
    let state = await stepWith(page, 90);
    const auto = state.water[0].auto;
    console.log(`auto on SwiftShader: ${JSON.stringify(auto)}`);
    expect(auto).toBeDefined();
    expect(auto!.measuredMs).toBeGreaterThan(0);
    // Within its bounds: at most 4x medium's particles (0.63x its spacing), at most 1.5x coarser.
    expect(auto!.spacingScale).toBeGreaterThanOrEqual(0.63 - 1e-9);
    expect(auto!.spacingScale).toBeLessThanOrEqual(1.5 + 1e-9);
    expect(auto!.reason.length).toBeGreaterThan(10);
    // Rebuilt at the chosen spacing when it is worth it (more than 8% away from medium's).
    for (let k = 0; k < 20 && Math.abs(auto!.spacingScale - 1) > 0.08; k++) {
      state = await stepWith(page, 10);
      if (state.water[0].particles !== loaded.water[0].particles) break;
    }
    const ratio = state.water[0].particles / loaded.water[0].particles;
    console.log(`after the choice: ${state.water[0].particles} particles (${ratio.toFixed(2)}x)`);
    if (Math.abs(auto!.spacingScale - 1) > 0.08) {
      // Particles go as spacing^-3; whole layers per side and the ball's place blur it by a layer a side.
      expect(ratio).toBeGreaterThan(0.5 * auto!.spacingScale ** -3);
      expect(ratio).toBeLessThan(2 * auto!.spacingScale ** -3);
    }
    // The ball floats on in the rebuilt pool.
    state = await stepWith(page, 120);
    expect(Math.abs(state.ball!.position[1] - SURFACE)).toBeLessThan(R);
    await page.keyboard.press('F3');
    await page.evaluate(() => window.eoe!.render());
    expect(await page.textContent('#debug-overlay')).toMatch(/auto quality: \d\.\d\d× medium's spacing \(/);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('a lost GPU device: Babylon restores it, every pool is rebuilt on the new device at rest, the ball keeps its state', async () => {
    await page.evaluate((t) => window.eoe!.loadLevelText(t, 'levels/pool-test.json'), poolLevel('wood'));
    const before = await stepWith(page, 90);
    expect(before.water[0].simulatedSeconds).toBeCloseTo(0.75, 6);
    const after = await page.evaluate(() => window.eoe!.loseGpuDevice());
    expect(after.ball!.position).toEqual(before.ball!.position);
    expect(after.ball!.velocity).toEqual(before.ball!.velocity);
    // Re-seeded at rest around the floating ball, with the water it had: a new solver, no fluid
    // time yet, as many particles as before (the ball's place taken out of the box, the water
    // standing that much higher: scene fillTo).
    expect(after.water[0]).toMatchObject({ solver: 'gpu', simulatedSeconds: 0 });
    console.log(`re-seeded with ${after.water[0].particles} particles (had ${before.water[0].particles})`);
    expect(after.water[0].particles).toBe(before.water[0].particles);
    const later = await stepWith(page, 90);
    console.log(
      `after the device loss: wood at y = ${later.ball!.position[1].toFixed(3)} m, ${JSON.stringify(later.water[0])}`,
    );
    expect(later.water[0].simulatedSeconds).toBeCloseTo(0.75, 6);
    expect(Math.abs(later.ball!.position[1] - SURFACE)).toBeLessThan(R);
    await page.evaluate(() => window.eoe!.render());
    expect(
      waterShare(await saveScreenshot(page, 'test-results/screenshots/pool-gpu-restored.png')),
    ).toBeGreaterThan(0.01);
  });

  it('without WebGPU (WebGL2), the same pool runs on the CPU solver in a worker: wood floats there too', async () => {
    const { page, errors } = await openWebGl2Page(browser);
    const context = page.context();
    expect(await page.evaluate(() => window.eoeBoot!.engine)).toBe('webgl2');
    const loaded = await page.evaluate(
      (t) => window.eoe!.loadLevelText(t, 'levels/pool-test.json'),
      poolLevel('wood'),
    );
    // The worker's budget: at most 2,048 particles (coarser than the level asks).
    expect(loaded.water[0]).toMatchObject({ id: 'water-0', solver: 'cpu' });
    expect(loaded.water[0].particles).toBeGreaterThan(1000);
    expect(loaded.water[0].particles).toBeLessThanOrEqual(2048);
    const floating = await stepWith(page, 180);
    console.log(
      `WebGL2 + worker: wood after 1.5 s at y = ${floating.ball!.position[1].toFixed(3)} m, ${JSON.stringify(floating.water[0])}`,
    );
    // The worker reports what it has answered: the tick before the one just posted.
    expect(floating.water[0].simulatedSeconds).toBeCloseTo(1.5 - 1 / 120, 6);
    expect(Math.abs(floating.ball!.position[1] - SURFACE)).toBeLessThan(R);
    await page.evaluate(() => window.eoe!.render());
    expect(
      waterShare(await saveScreenshot(page, 'test-results/screenshots/pool-webgl2-worker.png')),
    ).toBeGreaterThan(0.01);
    expect(errors).toEqual([]);
    await context.close();
  });

  it('when the GPU solver cannot start on the device, the pools fall back to the CPU solver in a worker', async () => {
    const context = await browser.newContext({ viewport: { width: 640, height: 400 } });
    // The device refuses our solver's compute pipelines (Babylon's own rendering needs none).
    await context.addInitScript(() => {
      const original = GPUDevice.prototype.createComputePipeline;
      GPUDevice.prototype.createComputePipeline = function (descriptor: GPUComputePipelineDescriptor) {
        if (descriptor.label?.startsWith('GpuSolver')) throw new Error('test: compute pipelines refused');
        return original.call(this, descriptor);
      };
    });
    const page = await context.newPage();
    await page.goto(`${inject('baseUrl')}?test`);
    await page.waitForFunction(() => document.body.dataset.state === 'title', undefined, {
      timeout: 120_000,
    });
    const loaded = await page.evaluate(
      (t) => window.eoe!.loadLevelText(t, 'levels/pool-test.json'),
      poolLevel('wood'),
    );
    expect(loaded.screen).toBe('playing');
    expect(loaded.water[0]).toMatchObject({ solver: 'cpu' });
    const later = await stepWith(page, 30);
    expect(later.water[0].simulatedSeconds).toBeGreaterThan(0);
    await context.close();
  });
});
