import { readFileSync, writeFileSync } from 'node:fs';
import { afterAll, afterEach, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { launchChromium } from '../../testing/chromium';
import { decodePng } from './image';
import { openTestPage, stepWith } from './gameHelpers';
import type { EoeCamera } from '../../src/app/testApi';

/**
 * Fraction of the ball's projected disc (inner 80 % of its radius) drawn in the highlight magenta
 * (255, 0, 255): red and blue above `level`, green under 100. Under water the blue veil (35 %)
 * turns it into about (173, 28, 211), hence the lower level there.
 */
async function ballPixels(page: Page, level = 180): Promise<{ fraction: number; camera: EoeCamera }> {
  await page.evaluate(() => window.eoe!.render());
  const camera = (await page.evaluate(() => window.eoe!.camera()))!;
  const { width, height, channels, pixels } = decodePng(await page.screenshot());
  const { x, y, radius } = camera.ballScreen;
  const r = radius * 0.8;
  let inside = 0;
  let magenta = 0;
  for (let py = Math.floor(y - r); py <= Math.ceil(y + r); py++)
    for (let px = Math.floor(x - r); px <= Math.ceil(x + r); px++) {
      if (px < 0 || py < 0 || px >= width || py >= height || (px - x) ** 2 + (py - y) ** 2 > r * r) continue;
      inside++;
      const i = (py * width + px) * channels;
      if (pixels[i] > level && pixels[i + 1] < 100 && pixels[i + 2] > level) magenta++;
    }
  return { fraction: inside ? magenta / inside : 0, camera };
}

describe('follow camera', () => {
  let browser: Browser;
  let page: Page;
  let errors: string[];
  // Every test: the page logged no error, failed no request, threw nothing.
  afterEach(() => expect(errors).toEqual([]));
  beforeAll(async () => {
    browser = await launchChromium();
    // Analytic water: the camera does not care which solver runs, and SwiftShader is slow.
    ({ page, errors } = await openTestPage(browser, 'test&water=analytic'));
  });
  afterAll(async () => {
    await browser?.close();
  });

  it('a box put between the camera and the ball: the camera moves in and the ball stays visible', async () => {
    await page.evaluate(() => window.eoe!.loadLevel('level-1'));
    await stepWith(page, 30);
    await page.evaluate(() => window.eoe!.cameraSetup({ highlightBall: true }));
    const clear = await ballPixels(page);
    // A 2 m opaque cube halfway between the ball and the camera; first with the occlusion test off.
    await page.evaluate(() => window.eoe!.cameraSetup({ occluder: 2, avoidOcclusion: false }));
    const hidden = await ballPixels(page);
    await page.evaluate(() => window.eoe!.cameraSetup({ avoidOcclusion: true }));
    const seen = await ballPixels(page);
    const distance = (c: EoeCamera) => Math.hypot(...c.position.map((v, i) => v - c.target[i]));
    console.log(
      `ball pixels magenta: clear ${clear.fraction.toFixed(3)} (r ${clear.camera.ballScreen.radius.toFixed(1)} px, ` +
        `${distance(clear.camera).toFixed(2)} m), behind the box without the test ${hidden.fraction.toFixed(3)}, ` +
        `with it ${seen.fraction.toFixed(3)} (r ${seen.camera.ballScreen.radius.toFixed(1)} px, ${distance(seen.camera).toFixed(2)} m)`,
    );
    expect(clear.fraction).toBeGreaterThan(0.8);
    expect(clear.camera.occluded).toBe(false);
    // The box does hide the ball when the camera does nothing about it (the check can fail)...
    expect(hidden.fraction).toBeLessThan(0.1);
    // ...and the camera's occlusion test brings it back into view, nearer than the box.
    expect(seen.camera.occluded).toBe(true);
    expect(seen.fraction).toBeGreaterThan(0.8);
    expect(distance(seen.camera)).toBeLessThan(distance(clear.camera) / 2);
  });

  it('after a fall the camera holds at the edge, the screen fades to black, and fades back after the respawn', async () => {
    await page.evaluate(() => window.eoe!.loadLevel('level-1'));
    await stepWith(page, 30);
    await page.evaluate(() => window.eoe!.render());
    const start = (await page.evaluate(() => window.eoe!.camera()))!;
    let lowestCamera = Infinity;
    let lowestBall = Infinity;
    let darkest = 0;
    let heldAt: number[] | null = null;
    let moved = 0;
    let lives = 3;
    // Roll right, off the start platform's edge (x = 4), and keep watching until a life is lost.
    for (let ticks = 0; ticks < 900 && lives === 3; ticks += 10) {
      const s = await stepWith(page, 10, { moveX: 1 });
      lives = s.lives;
      if (lives < 3) break;
      await page.evaluate(() => window.eoe!.render());
      const c = (await page.evaluate(() => window.eoe!.camera()))!;
      lowestBall = Math.min(lowestBall, s.ball!.position[1]);
      if (!c.falling) continue;
      heldAt ??= c.position;
      moved = Math.max(moved, Math.hypot(...c.position.map((v, i) => v - heldAt![i])));
      lowestCamera = Math.min(lowestCamera, c.position[1]);
      darkest = Math.max(darkest, c.veil.opacity);
    }
    await page.evaluate(() => window.eoe!.render());
    const justAfter = (await page.evaluate(() => window.eoe!.camera()))!;
    await new Promise((resolve) => setTimeout(resolve, 800)); // the fade back in takes 0.6 s of wall time
    await page.evaluate(() => window.eoe!.render());
    const after = (await page.evaluate(() => window.eoe!.camera()))!;
    console.log(
      `fall: camera at start y ${start.position[1].toFixed(2)}, held at y ${heldAt?.[1].toFixed(2)}, lowest ` +
        `${lowestCamera.toFixed(2)} (moved ${moved.toFixed(3)} m) while the ball fell to y ${lowestBall.toFixed(2)}; ` +
        `darkest veil ${darkest.toFixed(2)}; after the respawn: falling ${after.falling}, veil ${justAfter.veil.opacity.toFixed(2)}, ` +
        `0.8 s later ${after.veil.opacity.toFixed(2)}`,
    );
    expect(lives).toBe(2);
    expect(heldAt).not.toBeNull();
    expect(lowestBall).toBeLessThan(-8);
    // Held: the camera stays above the course's top (y = 0) while the ball drops 8 m below it.
    expect(lowestCamera).toBeGreaterThan(0);
    expect(moved).toBeLessThan(0.01);
    expect(darkest).toBeGreaterThan(0.75);
    expect(after.falling).toBe(false);
    expect(justAfter.falling).toBe(false);
    expect(after.veil.opacity).toBeLessThan(0.05);
  });

  it('a ball sunk in a walled pool: the camera comes inside the pool, under water, tinted blue, not behind the wall', async () => {
    const text = readFileSync('tests/browser/fixtures/camera-pool.json', 'utf8');
    await page.evaluate((text) => window.eoe!.loadLevelText(text, 'camera-pool.json'), text);
    const sunk = await stepWith(page, 240); // a rock ball sinks toward the pool's floor (y = 0)
    await page.evaluate(() => window.eoe!.cameraSetup({ highlightBall: true, avoidOcclusion: false }));
    const behindWall = await ballPixels(page, 140);
    await page.evaluate(() => window.eoe!.cameraSetup({ avoidOcclusion: true }));
    const inPool = await ballPixels(page, 140);
    if (process.env.CAMERA_SHOTS) writeFileSync('/tmp/camera-pool.png', await page.screenshot());
    const [x, y, z] = inPool.camera.position;
    console.log(
      `pool: ball y ${sunk.ball!.position[1].toFixed(2)}; camera without the occlusion test at ` +
        `${behindWall.camera.position.map((v) => v.toFixed(2)).join(', ')} sees ${behindWall.fraction.toFixed(3)} of the ball; ` +
        `with it at ${[x, y, z].map((v) => v.toFixed(2)).join(', ')}, underwater ${inPool.camera.underwater}, ` +
        `veil ${inPool.camera.veil.color} ${inPool.camera.veil.opacity}, sees ${inPool.fraction.toFixed(3)}`,
    );
    expect(sunk.ball!.position[1]).toBeLessThan(1.5); // from 5 m, 2 s earlier
    // Without the test the camera sits outside the pool, behind its wall, and sees none of the ball.
    expect(behindWall.camera.position[2]).toBeLessThan(-4);
    expect(behindWall.fraction).toBeLessThan(0.1);
    // With it: inside the pool's walls (|x|, |z| < 3), under the surface (y < 6), tinted, ball in view.
    expect(Math.max(Math.abs(x), Math.abs(z))).toBeLessThan(3);
    expect(y).toBeLessThan(6);
    expect(inPool.camera.underwater).toBe(true);
    expect(inPool.camera.veil.color).toBe('rgb(20, 80, 130)');
    expect(inPool.camera.veil.opacity).toBeGreaterThan(0.2);
    expect(inPool.fraction).toBeGreaterThan(0.8);
  });
});
