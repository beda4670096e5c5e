import { describe, expect, it } from 'vitest';
import {
  changeOne,
  changeTargets,
  EditHistory,
  insertElements,
  removeElements,
} from '../../../src/editor/model/editHistory';
import {
  getTarget,
  kindOf,
  LEVEL_EDITOR_SCHEMA,
  newElement,
  newLevelDraft,
  pasteCopies,
  setTarget,
  targetFields,
  type DraftLevel,
} from '../../../src/editor/model/levelDraft';
import { panelFields } from '../../../src/editor/model/panelModel';
import { proxyOf } from '../../../src/editor/model/proxyShapes';
import { snappedDragDelta, snapPoint, snapValue } from '../../../src/editor/model/snapping';
import { moveValue, resizeValue, rotateValue } from '../../../src/editor/model/transforms';
import { checkDraft, parsePath, problemTarget } from '../../../src/editor/model/validation';

const S = LEVEL_EDITOR_SCHEMA;
const fieldsOf = (type: string) => kindOf(S, type)!.fields;

function levelWith(...elements: Record<string, unknown>[]): DraftLevel {
  return { ...newLevelDraft(), elements };
}
const box = (x: number) => ({
  type: 'box',
  position: [x, 0, 0],
  size: [2, 1, 2],
  rotationY: 0,
  surface: 'stone',
});

describe('undo and redo', () => {
  it('a run of edits undoes back to the start and redoes to the end, each step exactly', () => {
    const start = levelWith(box(0));
    const history = new EditHistory(start);
    const states: DraftLevel[] = [history.draft];
    const moved = moveValue(start.elements[0], fieldsOf('box'), [1, 0, 0]);
    history.execute(changeOne('move', history.draft, 0, moved)!);
    states.push(history.draft);
    history.execute(insertElements('add', [{ index: 1, value: box(5) }], [0]));
    states.push(history.draft);
    history.execute(
      changeOne('rename', history.draft, 'level', {
        ...getTarget(history.draft, 'level')!,
        name: 'Renamed',
      })!,
    );
    states.push(history.draft);
    history.execute(removeElements('delete', history.draft, [0]));
    states.push(history.draft);
    expect(history.draft.elements).toEqual([box(5)]);
    expect(history.draft.name).toBe('Renamed');

    for (let i = states.length - 2; i >= 0; i--) {
      history.undo();
      expect(history.draft).toEqual(states[i]);
    }
    expect(history.canUndo).toBe(false);
    expect(history.undo()).toBeUndefined();
    for (let i = 1; i < states.length; i++) {
      history.redo();
      expect(history.draft).toEqual(states[i]);
    }
    expect(history.canRedo).toBe(false);
    // The drafts kept for undo were never changed in place.
    expect(start).toEqual(levelWith(box(0)));
  });

  it('a new edit after an undo drops the redo stack; undo says what it selects', () => {
    const history = new EditHistory(levelWith(box(0), box(3), box(6)));
    const removal = removeElements('delete', history.draft, [2, 0]);
    expect(removal.selectBefore).toEqual([0, 2]);
    history.execute(removal);
    expect(history.draft.elements).toEqual([box(3)]);
    expect(history.undo()!.selectBefore).toEqual([0, 2]);
    expect(history.draft.elements).toEqual([box(0), box(3), box(6)]);
    history.execute(changeOne('move', history.draft, 1, box(4))!);
    expect(history.canRedo).toBe(false);
    expect(history.redo()).toBeUndefined();
  });

  it('an edit that changes nothing is no command; the stack keeps at most its limit', () => {
    const draft = levelWith(box(0));
    expect(changeOne('same', draft, 0, box(0))).toBeNull();
    const history = new EditHistory(draft, 3);
    for (let x = 1; x <= 5; x++) history.execute(changeOne('move', history.draft, 0, box(x))!);
    let undone = 0;
    while (history.undo()) undone++;
    expect(undone).toBe(3);
    expect(history.draft.elements[0]).toEqual(box(2));
  });
});

describe('copy and paste', () => {
  it('copies move by the offset, ids stay unique, and the level still validates', () => {
    const draft = newLevelDraft();
    const gate = newElement(S, kindOf(S, 'gate')!, [0, 0, 0], draft);
    draft.elements.push(gate, { type: 'checkpoint', id: 'cp-1', position: [2, 1, 2], radius: 1.2 });
    const copies = pasteCopies(
      S,
      draft,
      [draft.elements[0], draft.elements[1], draft.elements[1]],
      [1, 0, 1],
    );
    expect(copies.map((c) => c.id)).toEqual(['gate-2', 'cp-2', 'cp-3']);
    expect(copies[1].position).toEqual([3, 1, 3]);
    // The gate's trigger moves with it.
    const trigger = (e: Record<string, unknown>) => (e.trigger as { position: number[] }).position;
    expect(trigger(copies[0])).toEqual(trigger(gate).map((v, i) => v + [1, 0, 1][i]));
    // The originals are untouched, and the pasted level passes parseLevel.
    expect(draft.elements[1].position).toEqual([2, 1, 2]);
    const history = new EditHistory(draft);
    history.execute(
      insertElements(
        'paste',
        copies.map((value, i) => ({ index: 2 + i, value })),
        [],
      ),
    );
    expect(checkDraft(history.draft, 'pasted.json')).toMatchObject({ ok: true });
  });
});

