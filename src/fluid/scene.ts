import { z } from 'zod';
import { createBoundaryParticles, sampleBoxSurface, wallRestOffset } from './boundary';
import type { FluidSetup } from './cpuSolver';
import { defaultSmoothingRadius, resolveParams, type FluidParams } from './params';
import type { Box, Vec3 } from './vec';
import { xorshift32 } from './random';

/**
 * The scene format of `npm run sim` (documented in docs/scene-format.md).
 * Lengths in metres, times in seconds, SI throughout.
 */
const vec3 = z.tuple([z.number(), z.number(), z.number()], { error: 'expected an array of 3 numbers' });
const finiteVec3 = vec3.refine((v) => v.every(Number.isFinite), 'every component must be finite');
const box = z.object(
  { min: finiteVec3, max: finiteVec3 },
  { error: 'expected an object { "min": [x,y,z], "max": [x,y,z] }' },
);
const positive = z.number({ error: 'expected a number' }).positive('must be greater than 0').finite();

const paramsSchema = z
  .object({
    smoothingRadius: positive,
    restDensity: positive,
    stiffness: positive,
    viscosity: z.number({ error: 'expected a number' }).nonnegative('must be 0 or more').finite(),
    gravity: finiteVec3,
    timeStep: positive.nullable(),
    particleMass: positive,
    cflFactor: positive.max(1, 'must be at most 1'),
    maxTimeStep: positive,
    clampNegativePressure: z.boolean({ error: 'expected true or false' }),
    pressureGradientCorrection: positive,
  })
  .partial()
  .strict();

export const sceneSchema = z
  .object({
    name: z.string().optional(),
    description: z.string().optional(),
    domain: box,
    spacing: positive,
    fluid: z.array(box, { error: 'expected a list of boxes' }).min(1, 'needs at least one box'),
    obstacles: z.array(box, { error: 'expected a list of boxes' }).optional(),
    /** Random displacement of the initial lattice, as a fraction of spacing (deterministic). */
    jitter: z.number().min(0).max(0.5, 'must be at most 0.5').optional(),
    initialVelocity: finiteVec3.optional(),
    params: paramsSchema.optional(),
    duration: positive,
    recordEvery: positive,
    probes: z
      .object({ pressure: z.array(finiteVec3).optional() })
      .strict()
      .optional(),
  })
  .strict();

export type SceneDescription = z.infer<typeof sceneSchema>;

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

