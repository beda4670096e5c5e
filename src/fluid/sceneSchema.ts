import { z } from 'zod';
import type { FaceName } from './geometry';
import { insideBox, type Box } from '../core/box';

/**
 * The scene format of `npm run sim` (documented in docs/scene-format.md).
 * Lengths in metres, times in seconds, SI throughout.
 */
const vec3 = z.tuple([z.number(), z.number(), z.number()], { error: 'expected an array of 3 numbers' });
const finiteVec3 = vec3.refine((v) => v.every(Number.isFinite), 'every component must be finite');
const positiveVec3 = vec3.refine(
  (v) => v.every((c) => Number.isFinite(c) && c > 0),
  'every component must be > 0',
);
const box = z.object(
  { min: finiteVec3, max: finiteVec3 },
  { error: 'expected an object { "min": [x,y,z], "max": [x,y,z] }' },
);
const positive = z.number({ error: 'expected a number' }).positive('must be greater than 0').finite();
const finite = z.number({ error: 'expected a number' }).finite('must be finite');

/** A yaw in degrees about +y, or a quaternion [x, y, z, w]. */
const rotation = z.union(
  [
    finite,
    z
      .tuple([finite, finite, finite, finite])
      .refine((q) => Math.hypot(...q) > 1e-9, 'a quaternion must not be zero'),
  ],
  { error: 'expected a yaw in degrees or a quaternion [x, y, z, w]' },
);

const FACE_NAMES = ['-x', '+x', '-y', '+y', '-z', '+z'] as const satisfies readonly FaceName[];

const domain = z
  .object({
    min: finiteVec3,
    max: finiteVec3,
    /** Faces with no wall: particles that leave through them are recycled (counted, never clamped). */
    open: z.array(z.enum(FACE_NAMES, { error: `expected one of ${FACE_NAMES.join(', ')}` })).optional(),
    /** Where recycled particles re-enter, at rest; default a slab one spacing above the initial water. */
    respawn: box.optional(),
  })
  .strict();

const paramsSchema = z
  .object({
    smoothingRadius: positive,
    restDensity: positive,
    stiffness: positive,
    viscosity: z.number({ error: 'expected a number' }).nonnegative('must be 0 or more').finite(),
    artificialViscosity: z.number({ error: 'expected a number' }).nonnegative('must be 0 or more').finite(),
    wallSlip: z.enum(['free', 'no-slip'], { error: 'expected "free" or "no-slip"' }),
    gravity: finiteVec3,
    timeStep: positive.nullable(),
    particleMass: positive,
    cflFactor: positive.max(1, 'must be at most 1'),
    maxTimeStep: positive,
    clampNegativePressure: z.boolean({ error: 'expected true or false' }),
    pressureGradientCorrection: positive,
    boundaryPressureCorrection: positive,
    bodyPressureCorrection: positive,
    densityKernelScale: positive,
  })
  .partial()
  .strict();

/** Obstacles: an axis-aligned box, an oriented box, or a ramp (see obstacleSchemaFor). */
const alignedObstacle = z.object({ min: finiteVec3, max: finiteVec3 }).strict();
const orientedObstacle = z
  .object({ center: finiteVec3, size: positiveVec3, rotation: rotation.optional() })
  .strict();
const rampObstacle = z
  .object({
    shape: z.literal('ramp', { error: 'expected "ramp"' }),
    from: finiteVec3,
    to: finiteVec3,
    width: positive,
    thickness: positive,
  })
  .strict();

export type AlignedObstacle = z.infer<typeof alignedObstacle>;
export type OrientedObstacle = z.infer<typeof orientedObstacle>;
export type RampObstacle = z.infer<typeof rampObstacle>;
export type Obstacle = AlignedObstacle | OrientedObstacle | RampObstacle;

/** The obstacle's kind is told by its keys, so an error names the field of that kind, not a union. */
function obstacleSchemaFor(value: unknown): z.ZodType<Obstacle> {
  if (value && typeof value === 'object') {
    if ('shape' in value) return rampObstacle;
    if ('center' in value || 'size' in value) return orientedObstacle;
  }
  return alignedObstacle;
}

const bodyCommon = {
  density: positive,
  position: finiteVec3,
  velocity: finiteVec3.optional(),
  angularVelocity: finiteVec3.optional(),
  /** Held in place: the fluid's force is still measured, the body does not move. */
  fixed: z.boolean({ error: 'expected true or false' }).optional(),
};
const body = z.discriminatedUnion(
  'shape',
  [
    z.object({ shape: z.literal('sphere'), radius: positive, ...bodyCommon }).strict(),
    z
      .object({ shape: z.literal('box'), size: positiveVec3, rotation: rotation.optional(), ...bodyCommon })
      .strict(),
  ],
  { error: 'expected "shape": "sphere" or "box"' },
);
export type BodyDescription = z.infer<typeof body>;

const emitter = z
  .object({
    position: finiteVec3,
    direction: finiteVec3.refine((v) => Math.hypot(...v) > 0, 'must not be the zero vector'),
    radius: positive,
    speed: positive,
    /** Seconds of one on/off cycle; absent: always on. */
    period: positive.optional(),
    /** Fraction of each period that it is on. */
    duty: z
      .number({ error: 'expected a number' })
      .gt(0, 'must be greater than 0')
      .max(1, 'must be at most 1')
      .optional(),
    /** Where particles are taken from; absent: the particles farthest from the nozzle. */
    sink: box.optional(),
  })
  .strict();