describe('snapping and transforms', () => {
  it('snaps to the step without float dust; off, it leaves the value', () => {
    expect(snapValue(0.1 + 0.2, 0.1)).toBe(0.3);
    expect(snapValue(1.26, 0.5)).toBe(1.5);
    expect(snapValue(-0.24, 0.5)).toBe(0);
    expect(snapPoint([1.26, 0.2, -3.74], { step: 0.5, enabled: true })).toEqual([1.5, 0, -3.5]);
    expect(snapPoint([1.26, 0.2, -3.74], { step: 0.5, enabled: false })).toEqual([1.26, 0.2, -3.74]);
  });

  it('a drag puts the grabbed anchor on the grid in x and z and keeps its height', () => {
    const anchor: [number, number, number] = [0.3, 1.2, 0];
    const delta = snappedDragDelta(anchor, [1.1, 0, 2.6], { step: 1, enabled: true });
    expect([anchor[0] + delta[0], anchor[1] + delta[1], anchor[2] + delta[2]]).toEqual([1, 1.2, 3]);
    expect(snappedDragDelta(anchor, [1.1, 0, 2.6], { step: 1, enabled: false })).toEqual([1.1, 0, 2.6]);
  });

  it('turns: rotationY adds, a segment turns about its middle, a sized box without an angle swaps x and z', () => {
    expect(rotateValue(box(0), fieldsOf('box'), 90).rotationY).toBe(90);
    expect(rotateValue({ ...box(0), rotationY: 170 }, fieldsOf('box'), 90).rotationY).toBe(-100);
    const ramp = { type: 'ramp', from: [0, 0, 0], to: [4, 1, 0], width: 2, thickness: 0.4, surface: 'stone' };
    // +90° turns +x toward -z (the sense of Babylon's yaw and the level's rotationY).
    expect(rotateValue(ramp, fieldsOf('ramp'), 90)).toMatchObject({ from: [2, 0, 2], to: [2, 1, -2] });
    const water = { type: 'water', position: [0, 0, 0], size: [4, 1, 2], headroom: 1.5 };
    expect(rotateValue(water, fieldsOf('water'), 90).size).toEqual([2, 1, 4]);
    expect(rotateValue(water, fieldsOf('water'), 15)).toEqual(water);
  });

  it('resizes extents, radii and segment lengths, never below the minimum', () => {
    expect(resizeValue(box(0), fieldsOf('box'), 'horizontal', 0.5).size).toEqual([2.5, 1, 2.5]);
    expect(resizeValue(box(0), fieldsOf('box'), 'vertical', -0.5).size).toEqual([2, 0.5, 2]);
    expect(resizeValue(box(0), fieldsOf('box'), 'vertical', -5).size).toEqual([2, 0.05, 2]);
    const cp = { type: 'checkpoint', id: 'cp-1', position: [0, 0, 0], radius: 1 };
    expect(resizeValue(cp, fieldsOf('checkpoint'), 'horizontal', 1).radius).toBe(1.5);
    const rail = { type: 'rail', from: [0, 0, 0], to: [3, 0, 4], radius: 0.12, surface: 'metal' };
    expect(resizeValue(rail, fieldsOf('rail'), 'horizontal', 5).to).toEqual([6, 0, 8]);
  });

  it('spawn and goal are targets like elements: they move, and the goal resizes', () => {
    const draft = newLevelDraft();
    const spawn = moveValue(getTarget(draft, 'spawn')!, targetFields(S, draft, 'spawn'), [1, 0, 2]);
    const moved = setTarget(draft, 'spawn', spawn);
    expect(moved.spawn).toMatchObject({ position: [1, 1, 2] });
    const goal = resizeValue(getTarget(draft, 'goal')!, targetFields(S, draft, 'goal'), 'horizontal', 1);
    expect(goal.size).toEqual([4, 2, 3]);
    expect(targetFields(S, draft, 'level').map((f) => f.key)).toEqual([
      'schemaVersion',
      'id',
      'name',
      'timeOfDay',
      'killHeight',
      'medals',
    ]);
  });
});

