import { describe, expect, it } from 'vitest';
import { editorAction } from '../../../src/editor/model/editorKeys';
import {
  kindOf,
  LEVEL_EDITOR_SCHEMA,
  newLevelDraft,
  withSpawnAbove,
  type DraftLevel,
} from '../../../src/editor/model/levelDraft';
import { proxyBottom, proxyOf, restOn } from '../../../src/editor/model/proxyShapes';
import { checkDraft } from '../../../src/editor/model/validation';

const S = LEVEL_EDITOR_SCHEMA;
const fieldsOf = (type: string) => kindOf(S, type)!.fields;
const key = (
  code: string,
  mods: Partial<Record<'ctrlKey' | 'metaKey' | 'shiftKey' | 'altKey', boolean>> = {},
) => editorAction({ code, ctrlKey: false, metaKey: false, shiftKey: false, altKey: false, ...mods });

describe('what the editor draws, from the fields alone', () => {
  it('a box is a turned box, a ramp a slab along its segment, a checkpoint a sphere, a mover a box and its ghost', () => {
    const box = proxyOf(
      { type: 'box', position: [1, 2, 3], size: [2, 1, 4], rotationY: 90 },
      fieldsOf('box'),
    );
    expect(box.shapes).toEqual([
      { kind: 'box', centre: [1, 2, 3], size: [2, 1, 4], rotation: [0, Math.PI / 2, 0], ghost: false },
    ]);
    const ramp = proxyOf(
      { type: 'ramp', from: [0, 0, 0], to: [0, 3, 4], width: 2, thickness: 0.4 },
      fieldsOf('ramp'),
    );
    expect(ramp.shapes[0].centre).toEqual([0, 1.5, 2]);
    expect(ramp.shapes[0].size).toEqual([2, 0.4, 5]);
    // Rising toward +z: a negative pitch lifts local +z (Babylon's +x pitch dips it).
    expect(ramp.shapes[0].rotation[0]).toBeCloseTo(-Math.atan2(3, 4), 12);
    const cp = proxyOf(
      { type: 'checkpoint', id: 'cp-1', position: [0, 1, 0], radius: 1.2 },
      fieldsOf('checkpoint'),
    );
    expect(cp.shapes).toMatchObject([{ kind: 'sphere', size: [2.4, 2.4, 2.4] }]);
    const mover = proxyOf(
      { type: 'movingPlatform', id: 'm', from: [0, 0, 0], to: [6, 0, 0], size: [2, 0.5, 2], period: 4 },
      fieldsOf('movingPlatform'),
    );
    expect(mover.shapes.map((s) => [s.centre[0], s.ghost])).toEqual([
      [0, false],
      [6, true],
    ]);
    expect(mover.lines).toEqual([{ from: [0, 0, 0], to: [6, 0, 0] }]);
    // A gate's trigger is its ghost.
    const gate = proxyOf(
      {
        type: 'gate',
        id: 'g',
        position: [0, 1, 0],
        size: [4, 2, 0.5],
        trigger: { position: [0, 0.5, 3], size: [2, 1, 2], by: 'ball' },
      },
      fieldsOf('gate'),
    );
    expect(gate.shapes.map((s) => s.ghost)).toEqual([false, true]);
  });

  it('a new element rests on the surface it is placed on', () => {
    const box = restOn({ type: 'box', position: [0, 0, 0], size: [1, 3, 1] }, fieldsOf('box'), 2);
    expect(box.position).toEqual([0, 3.5, 0]);
    expect(proxyBottom(proxyOf(box, fieldsOf('box')))).toBe(2);
  });

  it('a play-test from the selection starts the ball just above it, and the level still loads', () => {
    const draft: DraftLevel = {
      ...newLevelDraft(),
      elements: [{ type: 'box', position: [4, 1, 6], size: [2, 2, 2], rotationY: 0, surface: 'stone' }],
    };
    const moved = withSpawnAbove(S, draft, 0)!;
    expect(moved.spawn).toEqual({ position: [4, 2.6, 6], material: 'wood', heading: 0 });
    expect(draft.spawn).toEqual(newLevelDraft().spawn);
    expect(checkDraft(moved, 'here.json').ok).toBe(true);
    expect(withSpawnAbove(S, draft, 'level')).toBeNull();
  });
});

describe('keyboard shortcuts', () => {
  it('maps the documented keys', () => {
    expect(key('KeyZ', { ctrlKey: true })).toEqual({ kind: 'undo' });
    expect(key('KeyZ', { metaKey: true, shiftKey: true })).toEqual({ kind: 'redo' });
    expect(key('KeyY', { ctrlKey: true })).toEqual({ kind: 'redo' });
    expect(key('KeyC', { ctrlKey: true })).toEqual({ kind: 'copy' });
    expect(key('KeyC')).toEqual({ kind: 'toggleCamera' });
    expect(key('KeyV', { ctrlKey: true })).toEqual({ kind: 'paste' });
    expect(key('Delete')).toEqual({ kind: 'delete' });
    expect(key('KeyP', { shiftKey: true })).toEqual({ kind: 'play', fromSelection: true });
    expect(key('ArrowUp')).toEqual({ kind: 'nudge', steps: [0, 0, 1] });
    expect(key('PageDown')).toEqual({ kind: 'nudge', steps: [0, -1, 0] });
    expect(key('KeyR', { shiftKey: true })).toEqual({ kind: 'rotate', steps: -1 });
    expect(key('BracketRight', { shiftKey: true })).toEqual({ kind: 'resize', axis: 'vertical', steps: 1 });
    expect(key('KeyQ')).toBeNull();
    expect(key('KeyG', { altKey: true })).toBeNull();
  });
});
