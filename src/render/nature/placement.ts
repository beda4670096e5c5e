import type { LevelData } from '../../game/levels';
import {
  courseFootprints,
  coursePoints,
  courseTopNear,
  distanceToCourse,
  type Footprint,
} from './courseBounds';
import { hashString, mulberry32 } from '../../core/random';

export type TreeDensity = 'off' | 'few' | 'full';
export const TREE_SPECIES = ['conifer', 'broadleaf', 'birch'] as const;
export type TreeSpecies = (typeof TREE_SPECIES)[number];

/** Height and crown radius of each species at scale 1, m (treeGeometry.ts builds them to these). */
export const SPECIES_SIZE: Record<TreeSpecies, { height: number; crown: number }> = {
  conifer: { height: 9.5, crown: 2.8 },
  broadleaf: { height: 7.8, crown: 4.6 },
  birch: { height: 8.4, crown: 2.5 },
};

export interface PlacedTree {
  species: TreeSpecies;
  x: number;
  y: number;
  z: number;
  scale: number;
  /** Rotation about y, radians. */
  yaw: number;
  /** On the ground far below (true) or on a floating island around the course. */
  below: boolean;
}

export interface PlacedIsland {
  x: number;
  /** The grassy top. */
  y: number;
  z: number;
  radius: number;
  /** Depth of the rocky underside, m. */
  depth: number;
  yaw: number;
}

export interface PlacedProp {
  x: number;
  y: number;
  z: number;
  scale: number;
  yaw: number;
}

export interface NaturePlan {
  trees: PlacedTree[];
  islands: PlacedIsland[];
  rocks: PlacedProp[];
  grass: PlacedProp[];
  /** The ground far below the course, y. */
  groundY: number;
  /** Centre and radius of the ground disc. */
  ground: { x: number; z: number; radius: number };
}

export interface PlacementOptions {
  trees?: TreeDensity;
  /** Default: a hash of the level id. */
  seed?: number;
  /**
   * No tree crown comes nearer the course than this, horizontally, unless its top is below the
   * course (m). The follow camera sits 8 m behind the ball: 9 m keeps every tree off the line
   * from the camera to the ball.
   */
  clearance?: number;
}

/** Width of the ring of islands around the clearance, m. */
const RING = 24;
/** Spacing of the islands' jittered grid, m, per density. */
const ISLAND_SPACING: Record<Exclude<TreeDensity, 'off'>, number> = { few: 11, full: 6.5 };
/** Trees per island, per density. */
const TREES_PER_ISLAND: Record<Exclude<TreeDensity, 'off'>, [number, number]> = {
  few: [1, 2],
  full: [2, 4],
};
/** How far below the lowest course top the ground lies, m. */
const GROUND_DROP = 38;
/** Tall things must stay this far below the course top when inside the clearance, m. */
const BELOW_MARGIN = 3;

interface Bounds {
  minX: number;
  maxX: number;
  minZ: number;
  maxZ: number;
  lowestTop: number;
}

function boundsOf(footprints: readonly Footprint[]): Bounds {
  const b = { minX: Infinity, maxX: -Infinity, minZ: Infinity, maxZ: -Infinity, lowestTop: Infinity };
  for (const f of footprints) {
    b.minX = Math.min(b.minX, f.minX);
    b.maxX = Math.max(b.maxX, f.maxX);
    b.minZ = Math.min(b.minZ, f.minZ);
    b.maxZ = Math.max(b.maxZ, f.maxZ);
    b.lowestTop = Math.min(b.lowestTop, f.top);
  }
  return b;
}

function pickSpecies(random: () => number): TreeSpecies {
  return TREE_SPECIES[Math.min(TREE_SPECIES.length - 1, Math.floor(random() * TREE_SPECIES.length))];
}

/**
 * Where the nature of a level goes, from its course alone (pure, seeded, tested in Node):
 * floating islands on a jittered grid in a ring from `clearance` to `clearance + 24` m around the
 * course's footprint, each with trees, rocks and grass; a few smaller islands below the course
 * (nothing on them reaches its height); and a forested ground far below. No tree crown enters the
 * clearance unless its top stays `BELOW_MARGIN` m under the lowest course top, so nothing tall
 * stands between the follow camera and the ball.
 */
