import { readdirSync, readFileSync } from 'node:fs';

/**
 * Level ids shipped in levels/, in unlock order (file-name order, as the game sorts them). No
 * vitest import, so tools (npm run screenshots) use it too.
 */
export function shippedLevelIds(): string[] {
  return readdirSync('levels')
    .filter((f) => f.endsWith('.json'))
    .sort((a, b) => a.localeCompare(b, 'en', { numeric: true }))
    .map((f) => (JSON.parse(readFileSync(`levels/${f}`, 'utf8')) as { id: string }).id);
}
