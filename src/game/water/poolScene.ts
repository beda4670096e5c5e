import { parseScene, type SceneDescription } from '../../fluid/scene';
import type { Obstacle } from '../../fluid/sceneSchema';
import { orientedBoxCorners } from '../../fluid/geometry';
import { defaultSmoothingRadius } from '../../fluid/params';
import { submergedShare } from './addedMass';
import { elementsOfType, type ElementOf, type LevelData, type LevelElement } from '../levels/levelSchema';
import {
  floatingBodies,
  MAX_FLOATING_BODIES,
  movingSolids,
  type MovingSolid,
} from '../levels/floatingBodies';
import { BALL_MATERIALS } from '../rules/materials';
import { GRAVITY, WATER_DENSITY } from '../../core/constants';
import { strictlyInsideBox, type Box } from '../../core/box';
import type { Quality } from '../../core/quality';
import type { Vec3 } from '../../core/vec';
import { yawQuat } from '../../core/quat';

/**
 * Level → fluid: each `water` element becomes one SPH scene (the engine's scene format), with
 * the level geometry that enters it as obstacles, the geysers standing in it as emitters and the
 * ball as body 0. Pure: no solver, no Babylon; GameSimulation builds the solvers from these.
 */

/** Spacing factor per quality: low has about half the particles of medium (1.25³ ≈ 2), high about twice. */
export const QUALITY_SPACING_SCALE: Readonly<Record<Quality, number>> = {
  low: 1.25,
  medium: 1,
  high: 0.8,
};

/** Particles a pool without its own `spacing` may hold at medium quality. */
export const DEFAULT_POOL_BUDGET = 32_768;

/**
 * The finest default spacing, m: the ball's radius (0.5 m) is then 5 spacings, the size at which
 * buoyancy comes out of the pressure sum within a few per cent (tests/unit/fluid/archimedes).
 */
export const FINEST_DEFAULT_SPACING = 0.1;

/** Ball body index in every pool scene; the level's floatingBodies (push boxes, planks) follow it, in level order. */
export const BALL_BODY = 0;

/**
 * Bodies a pool couples (the GPU solver's limit, MAX_GPU_BODIES): the ball and up to 15 push boxes
 * and floating planks.
 */
export const MAX_POOL_BODIES = MAX_FLOATING_BODIES + 1;

export interface PoolScene {
  /** The water element's id, else `water-<index among water elements>`. */
  id: string;
  /** Index of the element in level.elements. */
  elementIndex: number;
  /** The water box (its top is the nominal surface). */
  water: Box;
  scene: SceneDescription;
  /** Index in level.elements of the geyser behind each of scene.emitters. */
  geyserElements: number[];
  /** What each of scene.bodies is: 'ball', the floaters' ids, then the moving platforms' and gates' in water. */
  bodyIds: string[];
  /** Where each body waits while it is away from the pool: high in the headroom, clear of the water. */
  parked: Vec3[];
  /**
   * The floaters (body indices) that start in this pool's water, a bridge's planks or a raft: the
   * pool settles with them in it, damping them too (fluidPool's PoolRelaxation).
   */
  residents: number[];
}

/**
 * A pool's resolution: a quality preset, or a factor on medium's spacing (`auto` quality's choice,
 * autoQuality.ts).
 */
export type WaterResolution = Quality | { spacingScale: number };

/** Spacing at medium quality (the element's own, else the finest that keeps it within the budget), scaled. */
export function poolSpacing(water: ElementOf<'water'>, quality: WaterResolution = 'medium'): number {
  const scale = typeof quality === 'string' ? QUALITY_SPACING_SCALE[quality] : quality.spacingScale;
  return (water.spacing ?? budgetSpacing(water.size)) * scale;
}

/** The finest spacing (≥ FINEST_DEFAULT_SPACING) whose lattice in a box of `size` fits the budget. */
function budgetSpacing(size: readonly number[]): number {
  const lattice = (d: number) => size.reduce((n, s) => n * Math.round(s / d), 1);
  let d = Math.max(FINEST_DEFAULT_SPACING, Math.cbrt((size[0] * size[1] * size[2]) / DEFAULT_POOL_BUDGET));
  // Whole layers per side can round the count above V/d³.
  while (lattice(d) > DEFAULT_POOL_BUDGET) d *= 1.005;
  return d;
}

function waterBox(w: ElementOf<'water'>): Box {
  const half = w.size.map((s) => s / 2);
  return {
    min: [w.position[0] - half[0], w.position[1] - half[1], w.position[2] - half[2]],
    max: [w.position[0] + half[0], w.position[1] + half[1], w.position[2] + half[2]],
  };
}

