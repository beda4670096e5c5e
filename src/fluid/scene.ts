import { boundarySheetInset, BOUNDARY_SAMPLES_PER_SPACING, createBoundaryParticles } from './boundary';
import type { FluidSetup } from './cpuSolver';
import {
  boxDistanceFunction,
  orientedFromBox,
  rampBox,
  sampleOrientedBoxSurface,
  type OrientedBox,
} from './geometry';
import { balanceDensityAtWalls, relaxFluid } from './initialBalance';
import { defaultSmoothingRadius, resolveParams, type FluidParams } from './params';
import { SceneError, type BodyDescription, type Obstacle, type SceneDescription } from './sceneSchema';
import type { RigidBodySetup } from './bodies';
import type { Box } from '../core/box';
import { normalizeQuat, yawQuat, type Quat } from '../core/quat';
import { xorshift32 } from '../core/random';
import type { Vec3 } from '../core/vec';

export { parseScene, sceneSchema, SceneError, type SceneDescription } from './sceneSchema';

/** Bytes the CPU solver holds per fluid particle (vec4 state and scratch, sort arrays), rounded up. */
export const BYTES_PER_PARTICLE = 128;

export interface BuildOptions {
  /** Memory the particles may use (bytes); more particles than fit is a SceneError. */
  memoryBudgetBytes?: number;
  /** Newton-balance the particles beside walls to their hydrostatic density (default true; costs a few density passes). */
  balanceAtWalls?: boolean;
}

/**
 * Starts a column of fluid in hydrostatic balance instead of letting it free-fall onto its own
 * pressure: layer spacing along gravity shrinks by the compression p/k = |g|·depth/k. Without it a
 * tank at rest begins with p = 0 everywhere, drops, and rings with a pressure wave of ±ρ0·g·H for
 * seconds. Applies when gravity lies along one axis; each lattice column keeps its lowest particle.
 * Returns each particle's hydrostatic target density (NaN within h of its column's surface, where
 * the kernel is short of neighbours), for balanceDensityAtWalls.
 */
function precompressHydrostatically(
  positions: Float32Array,
  lattice: number[],
  cell: Vec3,
  params: FluidParams,
): Float64Array {
  const n = positions.length / 4;
  const targets = new Float64Array(n).fill(NaN);
  const g = params.gravity;
  const axes = [0, 1, 2].filter((a) => g[a] !== 0);
  if (axes.length !== 1) return targets;
  const up = axes[0];
  const d = cell[up];
  const sign = g[up] < 0 ? 1 : -1; // +1 when "up" is +axis
  const [u, v] = [0, 1, 2].filter((a) => a !== up);
  const a = Math.abs(g[up]) / params.stiffness;
  const columns = new Map<number, { low: number; high: number }>();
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
    const depth = surface - height;
    if (depth > params.smoothingRadius) targets[p] = params.restDensity * (1 + a * depth);
  }
  return targets;
}

/**
 * The fluid lattice: over the bounds of the fluid boxes (clipped to the domain), per axis the
 * whole number of cells nearest extent/d, so the cells fill those bounds exactly. At spacings that
 * divide the boxes it is the cubic lattice of side d; elsewhere each side is within 1/(2n) of d
 * (n cells along it), where a lattice of side d lost up to a layer per axis: a pool 6 × 1.6 × 14 m
 * at d = 0.20009 m kept 29 × 7 × 69 of its 30 × 8 × 70 cells (85% of its water), and the 0.2 m
 * gaps at its walls caved in at up to 8 m/s. Particle mass is calibrated on this lattice
 * (resolveParams), so it starts at ρ0 and holds the boxes' volume.
 */
export function fittedLattice(
  fluid: readonly Box[],
  domain: Box,
  d: number,
): { origin: Vec3; counts: Vec3; spacing: Vec3 } {
  const origin: Vec3 = [Infinity, Infinity, Infinity];
  const end: Vec3 = [-Infinity, -Infinity, -Infinity];
  for (const b of fluid)
    for (let a = 0; a < 3; a++) {
      const lo = Math.max(b.min[a], domain.min[a]);
      const hi = Math.min(b.max[a], domain.max[a]);
      if (hi <= lo) continue;
      origin[a] = Math.min(origin[a], lo);
      end[a] = Math.max(end[a], hi);
    }
  const counts: Vec3 = [0, 0, 0];
  const spacing: Vec3 = [d, d, d];
  for (let a = 0; a < 3; a++) {
    if (!(end[a] > origin[a])) return { origin: [0, 0, 0], counts: [0, 0, 0], spacing };
    const cells = (end[a] - origin[a]) / d;
    counts[a] = Math.max(1, Math.round(cells));
    // Whole to rounding: the cubic lattice exactly, so scenes sized in spacings are unchanged.
    if (Math.abs(cells - counts[a]) > 1e-9 * cells) spacing[a] = (end[a] - origin[a]) / counts[a];
  }
  return { origin, counts, spacing };
}