describe('every element type of the schema can be placed, moved, turned and resized', () => {
  for (const kind of S.kinds) {
    it(kind.type, () => {
      const draft = newLevelDraft();
      const placed = newElement(S, kind, [2, 0.5, 3], draft);
      const fields = kind.fields;
      const moved = moveValue(placed, fields, [1, 0, -1]);
      expect(proxyOf(moved, fields).shapes[0].centre[0]).toBeCloseTo(
        proxyOf(placed, fields).shapes[0].centre[0] + 1,
        9,
      );
      const resized = resizeValue(moved, fields, 'horizontal', 0.5);
      expect(resized).not.toEqual(moved);
      const turned = rotateValue(resized, fields, 90);
      // What has an angle or a segment turns; a size without an angle swaps x and z (a square one
      // looks the same); a lone sphere (a checkpoint) looks the same either way.
      if (fields.some((f) => f.key === 'rotationY' || f.key === 'to')) expect(turned).not.toEqual(resized);
      else if (Array.isArray(resized.size)) expect(turned.size).toEqual([...resized.size].reverse());
      const check = checkDraft({ ...draft, elements: [turned] }, 'edited.json');
      expect(check.ok ? 'ok' : `${check.problem.path}: ${check.problem.reason}`).toBe('ok');
    });
  }
});

describe('an error shows on the element it concerns', () => {
  it('maps LevelError paths to the target and the field', () => {
    expect(problemTarget('elements[3].size[1]')).toEqual({ target: 3, field: ['size', 1] });
    expect(problemTarget('elements[12].trigger.blockId')).toEqual({
      target: 12,
      field: ['trigger', 'blockId'],
    });
    expect(problemTarget('spawn.position[1]')).toEqual({ target: 'spawn', field: ['position', 1] });
    expect(problemTarget('goal')).toEqual({ target: 'goal', field: [] });
    expect(problemTarget('elements')).toEqual({ target: 'level', field: ['elements'] });
    expect(problemTarget('medals')).toEqual({ target: 'level', field: ['medals'] });
    expect(problemTarget('(root)')).toEqual({ target: 'level', field: [] });
    expect(parsePath('a["odd key"][2]')).toEqual(['a', 'odd key', 2]);
    expect(parsePath('a..b')).toBeNull();
  });

  it('parseLevel’s own error lands on the element and field that are wrong', () => {
    const draft = levelWith(box(0), box(3), { ...box(6), size: [2, -1, 2] });
    const check = checkDraft(draft, 'edited.json');
    expect(check.ok).toBe(false);
    if (check.ok) return;
    expect(check.problem).toMatchObject({ target: 2, field: ['size', 1], path: 'elements[2].size[1]' });
    // A text typed into a number box: the error names that field.
    const typed = checkDraft(levelWith(box(0), { ...box(3), rotationY: 'abc' }), 'edited.json');
    expect(typed).toMatchObject({ ok: false, problem: { target: 1, field: ['rotationY'] } });
    // A cross-reference error (found after zod) maps the same way.
    const duplicate = checkDraft(
      levelWith(
        { type: 'checkpoint', id: 'cp-1', position: [0, 0, 0] },
        { type: 'checkpoint', id: 'cp-1', position: [0, 0, 4] },
      ),
      'edited.json',
    );
    expect(duplicate).toMatchObject({ ok: false, problem: { target: 1, field: ['id'] } });
  });
});

describe('the panel puts the problem on its field', () => {
  it('a tuple item, a nested field, and nothing on the other fields', () => {
    const rows = panelFields(
      fieldsOf('box'),
      { ...box(0), size: [2, -1, 2] },
      { field: ['size', 1], reason: 'too small' },
    );
    expect(rows.filter((r) => r.error).map((r) => [r.key, r.error, r.errorItem])).toEqual([
      ['size', 'too small', 1],
    ]);
    const gate = newElement(S, kindOf(S, 'gate')!, [0, 0, 0], newLevelDraft());
    const nested = panelFields(fieldsOf('gate'), gate, { field: ['trigger', 'blockId'], reason: 'required' });
    const trigger = nested.find((r) => r.key === 'trigger')!;
    expect(trigger.error).toBeUndefined();
    expect(trigger.children!.filter((r) => r.error).map((r) => r.path)).toEqual([['trigger', 'blockId']]);
  });
});

describe('changeTargets', () => {
  it('changes several targets at once and reverts them all', () => {
    const draft = levelWith(box(0), box(3));
    const command = changeTargets('move', [
      { target: 0, before: box(0), after: box(1) },
      { target: 'goal', before: getTarget(draft, 'goal')!, after: { position: [0, 1, 4], size: [3, 2, 2] } },
    ]);
    const after = command.apply(draft);
    expect(after.elements[0]).toEqual(box(1));
    expect(after.goal).toEqual({ position: [0, 1, 4], size: [3, 2, 2] });
    expect(command.revert(after)).toEqual(draft);
  });
});
