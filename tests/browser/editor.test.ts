import { readFile } from 'node:fs/promises';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { collectErrors, launchChromium } from '../../testing/chromium';
import { gameState, LIGHT_LOOK, openTestPage } from './gameHelpers';

type Vec3 = [number, number, number];

/** Clicks the canvas where the editor draws a world point. */
async function clickWorld(page: Page, point: Vec3): Promise<void> {
  const at = await page.evaluate((p) => window.eoe!.editorScreenPoint(p), point);
  if (!at) throw new Error('the editor is not open');
  await page.mouse.click(at.x, at.y);
}

/** Drags on the canvas from one world point to another, in small mouse moves. */
async function dragWorld(page: Page, from: Vec3, to: Vec3): Promise<void> {
  const [a, b] = await page.evaluate(
    ([p, q]) => [window.eoe!.editorScreenPoint(p), window.eoe!.editorScreenPoint(q)],
    [from, to],
  );
  await page.mouse.move(a!.x, a!.y);
  await page.mouse.down();
  await page.mouse.move(b!.x, b!.y, { steps: 6 });
  await page.mouse.up();
}

/** Types a value into a panel field, as a player would: click, select all, type, Tab. */
async function typeField(page: Page, path: string, value: string): Promise<void> {
  const input = page.locator(`#editor-panel [data-path="${path}"]`);
  await input.click();
  await page.keyboard.press('ControlOrMeta+A');
  await page.keyboard.type(value);
  await page.keyboard.press('Tab');
}

const editor = (page: Page) => page.evaluate(() => window.eoe!.editor());

/**
 * The level the test builds through the editor's UI: a 3 × 10 m floor, a 1.5 × 0.75 × 1.5 m pool
 * of SPH water beside it (d = 0.125 m: 864 particles), the start 3 m before the goal.
 */
const EXPECTED = {
  spawn: { position: [0, 1, 1], material: 'wood', heading: 0 },
  goal: { position: [0, 1, 5], size: [3, 2, 2] },
  elements: [
    { type: 'box', position: [0, -0.25, 3], size: [3, 0.5, 10], rotationY: 0, surface: 'stone' },
    { type: 'water', position: [3.5, 0.375, 3], size: [1.5, 0.75, 1.5], spacing: 0.125, headroom: 1.5 },
  ],
};