function expandBox(b: Box, by: number): Box {
  return {
    min: [b.min[0] - by, b.min[1] - by, b.min[2] - by],
    max: [b.max[0] + by, b.max[1] + by, b.max[2] + by],
  };
}

/** Half-open in every axis, so a box n·d long holds exactly n lattice points wherever it sits. */
function insideHalfOpen(p: Vec3, b: Box, tolerance: number): boolean {
  for (let a = 0; a < 3; a++) if (p[a] < b.min[a] - tolerance || p[a] >= b.max[a] - tolerance) return false;
  return true;
}

function rotationQuat(rotation: number | readonly number[] | undefined): Quat {
  if (rotation === undefined) return [0, 0, 0, 1];
  return typeof rotation === 'number' ? yawQuat(rotation) : normalizeQuat(rotation);
}

/** Every kind of obstacle as an oriented box. */
export function obstacleBox(o: Obstacle): OrientedBox {
  if ('min' in o) return orientedFromBox(o);
  if ('from' in o) return rampBox(o.from, o.to, o.width, o.thickness);
  return {
    center: [...o.center],
    halfSize: o.size.map((s) => s / 2) as Vec3,
    rotation: rotationQuat(o.rotation),
  };
}

/** A slab one spacing thick, one spacing above the initial water, over its horizontal extent. */
function defaultRespawn(domain: Box, lo: Vec3, hi: Vec3, d: number): Box {
  const y0 = Math.min(hi[1] + 1.5 * d, domain.max[1] - 1.5 * d);
  return {
    min: [Math.max(lo[0], domain.min[0] + d), y0, Math.max(lo[2], domain.min[2] + d)],
    max: [Math.min(hi[0], domain.max[0] - d), y0 + d, Math.min(hi[2], domain.max[2] - d)],
  };
}

/** A scene body as the solver's RigidBodySetup. */
export function bodySetup(b: BodyDescription): RigidBodySetup {
  const common = {
    density: b.density,
    position: [...b.position] as Vec3,
    velocity: b.velocity && ([...b.velocity] as Vec3),
    angularVelocity: b.angularVelocity && ([...b.angularVelocity] as Vec3),
    fixed: b.fixed,
  };
  if (b.shape === 'sphere')
    return { shape: 'sphere', radius: b.radius, orientation: [0, 0, 0, 1], ...common };
  return {
    shape: 'box',
    halfSize: b.size.map((v) => v / 2) as Vec3,
    orientation: rotationQuat(b.rotation),
    ...common,
  };
}

/**
 * Turns a scene into solver input: the fluid lattice (fittedLattice: one lattice over the fluid
 * boxes' bounds, so overlapping boxes do not double particles and a box that is not a whole
 * number of spacings still holds its volume),
 * boundary particles on the domain walls and on every obstacle, each sheet set back by
 * boundarySheetInset, and the parameters resolved from the physical defaults.
 */
