import { readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseLevel, type LevelData } from '../../../src/game/levels';
import { courseFootprints, coursePoints, distanceToCourse } from '../../../src/render/nature/courseBounds';
import { placeNature, SPECIES_SIZE, type PlacedTree } from '../../../src/render/nature/placement';

const levels: LevelData[] = readdirSync('levels')
  .filter((f) => f.endsWith('.json'))
  .map((f) => parseLevel(readFileSync(`levels/${f}`, 'utf8'), `levels/${f}`));

/** Directions around a course point (45° sectors) that hold an island tree within `radius` m. */
function sectorsWithTrees(p: [number, number, number], trees: readonly PlacedTree[], radius: number): number {
  const seen = new Set<number>();
  for (const t of trees) {
    if (t.below) continue;
    const dx = t.x - p[0];
    const dz = t.z - p[2];
    if (Math.hypot(dx, dz) > radius) continue;
    const angle = Math.atan2(dz, dx) + Math.PI; // 0..2π
    seen.add(Math.min(7, Math.floor(angle / (Math.PI / 4))));
  }
  return seen.size;
}

describe('nature placement (pure, seeded)', () => {
  it('has levels to check', () => expect(levels.length).toBeGreaterThanOrEqual(4));

  for (const level of levels) {
    it(`${level.id}: from every course point, island trees in all 8 directions within 60 m (full and few)`, () => {
      const points = coursePoints(courseFootprints(level), 2);
      const full = placeNature(level, { trees: 'full' });
      const few = placeNature(level, { trees: 'few' });
      let worstFull = 8;
      let worstFew = 8;
      let worstNear = 8;
      for (const p of points) {
        worstFull = Math.min(worstFull, sectorsWithTrees(p, full.trees, 60));
        worstFew = Math.min(worstFew, sectorsWithTrees(p, few.trees, 60));
        worstNear = Math.min(worstNear, sectorsWithTrees(p, full.trees, 30));
      }
      expect(points.length).toBeGreaterThan(20);
      expect(worstFull).toBe(8);
      expect(worstFew).toBe(8);
      // Nearer: within 30 m, at least 4 of the 8 directions (a long straight path has its ends open).
      expect(worstNear).toBeGreaterThanOrEqual(4);
    });

    it(`${level.id}: no tree crown within 9 m of the course unless its top is 3 m under the lowest course top`, () => {
      const footprints = courseFootprints(level);
      const lowestTop = Math.min(...footprints.map((f) => f.top));
      const plan = placeNature(level, { trees: 'full' });
      let intruders = 0;
      let nearestTall = Infinity;
      for (const t of plan.trees) {
        const size = SPECIES_SIZE[t.species];
        const top = t.y + size.height * t.scale;
        if (top < lowestTop - 3) continue;
        const gap = distanceToCourse(footprints, t.x, t.z) - size.crown * t.scale;
        nearestTall = Math.min(nearestTall, gap);
        if (gap < 9) intruders++;
      }
      expect(intruders).toBe(0);
      expect(nearestTall).toBeGreaterThanOrEqual(9);
      // Islands with trees exist, and the forest far below lies under the kill height.
      expect(plan.islands.length).toBeGreaterThan(20);
      expect(plan.groundY).toBeLessThan(level.killHeight);
    });
  }

  it('is seeded: the same seed gives the same plan, another seed another one; off is empty', () => {
    const level = levels[0];
    const a = placeNature(level, { seed: 7 });
    const b = placeNature(level, { seed: 7 });
    const c = placeNature(level, { seed: 8 });
    expect(b.trees).toEqual(a.trees);
    expect(c.trees).not.toEqual(a.trees);
    const off = placeNature(level, { trees: 'off' });
    expect(off.trees.length + off.islands.length + off.rocks.length + off.grass.length).toBe(0);
    const few = placeNature(level, { trees: 'few' });
    expect(few.trees.length).toBeLessThan(a.trees.length);
  });

  it('prints the counts per level', () => {
    for (const level of levels) {
      const full = placeNature(level, { trees: 'full' });
      const few = placeNature(level, { trees: 'few' });
      const island = full.trees.filter((t) => !t.below).length;
      console.log(
        `${level.id}: full ${full.trees.length} trees (${island} on islands), ${full.islands.length} islands, ` +
          `${full.rocks.length} rocks, ${full.grass.length} tufts; few ${few.trees.length} trees`,
      );
    }
  });
});