/** The box around `points`, grown by `pad` on every side, or by `half` per axis. */
function boundsOf(points: readonly Vec3[], pad = 0, half: Vec3 = [pad, pad, pad]): Box {
  const min: Vec3 = [Infinity, Infinity, Infinity];
  const max: Vec3 = [-Infinity, -Infinity, -Infinity];
  for (const p of points)
    for (let a = 0; a < 3; a++) {
      min[a] = Math.min(min[a], p[a] - half[a]);
      max[a] = Math.max(max[a], p[a] + half[a]);
    }
  return { min, max };
}

/** Whether two boxes share volume (touching faces do not count). */
function overlaps(a: Box, b: Box, tolerance: number): boolean {
  for (let k = 0; k < 3; k++)
    if (a.max[k] <= b.min[k] + tolerance || a.min[k] >= b.max[k] - tolerance) return false;
  return true;
}

function clip(b: Box, to: Box): Box {
  return {
    min: [0, 1, 2].map((a) => Math.max(b.min[a], to.min[a])) as Vec3,
    max: [0, 1, 2].map((a) => Math.min(b.max[a], to.max[a])) as Vec3,
  };
}

/** A segment the fluid's ramps cannot take (they lean along their line): as the scene format judges it. */
function vertical(from: Vec3, to: Vec3): boolean {
  return Math.abs(to[1] - from[1]) >= Math.hypot(to[0] - from[0], to[1] - from[1], to[2] - from[2]);
}

/** An upright box over (x, z) from `lo` to `hi`, as tall as the segment from `e.from` to `e.to`. */
function aligned(lo: [number, number], hi: [number, number], e: { from: Vec3; to: Vec3 }) {
  const box: Box = {
    min: [lo[0], Math.min(e.from[1], e.to[1]), lo[1]],
    max: [hi[0], Math.max(e.from[1], e.to[1]), hi[1]],
  };
  return { obstacle: box, bounds: box };
}

/**
 * A static level element as fluid obstacles with a bounding box, or null when it is not solid
 * geometry. Cylinders become the upright box of the same cross-section area (the engine samples
 * boxes and slabs); rails become slabs 2·radius across whose top runs one radius above the axis.
 */
function obstacleOf(e: LevelElement): { obstacle: Obstacle; bounds: Box } | null {
  switch (e.type) {
    case 'box': {
      const half = e.size.map((s) => s / 2) as Vec3;
      // The engine's own yaw (yawQuat), which Babylon's RotationYawPitchRoll matches.
      const bounds = boundsOf(
        orientedBoxCorners({ center: [...e.position], halfSize: half, rotation: yawQuat(e.rotationY) }),
      );
      if (e.rotationY % 360 === 0) return { obstacle: { min: bounds.min, max: bounds.max }, bounds };
      return { obstacle: { center: [...e.position], size: [...e.size], rotation: e.rotationY }, bounds };
    }
    case 'ramp': {
      const bounds = boundsOf([e.from, e.to], Math.max(e.width, e.thickness));
      // Upright, as the game builds it (poseAlong): thickness along −x from the line, width along z.
      if (vertical(e.from, e.to))
        return aligned(
          [e.from[0] - e.thickness, e.from[2] - e.width / 2],
          [e.from[0], e.from[2] + e.width / 2],
          e,
        );
      return {
        obstacle: { shape: 'ramp', from: [...e.from], to: [...e.to], width: e.width, thickness: e.thickness },
        bounds,
      };
    }
    case 'rail': {
      const up = (p: Vec3): Vec3 => [p[0], p[1] + e.radius, p[2]];
      const bounds = boundsOf([e.from, e.to], e.radius);
      if (vertical(e.from, e.to))
        return aligned(
          [e.from[0] - e.radius, e.from[2] - e.radius],
          [e.from[0] + e.radius, e.from[2] + e.radius],
          e,
        );
      return {
        obstacle: {
          shape: 'ramp',
          from: up(e.from),
          to: up(e.to),
          width: 2 * e.radius,
          thickness: 2 * e.radius,
        },
        bounds,
      };
    }
    case 'cylinder': {
      const side = e.radius * Math.sqrt(Math.PI);
      const half: Vec3 = [side / 2, e.height / 2, side / 2];
      const bounds = boundsOf([e.position], 0, half);
      return { obstacle: { min: bounds.min, max: bounds.max }, bounds };
    }
    default:
      return null;
  }
}

/**
 * The geyser's nozzle, one and a half spacings above the pool floor where its base is lower, and
 * the jet speed that would lift water `height` above it in free flight, √(2·g·height).
 */