export function buildScene(
  scene: SceneDescription,
  options: BuildOptions = {},
): FluidSetup & { spacing: number } {
  const d = scene.spacing;
  const { domain } = scene;
  let upperBound = 0;
  for (const b of scene.fluid) {
    let cells = 1;
    for (let a = 0; a < 3; a++)
      cells *= Math.max(
        0,
        Math.ceil((Math.min(b.max[a], domain.max[a]) - Math.max(b.min[a], domain.min[a])) / d),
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
  const inset = boundarySheetInset(smoothingRadius, d);
  const solids = (scene.obstacles ?? []).map(obstacleBox);
  const bodies = (scene.bodies ?? []).map(bodySetup);
  // Obstacles and bodies displace the fluid at the start: boxes by signed distance, spheres by radius.
  const solidDistances = [
    ...solids.map(boxDistanceFunction),
    ...bodies.map((b) =>
      b.shape === 'sphere'
        ? (p: readonly number[]): number =>
            Math.hypot(p[0] - b.position[0], p[1] - b.position[1], p[2] - b.position[2]) - (b.radius ?? 0)
        : boxDistanceFunction({ center: b.position, halfSize: b.halfSize!, rotation: b.orientation! }),
    ),
  ];
  const fitted = fittedLattice(scene.fluid, domain, d);
  const { origin, counts, spacing: cell } = fitted;
  const random = xorshift32(0x9e3779b9);
  const jitter = (scene.jitter ?? 0) * d;
  const tolerance = 1e-6 * d;
  const points: number[] = [];
  const lattice: number[] = [];
  const lo: Vec3 = [Infinity, Infinity, Infinity];
  const hi: Vec3 = [-Infinity, -Infinity, -Infinity];
  // A particle stands for the cube of side d around it: kept where that cube is outside every solid.
  const free = (p: Vec3): boolean => !solidDistances.some((distance) => distance(p) < d / 2 - tolerance);
  const latticePoint = (i: number, j: number, k: number): Vec3 => [
    origin[0] + (i + 0.5) * cell[0],
    origin[1] + (j + 0.5) * cell[1],
    origin[2] + (k + 0.5) * cell[2],
  ];
  const keep = (p: Vec3, i: number, j: number, k: number): void => {
    for (let a = 0; a < 3; a++) {
      if (jitter > 0) p[a] += (random() * 2 - 1) * jitter;
      lo[a] = Math.min(lo[a], p[a]);
      hi[a] = Math.max(hi[a], p[a]);
    }
    points.push(p[0], p[1], p[2], 0);
    lattice.push(i, j, k);
  };
  for (let k = 0; k < counts[2]; k++)
    for (let j = 0; j < counts[1]; j++)
      for (let i = 0; i < counts[0]; i++) {
        const p = latticePoint(i, j, k);
        if (scene.fluid.some((b) => insideHalfOpen(p, b, tolerance)) && free(p)) keep(p, i, j, k);
      }
  // fillTo: layers over the boxes' footprint until the count is reached; the last one partly, its
  // points spread evenly over it so the water levels out where it stands.
  const fillTo = scene.fillTo ?? 0;
  const overFootprint = (p: Vec3): boolean =>
    scene.fluid.some((b) => insideHalfOpen([p[0], b.min[1], p[2]], b, tolerance));
  for (let j = counts[1]; points.length / 4 < fillTo; j++) {
    if (origin[1] + (j + 1) * cell[1] > domain.max[1] + tolerance) break; // the domain's top
    const layer: [Vec3, number, number][] = [];
    for (let k = 0; k < counts[2]; k++)
      for (let i = 0; i < counts[0]; i++) {
        const p = latticePoint(i, j, k);
        if (overFootprint(p) && free(p)) layer.push([p, i, k]);
      }
    if (layer.length === 0) break; // solid all over
    const need = Math.min(layer.length, fillTo - points.length / 4);
    for (let q = 0; q < need; q++) {
      const [p, i, k] = layer[Math.floor((q * layer.length) / need)];
      keep(p, i, j, k);
    }
  }
  if (points.length === 0)
    throw new SceneError('fluid', 'the boxes hold no particle inside the domain at this spacing');

  // Fluid height for the speed of sound: the lattice's extent plus half a layer below and above.
  const fluidHeight = hi[1] - lo[1] + cell[1];
  const params: FluidParams = resolveParams(scene.params ?? {}, {
    spacing: d,
    fluidHeight,
    latticeSpacing: cell,
  });
  // Walls next to an open face run on past it by h: ending at the opening, their rims leaked
  // particles out sideways (3 of ~1,000 as water poured out).
  const wallBox = expandBox(domain, inset);
  for (const face of domain.open ?? []) {
    const a = 'xyz'.indexOf(face[1]);
    if (face[0] === '+') wallBox.max[a] += smoothingRadius;
    else wallBox.min[a] -= smoothingRadius;
  }
  const walls = orientedFromBox(wallBox);
  const sampleSpacing = d / BOUNDARY_SAMPLES_PER_SPACING;
  const surfaces = [
    ...sampleOrientedBoxSurface(walls, sampleSpacing, domain.open ?? []),
    ...solids.flatMap((b) =>
      sampleOrientedBoxSurface(
        { ...b, halfSize: b.halfSize.map((s) => Math.max(0, s - inset)) as Vec3 },
        sampleSpacing,
      ),
    ),
  ];
  const boundary = createBoundaryParticles(
    surfaces,
    params.smoothingRadius,
    params.restDensity,
    params.densityKernelScale,
  );
  const positions = new Float32Array(points);
  const targets = precompressHydrostatically(positions, lattice, cell, params);
  let velocities: Float32Array | undefined;
  if (scene.initialVelocity) {
    velocities = new Float32Array(positions.length);
    for (let i = 0; i < positions.length; i += 4) velocities.set(scene.initialVelocity, i);
  }
  const setup = {
    // The solver's domain reaches the wall sheets: particle centres may come that close.
    domain: expandBox(domain, inset),
    params,
    positions,
    velocities,
    boundary,
    spacing: d,
    bodies,
    emitters: (scene.emitters ?? []).map((e) => ({
      ...e,
      position: [...e.position] as Vec3,
      direction: [...e.direction] as Vec3,
      sink: e.sink && { min: [...e.sink.min] as Vec3, max: [...e.sink.max] as Vec3 },
    })),
    walls: { min: [...domain.min], max: [...domain.max] } as Box,
    open: domain.open?.length
      ? { faces: [...domain.open], respawn: domain.respawn ?? defaultRespawn(domain, lo, hi, d) }
      : undefined,
  };
  if (options.balanceAtWalls ?? true) balanceDensityAtWalls(setup, targets, d);
  if (scene.relaxSeconds) relaxFluid(setup, scene.relaxSeconds);
  return setup;
}