function pathToField(path: readonly PropertyKey[]): string {
  let out = '';
  for (const key of path) out += typeof key === 'number' ? `[${key}]` : out ? `.${String(key)}` : String(key);
  return out || '(root)';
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

/** Validates parsed JSON as a scene; throws SceneError with the first problem. */
export function parseScene(json: unknown): SceneDescription {
  const result = sceneSchema.safeParse(json);
  if (!result.success) {
    const issue = result.error.issues[0];
    let reason = issue.message;
    if (issue.code === 'unrecognized_keys')
      reason = `unknown field(s) ${issue.keys.map((k) => `"${k}"`).join(', ')}`;
    if (issue.code === 'invalid_type' && !hasPath(json, issue.path)) reason = 'is required';
    throw new SceneError(pathToField(issue.path), reason);
  }
  const scene = result.data;
  checkBox(scene.domain, 'domain');
  scene.fluid.forEach((b, i) => checkBox(b, `fluid[${i}]`));
  scene.obstacles?.forEach((b, i) => checkBox(b, `obstacles[${i}]`));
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

/** Bytes the CPU solver holds per fluid particle (vec4 state and scratch, sort arrays), rounded up. */
export const BYTES_PER_PARTICLE = 128;

export interface BuildOptions {
  /** Memory the particles may use (bytes); more particles than fit is a SceneError. */
  memoryBudgetBytes?: number;
}

/**
 * Starts a column of fluid in hydrostatic balance instead of letting it free-fall onto its own
 * pressure: layer spacing along gravity shrinks by the compression p/k = |g|·depth/k. Without it a
 * tank at rest begins with p = 0 everywhere, drops, and rings with a pressure wave of ±ρ0·g·H for
 * seconds. Applies when gravity lies along one axis; each lattice column keeps its lowest particle.
 */
function precompressHydrostatically(
  positions: Float32Array,
  lattice: number[],
  d: number,
  params: FluidParams,
): void {
  const g = params.gravity;
  const axes = [0, 1, 2].filter((a) => g[a] !== 0);
  if (axes.length !== 1) return;
  const up = axes[0];
  const sign = g[up] < 0 ? 1 : -1; // +1 when "up" is +axis
  const [u, v] = [0, 1, 2].filter((a) => a !== up);
  const a = Math.abs(g[up]) / params.stiffness;
  const columns = new Map<number, { low: number; high: number }>();
  const n = positions.length / 4;
  const key = (p: number): number => lattice[3 * p + u] * 1_000_003 + lattice[3 * p + v];
  for (let p = 0; p < n; p++) {
    const layer = sign * lattice[3 * p + up];
    const c = columns.get(key(p));
    if (!c) columns.set(key(p), { low: layer, high: layer });
    else {
      c.low = Math.min(c.low, layer);
      c.high = Math.max(c.high, layer);
    }
  }
  for (let p = 0; p < n; p++) {
    const { low, high } = columns.get(key(p))!;
    const height = (sign * lattice[3 * p + up] - low) * d; // above the column's lowest particle
    const surface = (high - low + 0.5) * d;
    // ∫₀^height a·(surface − s) ds: how much the layers below this one have shrunk.
    const shrink = a * (surface * height - 0.5 * height * height);
    positions[4 * p + up] -= sign * shrink;
  }
}

function expandBox(b: Box, by: number): Box {
  return {
    min: [b.min[0] - by, b.min[1] - by, b.min[2] - by],
    max: [b.max[0] + by, b.max[1] + by, b.max[2] + by],
  };
}

function inside(p: Vec3, b: Box): boolean {
  return (
    p[0] >= b.min[0] &&
    p[0] <= b.max[0] &&
    p[1] >= b.min[1] &&
    p[1] <= b.max[1] &&
    p[2] >= b.min[2] &&
    p[2] <= b.max[2]
  );
}

/**
 * Turns a scene into solver input: the fluid lattice (one lattice anchored at the wall rest
 * offset from domain.min, so overlapping boxes do not double particles and walls start at rest), boundary particles on the domain walls and
 * on every obstacle, and the parameters resolved from the physical defaults.
 */
export function buildScene(
  scene: SceneDescription,
  options: BuildOptions = {},
): FluidSetup & { spacing: number } {
  const d = scene.spacing;
  const { domain } = scene;
  const lo: Vec3 = [0, 0, 0];
  const hi: Vec3 = [0, 0, 0];
  let upperBound = 0;
  for (const b of scene.fluid) {
    let cells = 1;
    for (let a = 0; a < 3; a++)
      cells *= Math.max(
        0,
        Math.floor((Math.min(b.max[a], domain.max[a]) - Math.max(b.min[a], domain.min[a])) / d) + 1,
      );
    upperBound += cells;
  }
  const budget = options.memoryBudgetBytes ?? 4 * 1024 ** 3;
  const maxParticles = Math.floor(budget / BYTES_PER_PARTICLE);
  if (upperBound > maxParticles) {
    throw new SceneError(
      'spacing',
      `about ${upperBound.toExponential(2)} particles exceed the memory budget (${maxParticles.toExponential(2)} at most); use a larger spacing or smaller boxes`,
    );
  }

  // The parameters depend on the fluid height, which depends on the lattice: resolve h first.
  const smoothingRadius = scene.params?.smoothingRadius ?? defaultSmoothingRadius(d);
  const offset = wallRestOffset(smoothingRadius, d);
  const solids = (scene.obstacles ?? []).map((b) => expandBox(b, offset - 1e-9 * d));
  const counts = [0, 1, 2].map(
    (a) => Math.floor((domain.max[a] - domain.min[a] - 2 * offset) / d + 1e-9) + 1,
  );
  const random = xorshift32(0x9e3779b9);
  const jitter = (scene.jitter ?? 0) * d;
  const points: number[] = [];
  const lattice: number[] = [];
  for (let a = 0; a < 3; a++) {
    lo[a] = Infinity;
    hi[a] = -Infinity;
  }
  for (let k = 0; k < counts[2]; k++) {
    for (let j = 0; j < counts[1]; j++) {
      for (let i = 0; i < counts[0]; i++) {
        const p: Vec3 = [
          domain.min[0] + offset + i * d,
          domain.min[1] + offset + j * d,
          domain.min[2] + offset + k * d,
        ];
        if (!scene.fluid.some((b) => inside(p, b))) continue;
        if (solids.some((b) => inside(p, b))) continue;
        for (let a = 0; a < 3; a++) {
          if (jitter > 0) p[a] += (random() * 2 - 1) * jitter;
          lo[a] = Math.min(lo[a], p[a]);
          hi[a] = Math.max(hi[a], p[a]);
        }
        points.push(p[0], p[1], p[2], 0);
        lattice.push(i, j, k);
      }
    }
  }
  if (points.length === 0)
    throw new SceneError('fluid', 'the boxes hold no particle inside the domain at this spacing');

  // Fluid height for the speed of sound: the lattice's extent plus its wall gap and a half layer on top.
  const fluidHeight = hi[1] - lo[1] + offset + 0.5 * d;
  const params: FluidParams = resolveParams(scene.params ?? {}, { spacing: d, fluidHeight });
  const surfaces = [domain, ...(scene.obstacles ?? [])].flatMap((b) => sampleBoxSurface(b, d));
  const boundary = createBoundaryParticles(surfaces, params.smoothingRadius, params.restDensity);
  const positions = new Float32Array(points);
  precompressHydrostatically(positions, lattice, d, params);
  let velocities: Float32Array | undefined;
  if (scene.initialVelocity) {
    velocities = new Float32Array(positions.length);
    for (let i = 0; i < positions.length; i += 4) velocities.set(scene.initialVelocity, i);
  }
  return {
    domain: { min: [...domain.min], max: [...domain.max] },
    params,
    positions,
    velocities,
    boundary,
    spacing: d,
  };
}
