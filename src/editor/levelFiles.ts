import type { DraftLevel } from './model/levelDraft';
import { exportFileName, exportText, importLevelText, type ImportOutcome } from './model/levelFile';
import { encodeShareFragment, MAX_LEVEL_BYTES } from './model/shareLink';

/** Downloads the draft as `<id>.json`; returns the file's name. */
export function downloadLevel(draft: DraftLevel): string {
  const url = URL.createObjectURL(new Blob([exportText(draft)], { type: 'application/json' }));
  const link = document.createElement('a');
  link.href = url;
  link.download = exportFileName(draft);
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
  return link.download;
}

/** A chosen file through the size check (over 1 MB it is not read) and parseLevel. */
export async function readLevelFile(file: File): Promise<ImportOutcome> {
  const text = file.size > MAX_LEVEL_BYTES ? '' : await file.text();
  return importLevelText(text, file.size, file.name);
}

/** This page's address with the level in its fragment (no query: a link for players, not tests). */
export async function shareUrl(draft: DraftLevel): Promise<string> {
  return `${location.origin}${location.pathname}${await encodeShareFragment(draft)}`;
}
