import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { LevelCatalog } from '../../../src/app/levelCatalog';

const level1 = readFileSync('levels/level-1.json', 'utf8');
const withId = (id: string) => JSON.stringify({ ...JSON.parse(level1), id, name: `Level ${id}` });

describe('LevelCatalog', () => {
  it('lists levels in numeric file order, which is the unlock order', () => {
    const catalog = new LevelCatalog({
      '/levels/level-10.json': withId('level-10'),
      '/levels/level-2.json': withId('level-2'),
      '/levels/level-1.json': withId('level-1'),
    });
    expect(catalog.entries.map((e) => e.id)).toEqual(['level-1', 'level-2', 'level-10']);
    expect(catalog.next('level-2')?.id).toBe('level-10');
    expect(catalog.next('level-10')).toBeUndefined();
  });

  it('keeps a broken file in the list, named by its file, with the file, JSON path and reason', () => {
    const catalog = new LevelCatalog({
      '/levels/level-1.json': withId('level-1'),
      '/levels/level-2.json': '{ "schemaVersion": 1, ',
      '/levels/level-3.json': JSON.stringify({ ...JSON.parse(level1), id: 'level-3', killHeight: 'low' }),
    });
    const [, invalidJson, wrongType] = catalog.entries;
    expect(invalidJson.id).toBe('level-2');
    expect(invalidJson.level).toBeUndefined();
    expect(invalidJson.error?.file).toBe('levels/level-2.json');
    expect(invalidJson.error?.reason).toMatch(/invalid JSON/);
    expect(wrongType.error?.path).toBe('killHeight');
    expect(wrongType.error?.reason.length).toBeGreaterThan(0);
  });

  it('by default holds every shipped level, all valid', () => {
    const catalog = new LevelCatalog();
    expect(catalog.entries.length).toBeGreaterThanOrEqual(4);
    for (const entry of catalog.entries) expect(entry.error?.message).toBeUndefined();
  });
});
