import { describe, expect, it } from 'vitest';
import { DEFAULT_CAMERA, orbited, panned, zoomed } from '../../../src/editor/model/cameraPose';
import { EditorDocument } from '../../../src/editor/model/editorDocument';
import { newLevelDraft, type DraftLevel } from '../../../src/editor/model/levelDraft';

const box = (x: number) => ({
  type: 'box',
  position: [x, 0, 0],
  size: [2, 1, 2],
  rotationY: 0,
  surface: 'stone',
});
const withBoxes = (...xs: number[]): DraftLevel => ({ ...newLevelDraft(), elements: xs.map(box) });

describe('the editor document', () => {
  it('a drag shows live, snaps to the grid, and is one undo step; a click without a move selects alone', () => {
    const doc = new EditorDocument(undefined, withBoxes(0, 4));
    doc.selection = [0, 1];
    doc.beginDrag(0, [0.2, 0.5, 0.1], false);
    doc.dragTo([1.1, 0.5, 0.2]);
    expect(doc.draft.elements.map((e) => e.position)).toEqual([
      [1, 0, 0],
      [5, 0, 0],
    ]);
    expect(doc.history.canUndo).toBe(false); // a preview, not an edit yet
    doc.dragTo([2.4, 0.5, -0.9]);
    doc.endDrag();
    expect(doc.draft.elements.map((e) => e.position)).toEqual([
      [2, 0, -1],
      [6, 0, -1],
    ]);
    doc.undo();
    expect(doc.draft).toEqual(withBoxes(0, 4));
    expect(doc.history.canUndo).toBe(false);

    doc.selection = [0, 1];
    doc.beginDrag(1, [4, 0.5, 0], false);
    doc.endDrag();
    expect(doc.selection).toEqual([1]);
    // Shift adds without dragging, and again takes away.
    doc.beginDrag(0, [0, 0.5, 0], true);
    expect(doc.selection).toEqual([1, 0]);
    expect(doc.dragging).toBe(false);
    doc.beginDrag(1, [4, 0.5, 0], true);
    expect(doc.selection).toEqual([0]);
  });

  it('nudges, turns and resizes the whole selection by grid steps, or 0.1 m with the grid off', () => {
    const doc = new EditorDocument(undefined, withBoxes(0, 4));
    doc.selection = [0, 1, 'goal'];
    doc.nudge([1, 0, -1]);
    expect(doc.draft.elements.map((e) => e.position)).toEqual([
      [0.5, 0, -0.5],
      [4.5, 0, -0.5],
    ]);
    expect(doc.draft.goal).toEqual({ position: [0.5, 1, 7.5], size: [3, 2, 2] });
    doc.grid = { ...doc.grid, enabled: false };
    doc.nudge([0, 1, 0]);
    expect(doc.draft.elements[0].position).toEqual([0.5, 0.1, -0.5]);
    doc.rotate(1);
    expect(doc.draft.elements.map((e) => e.rotationY)).toEqual([15, 15]);
    doc.resize('horizontal', 1);
    expect(doc.draft.elements[0].size).toEqual([2.1, 1, 2.1]);
    // Four edits, four undos.
    for (let i = 0; i < 4; i++) doc.undo();
    expect(doc.draft).toEqual(withBoxes(0, 4));
  });

  it('copy, paste and duplicate; delete keeps the start and the goal', () => {
    const doc = new EditorDocument(undefined, {
      ...newLevelDraft(),
      elements: [{ type: 'checkpoint', id: 'cp-1', position: [0, 1, 0], radius: 1.2 }],
    });
    doc.paste();
    expect(doc.message?.text).toBe('Nothing copied yet');
    doc.selection = [0];
    expect(doc.copy()).toBe(1);
    doc.paste();
    doc.paste();
    expect(doc.draft.elements.map((e) => [e.id, e.position])).toEqual([
      ['cp-1', [0, 1, 0]],
      ['cp-2', [1, 1, 1]],
      ['cp-3', [2, 1, 2]],
    ]);
    expect(doc.selection).toEqual([2]);
    doc.duplicate();
    expect(doc.draft.elements.at(-1)).toMatchObject({ id: 'cp-4', position: [3, 1, 3] });
    doc.selection = ['spawn', 'goal'];
    doc.deleteSelection();
    expect(doc.draft.elements).toHaveLength(4);
    expect(doc.message?.text).toMatch(/start and the goal stay/);
    doc.selection = [1, 3];
    doc.cut();
    expect(doc.draft.elements.map((e) => e.id)).toEqual(['cp-1', 'cp-3']);
    doc.selection = [];
    doc.paste();
    expect(doc.draft.elements.map((e) => e.id)).toEqual(['cp-1', 'cp-3', 'cp-2', 'cp-4']);
    expect(doc.check.ok).toBe(true);
  });

  it('a level with a problem does not play; its element is selected and the reason given', () => {
    const doc = new EditorDocument(undefined, {
      ...withBoxes(0, 4),
      elements: [box(0), { ...box(4), size: [2, 0, 2] }],
    });
    const result = doc.playable(false);
    expect(result).toEqual({
      ok: false,
      message: expect.stringMatching(/^Cannot play: elements\[1\]\.size\[1\]: /),
    });
    expect(doc.selection).toEqual([1]);
    doc.edit(['size', 1], 0.5);
    const played = doc.playable(false);
    expect(played.ok && played.level.elements[1]).toMatchObject({ size: [2, 0.5, 2] });
    // From the selection: the start above box 0's top (y 0.5) by 0.6 m.
    doc.selection = [0];
    const here = doc.playable(true);
    expect(here.ok && here.level.spawn.position).toEqual([0, 1.1, 0]);
  });

  it('New, Open and Import are undoable; saving clears the unsaved mark', () => {
    const doc = new EditorDocument(undefined, withBoxes(0));
    expect(doc.dirty).toBe(true);
    doc.markSaved();
    expect(doc.dirty).toBe(false);
    doc.load(newLevelDraft('other'), 'New');
    expect(doc.dirty).toBe(true);
    doc.undo();
    expect(doc.draft).toEqual(withBoxes(0));
    expect(doc.dirty).toBe(false);
  });

  it('never saves over another saved level with the same id', () => {
    const doc = new EditorDocument();
    expect(doc.maySaveAs('my-level', false)).toBe(true);
    expect(doc.maySaveAs('my-level', true)).toBe(false); // someone else's "my-level"
    doc.load(newLevelDraft('pond'), 'Opened', 'pond');
    expect(doc.maySaveAs('pond', true)).toBe(true); // the one it was opened from
    doc.load(newLevelDraft('pond'), 'Imported');
    expect(doc.maySaveAs('pond', true)).toBe(false);
  });
});

describe('the camera', () => {
  it('a pan in the top view follows the pointer; zoom and tilt stay within their limits', () => {
    const top = { ...DEFAULT_CAMERA, target: [0, 0, 0] as [number, number, number], distance: 20 };
    // 100 px right and 50 px down on a 200 px view 20 m tall: the ground moves 10 m right and 5 m down.
    expect(panned(top, 100, 50, 200).target).toEqual([-10, 0, 5]);
    expect(zoomed({ ...top, distance: 2 }, -1).distance).toBe(2);
    expect(zoomed(top, 1).distance).toBeCloseTo(20 * Math.exp(0.12), 12);
    expect(orbited({ ...top, mode: 'free', beta: 1 }, 0, 1000).beta).toBeCloseTo(0.05, 12);
  });
});
