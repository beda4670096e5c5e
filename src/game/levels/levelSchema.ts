import { z } from 'zod';
import { BALL_MATERIAL_NAMES } from './ballMaterialNames';
import {
  MAX_ELEMENTS,
  MAX_ID_LENGTH,
  MAX_MAGNITUDE,
  MAX_NAME_LENGTH,
  MAX_SIZE,
  MIN_SIZE,
  WORLD_BOUND,
} from './levelLimits';

/**
 * The level file format (docs/levels.md). Units are metres, seconds and
 * kilograms; +y is up. Every object is strict, so a misspelt key is an error
 * rather than a silently ignored value.
 */
export const LEVEL_SCHEMA_VERSION = 2;

// The limits every level is held to (levelLimits.ts): points inside the world, sizes from 1 cm to
// the world's width, other numbers within ±1e6, bounded strings.
const finite = z.number().finite().min(-MAX_MAGNITUDE).max(MAX_MAGNITUDE);
const positive = z.number().finite().positive().max(MAX_MAGNITUDE);
const coordinate = z
  .number()
  .finite()
  .min(-WORLD_BOUND, `outside the world: at most ${WORLD_BOUND} m from the origin`)
  .max(WORLD_BOUND, `outside the world: at most ${WORLD_BOUND} m from the origin`)
  // What the number is (zod metadata), for readers that cannot tell it from its bounds: the
  // editor moves coordinates and scales lengths (editor/model/schemaForm.ts).
  .meta({ role: 'coordinate' });
/** A length in metres: a box's side, a width, a radius. */
const lengthUpTo = (max: number) => z.number().finite().min(MIN_SIZE).max(max).meta({ role: 'length' });
const length = lengthUpTo(MAX_SIZE);
export const vec3 = z.tuple([coordinate, coordinate, coordinate]);
const size3 = z.tuple([length, length, length]);
const color = z.tuple([z.number().min(0).max(1), z.number().min(0).max(1), z.number().min(0).max(1)]);
const id = z
  .string()
  .max(MAX_ID_LENGTH)
  .regex(/^[a-z0-9][a-z0-9-]*$/, 'expected a lower-case id like "cp-1"');
const material = z.enum(BALL_MATERIAL_NAMES as [string, ...string[]]) as z.ZodType<
  'wood' | 'rock' | 'paper' | 'rubber'
>;
/** Optional surface look of solid geometry. */
const surface = z.enum(['stone', 'wood', 'grass', 'metal']).default('stone');

const box = z.strictObject({
  type: z.literal('box'),
  id: id.optional(),
  position: vec3,
  size: size3,
  /** Rotation about y, degrees. */
  rotationY: finite.default(0),
  surface,
});

/** A tilted slab whose top surface runs along the centre line from `from` to `to`. */
const ramp = z.strictObject({
  type: z.literal('ramp'),
  from: vec3,
  to: vec3,
  width: length,
  thickness: length.default(0.4),
  surface,
});

const cylinder = z.strictObject({
  type: z.literal('cylinder'),
  position: vec3,
  radius: length,
  height: length,
  surface,
});

/** A thin round beam from `from` to `to` (Ballance's rails). */
const rail = z.strictObject({
  type: z.literal('rail'),
  from: vec3,
  to: vec3,
  radius: length.default(0.12),
  surface: surface.default('metal'),
});

/** Planks from `from` to `to`; they collapse once a ball heavier than `maxLoad` kg is on them. */
const bridge = z.strictObject({
  type: z.literal('bridge'),
  id,
  from: vec3,
  to: vec3,
  width: length,
  planks: z.number().int().min(1).max(64),
  maxLoad: positive,
});

const trigger = z.strictObject({
  position: vec3,
  size: size3,
  /** 'ball': the ball entering opens it (optionally only when heavy enough); 'block': a pushed box. */
  by: z.enum(['ball', 'block']),
  minMass: positive.optional(),
  blockId: id.optional(),
});

/** A slab that slides down into the floor once its trigger fires. */
const gate = z.strictObject({
  type: z.literal('gate'),
  id,
  position: vec3,
  size: size3,
  trigger,
});

/** A platform moving back and forth between `from` and `to` (smoothly, `period` s per round trip). */
const movingPlatform = z.strictObject({
  type: z.literal('movingPlatform'),
  id,
  from: vec3,
  to: vec3,
  size: size3,
  period: positive,
  surface,
});

