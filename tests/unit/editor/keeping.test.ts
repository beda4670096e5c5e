import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { newLevelDraft, type DraftLevel } from '../../../src/editor/model/levelDraft';
import { exportFileName, exportText, importLevelText } from '../../../src/editor/model/levelFile';
import { CustomLevelStore, type KeyValueBackend } from '../../../src/editor/model/levelStore';
import {
  decodeShareFragment,
  encodeShareFragment,
  MAX_LEVEL_BYTES,
  ShareLinkError,
  toBase64Url,
} from '../../../src/editor/model/shareLink';

/** An in-memory IndexedDB stand-in; `failWrites` makes every write reject as a full disk would. */
class MemoryBackend implements KeyValueBackend {
  readonly map = new Map<string, unknown>();
  failWrites = false;
  get = async (key: string) => structuredClone(this.map.get(key));
  set = async (key: string, value: unknown) => {
    if (this.failWrites) throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
    this.map.set(key, structuredClone(value));
  };
  del = async (key: string) => void this.map.delete(key);
  values = async () => [...this.map.values()].map((v) => structuredClone(v));
}

const level3 = readFileSync('levels/level-3.json', 'utf8');

describe('share links', () => {
  it('a level goes into a #level= fragment and comes back the same; the link is smaller than the file', async () => {
    const level = JSON.parse(level3);
    const fragment = await encodeShareFragment(level);
    expect(fragment).toMatch(/^#level=[A-Za-z0-9_-]+$/);
    expect(JSON.parse(await decodeShareFragment(fragment))).toEqual(level);
    const text = JSON.stringify(level);
    console.log(`level-3: ${text.length} bytes of JSON → ${fragment.length} characters of link`);
    expect(fragment.length).toBeLessThan(text.length / 2);
  });

  it('a damaged or oversized link is refused with the reason', async () => {
    await expect(decodeShareFragment('#level=abc$')).rejects.toThrow(/base64url/);
    await expect(
      decodeShareFragment('#level=' + toBase64Url(new Uint8Array([0xff, 0xfe, 0x00]))),
    ).rejects.toThrow(ShareLinkError);
    await expect(decodeShareFragment('#other=x')).rejects.toThrow(/#level=/);
    // 2 MB of spaces deflate to a few kB; inflating stops at the limit.
    const bomb = new Uint8Array(2 * MAX_LEVEL_BYTES).fill(32);
    const packed = new Uint8Array(
      await new Response(
        new Blob([bomb]).stream().pipeThrough(new CompressionStream('deflate-raw')),
      ).arrayBuffer(),
    );
    expect(packed.length).toBeLessThan(10_000);
    await expect(decodeShareFragment('#level=' + toBase64Url(packed))).rejects.toThrow(/over 1000000 bytes/);
  });
});

describe('level files', () => {
  it('export then import gives the same level', () => {
    const draft: DraftLevel = {
      ...newLevelDraft('pond', 'Pond'),
      elements: [
        { type: 'box', position: [0, -0.25, 2], size: [3, 0.5, 8], rotationY: 0, surface: 'grass' },
        { type: 'water', position: [3, 0.5, 2], size: [1.5, 1, 1.5], spacing: 0.125, headroom: 1.5 },
      ],
    };
    expect(exportFileName(draft)).toBe('pond.json');
    const text = exportText(draft);
    const back = importLevelText(text, text.length, 'pond.json');
    expect(back).toEqual({ ok: true, draft });
  });

  it('refuses a file over 1 MB unread, and names file, field and reason for a broken one', () => {
    expect(importLevelText('{}', MAX_LEVEL_BYTES + 1, 'big.json')).toEqual({
      ok: false,
      message: 'big.json: 1000001 bytes is over the limit of 1000000 bytes (1 MB)',
    });
    const broken = JSON.stringify({ ...newLevelDraft(), timeOfDay: 30 });
    expect(importLevelText(broken, broken.length, 'broken.json')).toMatchObject({
      ok: false,
      message: expect.stringMatching(/^broken\.json: timeOfDay: /),
    });
    expect(importLevelText('{', 1, 'cut.json')).toMatchObject({
      ok: false,
      message: expect.stringMatching(/invalid JSON/),
    });
  });
});

describe('the local level store', () => {
  it('saves, lists by name and loads levels; a second save under the same id replaces the first', async () => {
    const backend = new MemoryBackend();
    const store = new CustomLevelStore(backend);
    expect(await store.save(newLevelDraft('b-level', 'Beta'), 1)).toEqual({ ok: true, key: 'b-level' });
    expect(await store.save(newLevelDraft('a-level', 'Alpha'), 2)).toEqual({ ok: true, key: 'a-level' });
    expect((await store.list()).map((l) => l.name)).toEqual(['Alpha', 'Beta']);
    await store.save({ ...newLevelDraft('b-level', 'Beta'), timeOfDay: 18 }, 3);
    const loaded = await store.load('b-level');
    expect(loaded).toMatchObject({ savedAt: 3, draft: { timeOfDay: 18 } });
    backend.map.set('junk', { not: 'a level' });
    expect((await store.list()).map((l) => l.key)).toEqual(['a-level', 'b-level']);
  });

  it('a failed write is reported, and what was saved before is still there', async () => {
    const backend = new MemoryBackend();
    const store = new CustomLevelStore(backend);
    const first = newLevelDraft('pond', 'Pond');
    await store.save(first, 1);
    backend.failWrites = true;
    const outcome = await store.save({ ...first, name: 'Pond, changed' }, 2);
    expect(outcome).toEqual({ ok: false, reason: 'The quota has been exceeded.' });
    expect(await store.load('pond')).toEqual({ key: 'pond', name: 'Pond', savedAt: 1, draft: first });
  });
});