describe('the level editor (headless Chromium)', () => {
  let browser: Browser;
  let page: Page;
  let errors: string[];
  let built: Record<string, unknown>;
  beforeAll(async () => {
    browser = await launchChromium();
    // The pool on the CPU reference solver (WASM kernels, the page's thread): the same SPH as the
    // GPU's, at about 40 ticks a second here against SwiftShader's 4 (the GPU pools have their own tests).
    ({ page, errors } = await openTestPage(browser, 'test&water=cpu', LIGHT_LOOK));
  });
  afterAll(async () => {
    await browser?.close();
  });

  it('builds a level with the mouse and keys, play-tests it on SPH water to the goal, and comes back', async () => {
    await page.click('[data-id="editor"]');
    await page.waitForFunction(() => document.body.dataset.state === 'editor');

    // A box: picked from the palette, placed with a click, sized in the panel.
    await page.click('[data-kind="box"]');
    await clickWorld(page, [0, 0, 3]);
    expect((await editor(page)).draft.elements).toEqual([
      { type: 'box', position: [0, 0.5, 3], size: [1, 1, 1], rotationY: 0, surface: 'stone' },
    ]);
    await typeField(page, 'size.0', '3');
    await typeField(page, 'size.1', '0.5');
    await typeField(page, 'size.2', '10');
    await typeField(page, 'position.1', '-0.25');

    // A pool beside it, with its optional spacing switched on.
    await page.click('[data-kind="water"]');
    await clickWorld(page, [3.5, 0, 3]);
    await typeField(page, 'size.0', '1.5');
    await typeField(page, 'size.1', '0.75');
    await typeField(page, 'size.2', '1.5');
    await typeField(page, 'position.1', '0.375');
    await page.click('#editor-panel [data-present="spacing"]');
    await typeField(page, 'spacing', '0.125');

    // A wrong value shows on its element and field, and undo takes it back.
    await typeField(page, 'size.1', '-1');
    let probe = await editor(page);
    expect(probe.problem).toMatchObject({ target: 1, path: 'elements[1].size[1]' });
    expect(await page.locator('#editor-panel [data-field="size"].has-error').count()).toBe(1);
    expect(await page.locator('#editor-outline [data-target="1"].bad').count()).toBe(1);
    await page.keyboard.press('ControlOrMeta+Z');
    probe = await editor(page);
    expect(probe.problem).toBeNull();

    // The goal placed on the floor (it rests on the box's top, y = 0); the start dragged 1 m ahead.
    await page.click('[data-kind="goal"]');
    await clickWorld(page, [0, 0, 5]);
    await dragWorld(page, [0, 1, 0], [0, 1, 1]);
    probe = await editor(page);
    expect(probe.selection).toEqual(['spawn']);

    // Shift-click selects the box and the pool together; an arrow key moves both a grid step (0.5 m).
    await clickWorld(page, [0, 0, -1]);
    await page.keyboard.down('Shift');
    await clickWorld(page, [3.5, 0.75, 3]);
    await page.keyboard.up('Shift');
    expect((await editor(page)).selection).toEqual([0, 1]);
    await page.keyboard.press('ArrowRight');
    probe = await editor(page);
    expect(probe.draft.elements.map((e) => (e.position as number[])[0])).toEqual([0.5, 4]);
    // R turns them a quarter: the box by its rotationY, the pool (no angle of its own) by its size.
    await page.keyboard.press('KeyR');
    probe = await editor(page);
    expect(probe.draft.elements.map((e) => [e.rotationY, e.size])).toEqual([
      [90, [3, 0.5, 10]],
      [undefined, [1.5, 0.75, 1.5]],
    ]);
    await page.keyboard.press('ControlOrMeta+Z');
    await page.keyboard.press('ControlOrMeta+Z');
    expect((await editor(page)).draft.elements).toEqual(EXPECTED.elements);

    // The free camera: C switches, and a click still finds what is under it.
    await page.keyboard.press('KeyC');
    expect((await editor(page)).camera.mode).toBe('free');
    await clickWorld(page, [0, 0, -1]);
    expect((await editor(page)).selection).toEqual([0]);
    await page.keyboard.press('KeyC');

    // Keys: delete the pool, then undo and redo the delete, then undo it again.
    await page.click('#editor-outline [data-target="1"]');
    await page.keyboard.press('Delete');
    expect((await editor(page)).draft.elements).toHaveLength(1);
    await page.keyboard.press('ControlOrMeta+Z');
    await page.keyboard.press('ControlOrMeta+Shift+Z');
    expect((await editor(page)).draft.elements).toHaveLength(1);
    await page.keyboard.press('ControlOrMeta+Z');
    probe = await editor(page);
    expect(probe.draft).toMatchObject(EXPECTED);
    expect(probe.draft.elements).toEqual(EXPECTED.elements);
    expect(probe.problem).toBeNull();
    built = probe.draft;

    // Play-test: the game's own session, with the pool's SPH water running from the first tick.
    await page.click('[data-action="play"]');
    await page.waitForFunction(() => window.eoe?.state().screen === 'playing', undefined, {
      timeout: 60_000,
    });
    const start = await gameState(page);
    expect(start.water).toHaveLength(1);
    expect(start.water[0]).toMatchObject({ solver: 'cpu', particles: 12 * 6 * 12 });
    expect(start.ball!.position[2]).toBeCloseTo(1, 6);
    await page.evaluate(() => window.eoe!.setInput({ moveY: 1 }));
    let state = start;
    for (let chunk = 0; chunk < 8 && state.status !== 'complete'; chunk++)
      state = await page.evaluate(() => window.eoe!.step(60));
    console.log(
      `goal after ${state.tick} ticks, ${state.elapsedSeconds.toFixed(2)} s; the pool simulated ${state.water[0].simulatedSeconds.toFixed(2)} s`,
    );
    expect(state.status).toBe('complete');
    expect(state.water[0].simulatedSeconds).toBeGreaterThan(0);
    await page.waitForSelector('#level-complete');
    // A play-test keeps no best time, and its way out is back to the editor, where it all was.
    expect(await page.evaluate(() => localStorage.getItem('eoe.bestTimes'))).toBeNull();
    const back = page.locator('#level-complete [data-id="quit"]');
    expect(await back.textContent()).toBe('Back to the editor');
    await back.click();
    await page.waitForFunction(() => document.body.dataset.state === 'editor');
    expect(await editor(page)).toMatchObject({ draft: built, selection: [1], canUndo: true });
    expect(errors).toEqual([]);
  });

  it('saves it in the browser, finds it after a reload, exports and re-imports it unchanged', async () => {
    await page.keyboard.press('ControlOrMeta+S');
    await page.waitForFunction(() => window.eoe!.editor().message?.startsWith('Saved as'));
    expect((await editor(page)).dirty).toBe(false);

    await page.reload();
    await page.waitForFunction(() => document.body.dataset.state === 'title', undefined, { timeout: 60_000 });
    await page.click('[data-id="levels"]');
    const mine = page.locator('#level-select [data-id="my-my-level"]');
    await mine.waitFor();
    expect(await mine.textContent()).toContain('My level');
    expect(await mine.textContent()).toContain('not finished yet');
    expect(await page.locator('#my-levels').textContent()).toBe('My levels');

    // Played from My levels, it keeps a best time of its own (apart from the shipped levels').
    await mine.click();
    await page.waitForFunction(() => window.eoe?.state().screen === 'playing', undefined, {
      timeout: 60_000,
    });
    await page.evaluate(() => window.eoe!.setInput({ moveY: 1 }));
    let state = await gameState(page);
    for (let chunk = 0; chunk < 8 && state.status !== 'complete'; chunk++)
      state = await page.evaluate(() => window.eoe!.step(60));
    expect(state.status).toBe('complete');
    await page.waitForSelector('#level-complete');
    const bestTimes = await page.evaluate(() => JSON.parse(localStorage.getItem('eoe.bestTimes')!).data);
    expect(Object.keys(bestTimes)).toEqual(['custom:my-level']);
    expect(bestTimes['custom:my-level']).toBeCloseTo(state.elapsedSeconds, 6);
    await page.click('#level-complete [data-id="quit"]');
    await page.locator('#level-select [data-id="my-my-level"]').waitFor();
    expect(await page.locator('#level-select [data-id="my-my-level"]').textContent()).toContain('best 0:0');
    await page.click('#level-select [data-id="back"]');

    await page.click('[data-id="editor"]');
    await page.waitForFunction(() => document.body.dataset.state === 'editor');
    expect((await editor(page)).draft.elements).toEqual([]); // a fresh page starts a new level
    await page.click('[data-action="open"]');
    await page.click('[data-open="my:my-level"]');
    await page.waitForFunction(() => window.eoe!.editor().message?.startsWith('Opened'));
    expect((await editor(page)).draft).toEqual(built);

    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.click('[data-action="export"]'),
    ]);
    expect(download.suggestedFilename()).toBe('my-level.json');
    const exported = await readFile((await download.path())!, 'utf8');
    expect(JSON.parse(exported)).toEqual(built);

    // New: an empty level whose id no saved level has.
    await page.click('[data-action="new"]');
    await page.waitForFunction(() => window.eoe!.editor().message?.startsWith('A new level'));
    expect((await editor(page)).draft).toMatchObject({ id: 'my-level-1', elements: [] });
    await page.setInputFiles('#editor-import-file', {
      name: 'my-level.json',
      mimeType: 'application/json',
      buffer: Buffer.from(exported),
    });
    await page.waitForFunction(() => window.eoe!.editor().message?.startsWith('Imported'));
    expect((await editor(page)).draft).toEqual(JSON.parse(exported));

    // A file over 1 MB is refused unread, and the level stays as it was.
    await page.setInputFiles('#editor-import-file', {
      name: 'huge.json',
      mimeType: 'application/json',
      buffer: Buffer.alloc(1_000_001, 32),
    });
    await page.waitForFunction(() => window.eoe!.editor().message?.startsWith('Not imported'));
    expect((await editor(page)).draft).toEqual(built);
    expect(errors).toEqual([]);
  });

  it('a shared link opens the same level in a fresh page', async () => {
    await page.click('[data-action="share"]');
    const link = await page.locator('#editor-share-link').inputValue();
    const fragment = link.slice(link.indexOf('#'));
    expect(fragment).toMatch(/^#level=[A-Za-z0-9_-]+$/);
    const context = await browser.newContext({ viewport: { width: 640, height: 400 } });
    const fresh = await context.newPage();
    const freshErrors = await collectErrors(fresh);
    await fresh.goto(`${inject('baseUrl')}?test${fragment}`);
    await fresh.waitForFunction(() => document.body.dataset.state === 'editor', undefined, {
      timeout: 120_000,
    });
    expect((await editor(fresh)).draft).toEqual(built);
    expect(freshErrors).toEqual([]);
    await context.close();
  });
});