function emitterOf(g: ElementOf<'geyser'>, water: Box, d: number, sink: Box) {
  return {
    // Never above the water's top, which a shallow pool's 1.5 spacings can pass (the scene needs it inside).
    position: [
      g.position[0],
      Math.min(water.max[1], Math.max(g.position[1], water.min[1] + 1.5 * d)),
      g.position[2],
    ] as Vec3,
    direction: [0, 1, 0] as Vec3,
    radius: g.radius,
    speed: Math.sqrt(2 * GRAVITY * g.height),
    ...(g.period !== undefined ? { period: g.period, duty: g.duty ?? 0.5 } : {}),
    sink,
  };
}

/** How far around a geyser's nozzle its jet draws water from: this many nozzle radii, and at least SINK_MIN_HALF_WIDTH. */
const SINK_RADII = 3;
const SINK_MIN_HALF_WIDTH = 1.5;

/**
 * Where a geyser's jet draws its water from: the lower half of the pool around its own foot, as a
 * pump sucks in what its fountain rains back. A jet moves A·v of water a second (about 8 m³/s for
 * level 3's 0.6 m nozzle at √(2·g·2.5 m) = 7 m/s); drawn from farther away, that much current
 * would run the length of the pool.
 */
function sinkFor(nozzle: Vec3, radius: number, water: Box): Box {
  const half = Math.max(SINK_RADII * radius, SINK_MIN_HALF_WIDTH);
  return {
    min: [Math.max(water.min[0], nozzle[0] - half), water.min[1], Math.max(water.min[2], nozzle[2] - half)],
    max: [
      Math.min(water.max[0], nozzle[0] + half),
      0.5 * (water.min[1] + water.max[1]),
      Math.min(water.max[2], nozzle[2] + half),
    ],
  };
}

/** A geyser belongs to a pool when its base is inside the water's footprint, below the surface and at most a metre under the floor. */
function geyserInPool(g: ElementOf<'geyser'>, water: Box): boolean {
  const [x, y, z] = g.position;
  const inFootprint = x > water.min[0] && x < water.max[0] && z > water.min[2] && z < water.max[2];
  return inFootprint && y < water.max[1] && y > water.min[1] - 1;
}

/**
 * The SPH scene of every pool in the level, at the given quality. The domain is the water box
 * with `headroom` above it and an open top (splashes leave and are recycled); the other five
 * faces are walls, where level geometry usually stands too. Static geometry that shares volume
 * with the domain (boxes, ramps, rails, cylinders) is clipped to the domain plus two smoothing
 * radii where it is axis-aligned, and becomes an obstacle. Moving platforms and gates whose motion
 * reaches into the pool are bodies moved by their script (movingSolidsInWater); collapsing bridges
 * are not part of the water yet.
 */