export function placeNature(level: LevelData, options: PlacementOptions = {}): NaturePlan {
  const density = options.trees ?? 'full';
  const clearance = options.clearance ?? 9;
  const random = mulberry32(options.seed ?? hashString(level.id));
  const footprints = courseFootprints(level);
  const b = boundsOf(footprints);
  const groundY = Math.min(b.lowestTop - GROUND_DROP, level.killHeight - 20);
  const outer = clearance + RING;
  const ground = {
    x: (b.minX + b.maxX) / 2,
    z: (b.minZ + b.maxZ) / 2,
    radius: Math.hypot(b.maxX - b.minX, b.maxZ - b.minZ) / 2 + outer + 30,
  };
  const plan: NaturePlan = { trees: [], islands: [], rocks: [], grass: [], groundY, ground };
  if (density === 'off') return plan;

  const spacing = ISLAND_SPACING[density];
  const [fewest, most] = TREES_PER_ISLAND[density];
  for (let gx = b.minX - outer; gx <= b.maxX + outer; gx += spacing)
    for (let gz = b.minZ - outer; gz <= b.maxZ + outer; gz += spacing) {
      const x = gx + (random() - 0.5) * spacing * 0.8;
      const z = gz + (random() - 0.5) * spacing * 0.8;
      const d = distanceToCourse(footprints, x, z);
      const roll = random();
      if (d >= clearance && d <= outer) addIsland(plan, footprints, x, z, d, clearance, random, fewest, most);
      else if (d >= 3 && d < clearance && roll < 0.35) addLowIsland(plan, x, z, b.lowestTop, random);
    }
  fillGaps(plan, footprints, clearance, outer, random, fewest, most);
  // The forest far below: anywhere under and around the course, scattered.
  const groundSpacing = density === 'full' ? 14 : 22;
  const r = ground.radius - 20;
  for (let gx = -r; gx <= r; gx += groundSpacing)
    for (let gz = -r; gz <= r; gz += groundSpacing) {
      if (gx * gx + gz * gz > r * r) continue;
      const x = ground.x + gx + (random() - 0.5) * groundSpacing;
      const z = ground.z + gz + (random() - 0.5) * groundSpacing;
      plan.trees.push({
        species: pickSpecies(random),
        x,
        y: groundY,
        z,
        scale: 1 + random() * 0.6,
        yaw: random() * Math.PI * 2,
        below: true,
      });
      if (random() < 0.3)
        plan.rocks.push({ x: x + 3, y: groundY, z: z - 2, scale: 1 + random() * 2, yaw: random() * 6.3 });
    }
  return plan;
}

/** How far around a course point every direction should show an island tree, m. */
const VIEW_RADIUS = 60;

/**
 * The jittered grid leaves a direction bare now and then (a sparse grid, crowns that do not fit
 * the clearance): from every course point, each of the 8 directions (45° sectors) gets an island
 * within VIEW_RADIUS (its trees' crowns outside the clearance). Only bare directions get one, so
 * a layout without gaps is unchanged.
 */