const pushBox = z.strictObject({
  type: z.literal('pushBox'),
  id,
  position: vec3,
  size: size3,
  mass: positive,
  friction: z.number().min(0).max(2).default(0.6),
});

/**
 * Planks floating on a pool from `from` to `to` (the centre line of the deck, y at the water
 * surface), each hinged to the next and the two end planks hinged to the shores. They float by
 * the fluid's pressure alone: a light ball crosses, a heavy one pushes them under.
 */
const floatingBridge = z.strictObject({
  type: z.literal('floatingBridge'),
  id,
  from: vec3,
  to: vec3,
  width: length,
  planks: z.number().int().min(1).max(12),
  /**
   * The defaults float calmly on the SPH water: under the game's two-tick coupling lag a plank's
   * density × thickness should stay near 300 kg/m² or more. A 250 kg/m³, 0.4 m plank (100 kg/m²)
   * leapt out of the water; 600 × 0.6 sits at 0.2–0.3 m/s of jitter (issue 8's note).
   */
  thickness: length.default(0.6),
  /** kg/m³ of each plank (water is 1000). */
  density: positive.default(600),
  /** Space between planks, m (the hinges bridge it). Keep it 0 or over 2 spacings: water caught in a narrower slot is crushed and kicks the planks. */
  gap: z.number().min(0).default(0),
});

/**
 * A raft on a cable ferry: a box floating by the water (the fluid's pressure, or Archimedes where no
 * fluid runs), pulled back and forth between `from` and `to` (its centre at the water surface) once
 * every `period` seconds. The cable pulls only across the surface: how deep it floats, and whether
 * a load sinks it, is the water's doing.
 */
const raft = z.strictObject({
  type: z.literal('raft'),
  id,
  from: vec3,
  to: vec3,
  size: size3,
  /** kg/m³ (water is 1000). */
  density: positive.default(500),
  /** Seconds for a round trip (it rests a moment at each end). */
  period: positive,
});

const switcher = z.strictObject({
  type: z.literal('switcher'),
  position: vec3,
  material,
  radius: length.default(0.8),
});

const checkpoint = z.strictObject({
  type: z.literal('checkpoint'),
  id,
  position: vec3,
  radius: length.default(1.2),
});

const extraLife = z.strictObject({
  type: z.literal('extraLife'),
  id,
  position: vec3,
  radius: length.default(0.5),
});

/**
 * A pool: the box's water is an SPH fluid (src/fluid) whose top is open. Level geometry that
 * bounds or enters the box is its boundary. Where no fluid solver runs (the labelled analytic
 * fallback), the box's top is the surface and buoyancy is Archimedes on the submerged cap.
 */
const water = z.strictObject({
  type: z.literal('water'),
  id: id.optional(),
  position: vec3,
  size: size3,
  /**
   * Particle spacing at medium quality, m; absent: the finest of 0.1 m and the spacing that keeps
   * the pool within DEFAULT_POOL_BUDGET particles (poolSpacing in game/water/poolScene.ts).
   */
  spacing: length.optional(),
  /** Room above the surface for splashes, m: water that leaves it is recycled. */
  headroom: length.default(1.5),
});

/**
 * A geyser: in a pool, a nozzle at its base jets recycled water up at √(2·g·height); on dry land,
 * or where no fluid runs, a column pushing the ball up at `acceleration` m/s² (above 9.81 it lifts).
 */
const geyser = z.strictObject({
  type: z.literal('geyser'),
  position: vec3,
  radius: length,
  height: length,
  acceleration: positive.default(14),
  /** Seconds of one on/off cycle; absent: always on. */
  period: positive.optional(),
  /** Fraction of each period that it is on (default 1). */
  duty: z.number().gt(0).max(1).optional(),
});

/** Axis directions a fan can blow along (world axes; 'up' is +y). */
export const FAN_DIRECTIONS = ['up', 'down', '+x', '-x', '+z', '-z'] as const;

/**
 * A fan (Ballance's ventilator): a housing with its grille at `position` and a square column of
 * moving air in front of it, `width` across and `length` long along `direction`. The air pushes the
 * ball by drag, F = ½·ρ_air·C_d·A·u² (rules/airFlow.ts), so the push per kilogram is far larger on
 * light paper than on wood, and negligible on rock.
 */