export function poolScenes(
  level: LevelData,
  quality: WaterResolution = 'medium',
  /** Where the bodies are when the pool starts (default: the spawn and the push boxes' homes). */
  bodiesAt?: readonly Vec3[],
  /** At most this many particles per pool (coarser spacing where needed): the CPU worker's budget. */
  maxParticles = Infinity,
  /** Every pool's spacing times this: the particle budget's scale-down (particleBudget.ts). */
  spacingScale = 1,
  /**
   * Pool k holds at least keepParticles[k] particles (a rebuild at the same spacing: the water it
   * had, standing higher around the bodies sunk in it, SceneDescription.fillTo); absent or 0 (a
   * pool that had no water), the boxes as they are.
   */
  keepParticles: readonly (number | undefined)[] = [],
): PoolScene[] {
  const pools: PoolScene[] = [];
  // The same bodies in every pool (parked where they are away): the ball, then the floaters, then
  // the moving platforms and gates whose motion reaches into a pool.
  const floaters = floatingBodies(level);
  const solids = movingSolidsInWater(level);
  if (floaters.length + solids.length + 1 > MAX_POOL_BODIES)
    throw new Error(
      `${level.id}: ${floaters.length} push boxes, planks and rafts and ${solids.length} moving platforms or gates in water; a level may have at most ${MAX_POOL_BODIES - 1}`,
    );
  let waterIndex = 0;
  level.elements.forEach((element, elementIndex) => {
    if (element.type !== 'water') return;
    const index = waterIndex++;
    const volume = element.size[0] * element.size[1] * element.size[2];
    const d = Math.max(poolSpacing(element, quality), Math.cbrt(volume / maxParticles)) * spacingScale;
    const water = waterBox(element);
    const domain: Box = {
      min: [...water.min],
      max: [water.max[0], water.max[1] + element.headroom, water.max[2]],
    };
    const reach = 2 * defaultSmoothingRadius(d);
    const margin: Box = {
      min: domain.min.map((v) => v - reach) as Vec3,
      max: domain.max.map((v) => v + reach) as Vec3,
    };
    const obstacles: Obstacle[] = [];
    for (const e of level.elements) {
      const solid = obstacleOf(e);
      if (!solid || !overlaps(solid.bounds, domain, 1e-6)) continue;
      const o = solid.obstacle;
      obstacles.push('min' in o ? clip(o as Box, margin) : o);
    }
    const geysers = level.elements
      .map((e, i) => [e, i] as const)
      .filter(
        (pair): pair is readonly [ElementOf<'geyser'>, number] =>
          pair[0].type === 'geyser' && geyserInPool(pair[0], water),
      );
    const emitters = geysers.map(([g]) => emitterOf(g, water, d, sinkFor(g.position, g.radius, water)));
    const ball = BALL_MATERIALS.wood;
    // Bodies wait high in the headroom until setBodyState brings them to where Havok has them.
    const parkedAbove = (halfHeight: number): Vec3 => [
      0.5 * (domain.min[0] + domain.max[0]),
      Math.min(domain.max[1] - 1e-3, Math.max(water.max[1] + halfHeight + 2 * d, domain.max[1] - halfHeight)),
      0.5 * (domain.min[2] + domain.max[2]),
    ];
    const parked = [
      parkedAbove(ball.radius),
      ...floaters.map((b) => parkedAbove(b.size[1] / 2)),
      ...solids.map((b) => parkedAbove(b.size[1] / 2)),
    ];
    // A body that starts in the pool starts there (the water is seeded around it), else parked.
    const homes = [
      level.spawn.position,
      ...floaters.map((b) => b.position),
      ...solids.map((b) => b.position),
    ];
    const start = (k: number): Vec3 => {
      const at = bodiesAt?.[k] ?? homes[k];
      return strictlyInsideBox(at, domain) ? ([...at] as Vec3) : parked[k];
    };
    const boxBodies = floaters.map((b, i) => ({
      shape: 'box' as const,
      size: [...b.size] as Vec3,
      density: b.mass / (b.size[0] * b.size[1] * b.size[2]),
      position: start(i + 1),
      ...(b.yaw !== 0 ? { rotation: b.yaw } : {}),
    }));
    const scene = parseScene({
      name: `${level.id} pool ${index}`,
      domain: { ...domain, open: ['+y'] },
      spacing: d,
      // The rules' own gravity and water, so Havok and the SPH agree by construction, not by two literals.
      params: { gravity: [0, -GRAVITY, 0], restDensity: WATER_DENSITY },
      fluid: [water],
      obstacles,
      bodies: [
        { shape: 'sphere', radius: ball.radius, density: ball.density, position: start(0) },
        ...boxBodies,
        // Moved by their script through setBodyState; `fixed` so headless runs hold them too.
        ...solids.map((b, i) => ({
          shape: 'box' as const,
          size: [...b.size] as Vec3,
          density: 2000,
          position: start(1 + floaters.length + i),
          fixed: true,
        })),
      ],
      emitters,
      ...(keepParticles[index] ? { fillTo: keepParticles[index] } : {}),
      duration: 1,
      recordEvery: 1,
    });
    pools.push({
      id: element.id ?? `water-${index}`,
      elementIndex,
      water,
      scene,
      geyserElements: geysers.map(([, i]) => i),
      bodyIds: ['ball', ...floaters.map((b) => b.id), ...solids.map((b) => b.id)],
      parked,
      // Floating from the start: over the water, its bottom below the surface.
      residents: floaters.flatMap((b, i) => {
        const shape = { shape: 'box' as const, halfSize: b.size.map((v) => v / 2) as Vec3 };
        return submergedShare(shape, start(i + 1), water) > 0 ? [i + 1] : [];
      }),
    });
  });
  return pools;
}

/** The moving platforms and gates whose motion reaches into some pool's domain (headroom included). */
function movingSolidsInWater(level: LevelData): MovingSolid[] {
  const domains = elementsOfType(level, 'water').map((w) => {
    const b = waterBox(w);
    return { min: b.min, max: [b.max[0], b.max[1] + w.headroom, b.max[2]] as Vec3 };
  });
  return movingSolids(level).filter((s) => domains.some((d) => overlaps(s.sweep, d, 1e-6)));
}

/** Geysers that stand in no pool: they keep the analytic column push. */
export function dryGeysers(level: LevelData): ElementOf<'geyser'>[] {
  const waters = elementsOfType(level, 'water').map(waterBox);
  return elementsOfType(level, 'geyser').filter((g) => !waters.some((w) => geyserInPool(g, w)));
}