function fillGaps(
  plan: NaturePlan,
  footprints: readonly Footprint[],
  clearance: number,
  outer: number,
  random: () => number,
  fewest: number,
  most: number,
): void {
  const sector = Math.PI / 4;
  const sectorOf = (dx: number, dz: number): number =>
    Math.min(7, Math.floor((Math.atan2(dz, dx) + Math.PI) / sector));
  const covers = (t: PlacedTree, px: number, pz: number, s: number): boolean =>
    !t.below && Math.hypot(t.x - px, t.z - pz) <= VIEW_RADIUS && sectorOf(t.x - px, t.z - pz) === s;
  for (const [px, , pz] of coursePoints(footprints, 2)) {
    for (let s = 0; s < 8; s++) {
      if (plan.trees.some((t) => covers(t, px, pz, s))) continue;
      // Spots in the sector, farthest from the course first (there every crown fits), at most 4 tried.
      const spots: { x: number; z: number; d: number }[] = [];
      for (let r = 12; r <= VIEW_RADIUS - 4; r += 2)
        for (const offset of [0, 0.2, -0.2, 0.4, -0.4]) {
          const a = -Math.PI + (s + 0.5) * sector + offset;
          const x = px + Math.cos(a) * r;
          const z = pz + Math.sin(a) * r;
          const d = distanceToCourse(footprints, x, z);
          if (d >= clearance + 2 && d <= outer) spots.push({ x, z, d });
        }
      spots.sort((p, q) => q.d - p.d);
      for (const spot of spots.slice(0, 4)) {
        const before = plan.trees.length;
        addIsland(plan, footprints, spot.x, spot.z, spot.d, clearance, random, Math.max(2, fewest), most);
        if (plan.trees.slice(before).some((t) => covers(t, px, pz, s))) break;
      }
    }
  }
}

function addIsland(
  plan: NaturePlan,
  footprints: readonly Footprint[],
  x: number,
  z: number,
  distance: number,
  clearance: number,
  random: () => number,
  fewest: number,
  most: number,
): void {
  const near = courseTopNear(footprints, x, z, distance + 2) ?? 0;
  const radius = 2.5 + random() * 2;
  const y = near - 2.5 - random() * 8;
  plan.islands.push({ x, y, z, radius, depth: radius * (1.2 + random() * 0.8), yaw: random() * Math.PI * 2 });
  const count = fewest + Math.floor(random() * (most - fewest + 1));
  for (let i = 0; i < count; i++) {
    const species = pickSpecies(random);
    const scale = 0.8 + random() * 0.5;
    const a = random() * Math.PI * 2;
    const r = random() * radius * 0.6;
    const tx = x + Math.cos(a) * r;
    const tz = z + Math.sin(a) * r;
    // The crown must stay out of the clearance: shrink it, or leave the tree out.
    const room = distanceToCourse(footprints, tx, tz) - clearance;
    const crown = SPECIES_SIZE[species].crown * scale;
    if (room < crown) continue;
    plan.trees.push({ species, x: tx, y, z: tz, scale, yaw: random() * Math.PI * 2, below: false });
  }
  const rocks = Math.floor(random() * 3);
  for (let i = 0; i < rocks; i++) {
    const a = random() * Math.PI * 2;
    const r = radius * (0.5 + random() * 0.4);
    plan.rocks.push({
      x: x + Math.cos(a) * r,
      y,
      z: z + Math.sin(a) * r,
      scale: 0.3 + random() * 0.5,
      yaw: random() * 6.3,
    });
  }
  const tufts = 4 + Math.floor(random() * 5);
  for (let i = 0; i < tufts; i++) {
    const a = random() * Math.PI * 2;
    const r = radius * Math.sqrt(random()) * 0.85;
    plan.grass.push({
      x: x + Math.cos(a) * r,
      y,
      z: z + Math.sin(a) * r,
      scale: 0.7 + random() * 0.6,
      yaw: random() * 6.3,
    });
  }
}

/** A small island under the course's height inside the clearance: rocks and low trees only. */
function addLowIsland(plan: NaturePlan, x: number, z: number, lowestTop: number, random: () => number): void {
  const radius = 1.5 + random() * 1.5;
  const y = lowestTop - 16 - random() * 8;
  plan.islands.push({ x, y, z, radius, depth: radius * 1.5, yaw: random() * Math.PI * 2 });
  const species = pickSpecies(random);
  const scale = 0.6 + random() * 0.3;
  // Its top stays under the course (checked, not assumed): the ball and camera never meet it.
  if (y + SPECIES_SIZE[species].height * scale < lowestTop - BELOW_MARGIN)
    plan.trees.push({ species, x, y, z, scale, yaw: random() * Math.PI * 2, below: true });
  plan.rocks.push({ x: x + radius * 0.4, y, z, scale: 0.4 + random() * 0.4, yaw: random() * 6.3 });
}
