/**
 * A level in a link, so that sharing needs no server: the level's JSON text, compressed with the
 * browser's own CompressionStream ('deflate-raw', RFC 1951) and written as base64url (RFC 4648 §5,
 * no padding) in the URL's fragment: `#level=<data>`. The fragment never reaches a server.
 * Opening a link inflates at most MAX_LEVEL_BYTES, so a crafted link cannot fill the memory.
 */
export const SHARE_PREFIX = '#level=';
/** The largest level text the editor takes in, from a file or a link: 1 MB. */
export const MAX_LEVEL_BYTES = 1_000_000;

export class ShareLinkError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'ShareLinkError';
  }
}

async function pipe(
  bytes: Uint8Array,
  transform: CompressionStream | DecompressionStream,
  limit: number,
): Promise<Uint8Array> {
  const stream = new Blob([bytes as BlobPart]).stream().pipeThrough(transform);
  const reader = stream.getReader();
  const chunks: Uint8Array[] = [];
  let total = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    total += value.byteLength;
    if (total > limit) {
      await reader.cancel();
      throw new ShareLinkError(`the level in the link is over ${limit} bytes`);
    }
    chunks.push(value);
  }
  const out = new Uint8Array(total);
  let offset = 0;
  for (const chunk of chunks) {
    out.set(chunk, offset);
    offset += chunk.byteLength;
  }
  return out;
}

export function toBase64Url(bytes: Uint8Array): string {
  let binary = '';
  for (let i = 0; i < bytes.length; i += 0x8000)
    binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

export function fromBase64Url(text: string): Uint8Array {
  if (!/^[A-Za-z0-9_-]*$/.test(text)) throw new ShareLinkError('the link holds characters outside base64url');
  const base64 = text.replace(/-/g, '+').replace(/_/g, '/');
  let binary: string;
  try {
    binary = atob(base64 + '='.repeat((4 - (base64.length % 4)) % 4));
  } catch {
    throw new ShareLinkError('the link is not valid base64url');
  }
  return Uint8Array.from(binary, (c) => c.charCodeAt(0));
}

/** The fragment (`#level=…`) for a level value. */
export async function encodeShareFragment(level: unknown): Promise<string> {
  const text = new TextEncoder().encode(JSON.stringify(level));
  if (text.byteLength > MAX_LEVEL_BYTES)
    throw new ShareLinkError(
      `the level is ${text.byteLength} bytes; a link holds at most ${MAX_LEVEL_BYTES}`,
    );
  const packed = await pipe(text, new CompressionStream('deflate-raw'), Infinity);
  return SHARE_PREFIX + toBase64Url(packed);
}

/** Whether a URL's fragment carries a level. */
export function isShareFragment(hash: string): boolean {
  return hash.startsWith(SHARE_PREFIX);
}

/**
 * The level's JSON text from a fragment made by encodeShareFragment. Throws a ShareLinkError
 * naming what is wrong (not base64url, not deflate-raw, too large); the text itself is for
 * parseLevel to judge.
 */
export async function decodeShareFragment(hash: string): Promise<string> {
  if (!isShareFragment(hash)) throw new ShareLinkError(`expected a fragment starting "${SHARE_PREFIX}"`);
  const bytes = fromBase64Url(hash.slice(SHARE_PREFIX.length));
  let inflated: Uint8Array;
  try {
    inflated = await pipe(bytes, new DecompressionStream('deflate-raw'), MAX_LEVEL_BYTES);
  } catch (error) {
    if (error instanceof ShareLinkError) throw error;
    throw new ShareLinkError(`the link's data does not inflate (${(error as Error).message})`);
  }
  try {
    return new TextDecoder('utf-8', { fatal: true }).decode(inflated);
  } catch {
    throw new ShareLinkError('the link does not hold UTF-8 text');
  }
}