export const sceneSchema = z
  .object({
    name: z.string().optional(),
    description: z.string().optional(),
    domain,
    spacing: positive,
    fluid: z.array(box, { error: 'expected a list of boxes' }).min(1, 'needs at least one box'),
    obstacles: z.array(z.unknown(), { error: 'expected a list of obstacles' }).optional(),
    bodies: z.array(body, { error: 'expected a list of bodies' }).optional(),
    emitters: z.array(emitter, { error: 'expected a list of emitters' }).optional(),
    /** Random displacement of the initial lattice, as a fraction of spacing (deterministic). */
    jitter: z.number().min(0).max(0.5, 'must be at most 0.5').optional(),
    initialVelocity: finiteVec3.optional(),
    /**
     * At least this many particles: where bodies and obstacles displace so much of the boxes that
     * fewer fit, the water stands higher, layer by layer over the boxes' footprint (a pool rebuilt
     * around a block sunk in it holds the water it had, brimming as it was, not a box's worth less).
     */
    fillTo: z.number({ error: 'expected a number' }).int('must be a whole number').min(1).optional(),
    /**
     * Seconds of solver time the fluid relaxes toward its energy minimum before t = 0 (relaxFluid,
     * FIRE): a tank that starts at rest, not ringing. Costs that many simulated seconds on the CPU at build time.
     */
    relaxSeconds: z.number({ error: 'expected a number' }).min(0).max(10, 'must be at most 10 s').optional(),
    params: paramsSchema.optional(),
    duration: positive,
    recordEvery: positive,
    probes: z
      .object({ pressure: z.array(finiteVec3).optional() })
      .strict()
      .optional(),
  })
  .strict();

export type SceneDescription = Omit<z.infer<typeof sceneSchema>, 'obstacles'> & { obstacles?: Obstacle[] };

/** A scene the user must fix: names the field and the reason, never a stack trace. */
export class SceneError extends Error {
  constructor(
    readonly field: string,
    readonly reason: string,
  ) {
    super(`field ${field}: ${reason}`);
    this.name = 'SceneError';
  }
}

function hasPath(json: unknown, path: readonly PropertyKey[]): boolean {
  let node: unknown = json;
  for (const key of path) {
    if (
      node === null ||
      typeof node !== 'object' ||
      !(key in node) ||
      (node as Record<PropertyKey, unknown>)[key] === undefined
    )
      return false;
    node = (node as Record<PropertyKey, unknown>)[key];
  }
  return true;
}

function parseOrThrow<T>(schema: z.ZodType<T>, json: unknown, prefix: PropertyKey[] = []): T {
  const result = schema.safeParse(json);
  if (result.success) return result.data;
  const issue = result.error.issues[0];
  let reason = issue.message;
  if (issue.code === 'unrecognized_keys')
    reason = `unknown field(s) ${issue.keys.map((k) => `"${k}"`).join(', ')}`;
  if (issue.code === 'invalid_type' && !hasPath(json, issue.path)) reason = 'is required';
  // zod's own path text: `fluid[0].min`; the empty path is the root.
  throw new SceneError(z.core.toDotPath([...prefix, ...issue.path]) || '(root)', reason);
}

/** Validates parsed JSON as a scene; throws SceneError with the first problem. */
export function parseScene(json: unknown): SceneDescription {
  const raw = parseOrThrow(sceneSchema, json);
  const obstacles = raw.obstacles?.map((o, i) => parseOrThrow(obstacleSchemaFor(o), o, ['obstacles', i]));
  const scene: SceneDescription = { ...raw, obstacles };
  checkBox(scene.domain, 'domain');
  if (scene.domain.respawn) {
    checkBox(scene.domain.respawn, 'domain.respawn');
    if (
      !insideBox(scene.domain.respawn.min, scene.domain) ||
      !insideBox(scene.domain.respawn.max, scene.domain)
    )
      throw new SceneError('domain.respawn', 'must lie inside the domain');
  }
  scene.fluid.forEach((b, i) => checkBox(b, `fluid[${i}]`));
  obstacles?.forEach((o, i) => {
    if ('min' in o) checkBox(o, `obstacles[${i}]`);
    if ('from' in o && Math.hypot(...[0, 1, 2].map((a) => o.to[a] - o.from[a])) === 0)
      throw new SceneError(`obstacles[${i}].to`, 'must differ from "from"');
    if (
      'from' in o &&
      Math.abs(o.to[1] - o.from[1]) >= Math.hypot(...[0, 1, 2].map((a) => o.to[a] - o.from[a]))
    )
      throw new SceneError(`obstacles[${i}].to`, 'a ramp cannot be vertical');
  });
  scene.bodies?.forEach((b, i) => {
    if (!insideBox(b.position, scene.domain))
      throw new SceneError(`bodies[${i}].position`, 'lies outside the domain');
  });
  scene.emitters?.forEach((e, i) => {
    if (!insideBox(e.position, scene.domain))
      throw new SceneError(`emitters[${i}].position`, 'lies outside the domain');
    if (e.sink) checkBox(e.sink, `emitters[${i}].sink`);
  });
  if (scene.recordEvery > scene.duration)
    throw new SceneError('recordEvery', `must not exceed duration (${scene.duration} s)`);
  return scene;
}

function checkBox(b: Box, field: string): void {
  for (let a = 0; a < 3; a++) {
    if (b.min[a] >= b.max[a]) {
      throw new SceneError(
        `${field}.min`,
        `min[${a}] = ${b.min[a]} is not less than max[${a}] = ${b.max[a]}`,
      );
    }
  }
}
