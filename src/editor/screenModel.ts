import type { EditorDocument } from './model/editorDocument';
import { getTarget, type TargetId } from './model/levelDraft';
import { panelFields } from './model/panelModel';
import { proxyOf, type Proxy } from './model/proxyShapes';
import type { EditorScreenModel } from './editorScreen';
import type { CameraMode } from './model/cameraPose';
import type { ProxyState } from './editorView';

/** Every target the editor shows: the start, the goal, then the elements by index. */
function targetsOf(doc: EditorDocument): { id: TargetId; type: string }[] {
  return [
    { id: 'spawn', type: 'spawn' },
    { id: 'goal', type: 'goal' },
    ...doc.draft.elements.map((e, i) => ({ id: i as TargetId, type: String(e[doc.schema.discriminator]) })),
  ];
}

/** What the view draws: each target's stand-in, whether it is selected, whether it has the problem. */
export function viewTargets(
  doc: EditorDocument,
): { id: TargetId; type: string; surface?: string; proxy: Proxy; state: ProxyState }[] {
  const problem = doc.check.ok ? null : doc.check.problem;
  const selected = new Set(doc.selection.map(String));
  return targetsOf(doc).map(({ id, type }) => {
    const value = getTarget(doc.draft, id) ?? {};
    return {
      id,
      type,
      surface: typeof value.surface === 'string' ? value.surface : undefined,
      proxy: proxyOf(value, doc.fieldsOf(id)),
      state: { selected: selected.has(String(id)), error: problem?.target === id },
    };
  });
}

/** The screen's model: the list, the panel of the one selected target (or the level), the status line. */
export function screenModelOf(
  doc: EditorDocument,
  extra: {
    camera: CameraMode;
    shareLink: string | null;
    openList: { source: string; label: string }[] | null;
  },
): EditorScreenModel {
  const draft = doc.draft;
  const problem = doc.check.ok ? null : doc.check.problem;
  const selection = doc.selection;
  const single = selection.length === 1 ? selection[0] : selection.length === 0 ? 'level' : null;
  const targets = targetsOf(doc);
  const label = (id: TargetId, type: string): string => {
    if (id === 'spawn') return 'Start';
    if (id === 'goal') return 'Goal';
    const element = draft.elements[id as number];
    return `${id} · ${type}${typeof element?.id === 'string' ? ` ${element.id}` : ''}`;
  };
  const value = single === null ? undefined : getTarget(draft, single);
  const ownProblem = problem && single !== null && problem.target === single ? problem : undefined;
  return {
    kinds: doc.schema.kinds.map((k) => k.type),
    placing: doc.placing,
    outline: targets.map(({ id, type }) => ({
      id,
      label: label(id, type),
      selected: selection.includes(id),
      error: problem?.target === id,
    })),
    panelTitle:
      single === null
        ? `${selection.length} selected`
        : single === 'level'
          ? 'Level'
          : label(single, targets.find((t) => t.id === single)?.type ?? ''),
    panelTarget: String(single),
    rows: single !== null && value ? panelFields(doc.fieldsOf(single), value, ownProblem) : null,
    panelNote:
      single === null
        ? 'Arrows move, R turns, [ ] resize, Delete deletes them all.'
        : ownProblem && ownProblem.field.length === 0
          ? ownProblem.reason
          : '',
    problem: problem ? `${problem.path}: ${problem.reason}` : null,
    message: doc.message,
    canUndo: doc.history.canUndo,
    canRedo: doc.history.canRedo,
    grid: doc.grid,
    camera: extra.camera,
    dirty: doc.dirty,
    shareLink: extra.shareLink,
    openList: extra.openList,
  };
}