const fan = z.strictObject({
  type: z.literal('fan'),
  id: id.optional(),
  position: vec3.describe("Centre of the fan's grille (its outlet), m; the housing lies behind it"),
  direction: z.enum(FAN_DIRECTIONS).default('up').describe('World axis the air blows along'),
  width: positive.max(20).default(2).describe('Side of the square housing and air column, m'),
  length: positive.max(40).default(6).describe('How far the air column reaches from the grille, m'),
  airSpeed: positive
    .max(80)
    .default(60)
    .describe(
      'Air speed at the grille, m/s; its dynamic pressure falls linearly to 0 at the end of the column. Paper (52 kg) lifts above ~48 m/s',
    ),
  period: positive.max(600).optional().describe('Seconds of one on/off cycle; absent: always on'),
  duty: z
    .number()
    .gt(0)
    .max(1)
    .optional()
    .describe('Share of each period that it blows (default 0.5 with a period)'),
});

/**
 * A bounce pad (trampoline): a box whose top face is a sprung plate. A ball landing on it (or
 * rolling onto it) is struck by the plate snapping up at `launchSpeed`: it leaves at
 * e·v_in + (1 + e)·launchSpeed, e being the ball's own restitution (rules/bouncePad.ts), so
 * rubber goes highest, then paper, wood and rock.
 */
const bouncePad = z.strictObject({
  type: z.literal('bouncePad'),
  id: id.optional(),
  position: vec3.describe('Centre of the pad (a box; the ball bounces off its top face), m'),
  size: z
    .tuple([lengthUpTo(40), lengthUpTo(4), lengthUpTo(40)])
    .default([2, 0.4, 2])
    .describe('Width (x), height (y) and depth (z) of the pad, m'),
  launchSpeed: z
    .number()
    .min(0)
    .max(15)
    .default(4)
    .describe(
      "Speed of the pad's plate as it snaps up, m/s (0: a plain floor that bounces by the ball's restitution)",
    ),
  maxSpeed: positive
    .max(30)
    .default(14)
    .describe(
      'Cap on the speed a ball leaves the pad with, m/s (so repeated rubber bounces do not grow without end)',
    ),
});

const decoration = z.strictObject({
  type: z.literal('decoration'),
  kind: z.enum(['tree', 'bush', 'rock', 'pillar']),
  position: vec3,
  scale: positive.default(1),
  color: color.optional(),
});

export const levelElementSchema = z.discriminatedUnion('type', [
  box,
  ramp,
  cylinder,
  rail,
  bridge,
  gate,
  movingPlatform,
  pushBox,
  floatingBridge,
  raft,
  switcher,
  checkpoint,
  extraLife,
  water,
  geyser,
  fan,
  bouncePad,
  decoration,
]);

export const levelSchema = z.strictObject({
  schemaVersion: z.literal(LEVEL_SCHEMA_VERSION, {
    error: `expected ${LEVEL_SCHEMA_VERSION} (version 1 files are migrated)`,
  }),
  id,
  name: z
    .string()
    .min(1)
    .max(MAX_NAME_LENGTH)
    .regex(/^[^\p{Cc}]*$/u, 'must not contain control characters (line breaks, tabs, …)'),
  /** Hour of the day 0..24, for the sky and sun (the game spans one day). */
  timeOfDay: z.number().min(0).max(24),
  spawn: z.strictObject({
    position: vec3,
    material: material.default('wood'),
    /** Initial view heading in quarter turns. */
    heading: z.number().int().min(0).max(3).default(0),
  }),
  goal: z.strictObject({ position: vec3, size: size3 }),
  /** Below this y the ball is lost. */
  killHeight: coordinate,
  /** Seconds; gold ≤ silver ≤ bronze. */
  medals: z.strictObject({ gold: positive, silver: positive, bronze: positive }),
  elements: z.array(levelElementSchema).max(MAX_ELEMENTS),
});

export type LevelData = z.output<typeof levelSchema>;
export type LevelElement = z.output<typeof levelElementSchema>;
export type LevelElementType = LevelElement['type'];
export type ElementOf<T extends LevelElementType> = Extract<LevelElement, { type: T }>;

/** The level's elements of one type, typed. */
export function elementsOfType<T extends LevelElementType>(level: LevelData, type: T): ElementOf<T>[] {
  return level.elements.filter((e): e is ElementOf<T> => e.type === type);
}
