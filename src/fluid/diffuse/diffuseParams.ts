/**
 * Parameters of the diffuse material (spray, foam, bubbles) after Ihmsen, Akinci, Gissler and
 * Teschner 2012, "Unified spray, foam and bubbles for particle-based fluids". The paper's values
 * are for its own units and scenes; here they are in SI and sized for our pools (spacings of
 * 1–10 cm, jets of 1–5 m/s), each with why.
 */
export interface DiffuseParams {
  /**
   * Trapped air: the clamp range (m/s) of the scaled velocity difference
   * v_diff = Σ_j |v_ij| (1 − v̂_ij·x̂_ij) W̃_ij. The paper's [5, 20]; our W̃ summed over a full
   * neighbourhood at h = 1.9·d is 6.6, so [2, 8] starts where neighbours approach each other at
   * about 0.6 m/s and saturates at about 2.4 m/s.
   */
  trappedAirMin: number;
  trappedAirMax: number;
  /**
   * Wave crests: the clamp range of the curvature κ_i = Σ_j (1 − n̂_i·n̂_j) W̃_ij over the surface
   * neighbours below i's surface (dimensionless): the paper's [2, 8]. Measured at d = 2 cm: a
   * splash's and a jet's crests reach 3.5–5; the corners of a falling cube of water 1.5 (none).
   */
  waveCrestMin: number;
  waveCrestMax: number;
  /**
   * Kinetic energy per unit mass ½|v|² (J/kg): the paper's E_k = ½ m |v|² divided by m, so the range
   * does not change with the spacing. [0.2, 2] is 0.63 to 2 m/s: a pool's settling ripples
   * (rms 0.15 m/s, 0.011 J/kg) make nothing; a geyser's jet or a ball's splash saturates it.
   */
  kineticMin: number;
  kineticMax: number;
  /**
   * k_ta and k_wc: diffuse particles per fluid particle per second at full potentials. 200: a
   * block of 125 particles (d = 2 cm) falling 0.2 m into a pool spawns some hundreds, a geyser
   * about a thousand a second (the paper sets them per scene; VisualSPHysics's example has 40).
   */
  trappedAirRate: number;
  waveCrestRate: number;
  /** Fewer fluid neighbours within h than this: spray (the paper's 6). */
  sprayMaxNeighbours: number;
  /** More fluid neighbours within h than this: a bubble (the paper's 20; a full neighbourhood holds ~28). */
  bubbleMinNeighbours: number;
  /** k_b: a bubble accelerates by −k_b·g (the paper's buoyancy control; 2 rises against the drag below). */
  buoyancy: number;
  /**
   * k_d: the share of the gap to the fluid's velocity a bubble closes per `dragStep` (0–1, the
   * paper's drag control, which it applies per simulation step). A step of dt closes
   * 1 − (1 − k_d)^(dt/dragStep), so bubbles rise at k_b|g|·dragStep / ln(1/(1 − k_d)) relative to
   * the fluid (0.24 m/s, a millimetre bubble's) whatever the step: per fluid step of 0.5 ms the
   * paper's form let them rise at 2 cm/s.
   */
  drag: number;
  /** The step (s) k_d is given for: the game's tick, 1/120 s. */
  dragStep: number;
  /** Foam's lifetime (s), drawn uniformly in [min, max] at birth; only foam ages. */
  lifetimeMin: number;
  lifetimeMax: number;
  /**
   * A fluid particle is on the surface, and may spawn at a wave crest, where h·|n_i| (n the colour
   * field's gradient, walls included) is at least this. In a tank at rest the top layer reads
   * 0.7–1.6, the layers below 0.06–0.8 (the lattice and the walls' Ψ leave them unbalanced).
   */
  surfaceThreshold: number;
  /** A wave crest needs the particle to move outwards: v̂·n̂ ≥ this (the paper's 0.6). */
  crestAlignment: number;
  /** r_V: the radius (m) of the cylinder around a fluid particle's velocity in which it spawns (d/2). */
  spawnRadius: number;
  /** Ring buffer capacity: the oldest particle is replaced when it is full. */
  capacity: number;
  /** Seed of the spawning's random numbers (the CPU and the GPU draw the same ones). */
  seed: number;
}

/** Diffuse particles per fluid particle held by default (diffuseCapacity). */
export const DIFFUSE_PER_FLUID_PARTICLE = 1;

/** Capacity of the ring for `fluidCount` fluid particles: one each, at least 4,096, a multiple of 64 (a workgroup). */
export function diffuseCapacity(fluidCount: number): number {
  return Math.ceil(Math.max(4096, DIFFUSE_PER_FLUID_PARTICLE * fluidCount) / 64) * 64;
}

/** The defaults for a fluid of lattice spacing `spacing` (m) and `fluidCount` particles; `overrides` win. */
export function resolveDiffuseParams(
  spacing: number,
  fluidCount: number,
  overrides: Partial<DiffuseParams> = {},
): DiffuseParams {
  return {
    trappedAirMin: 2,
    trappedAirMax: 8,
    waveCrestMin: 2,
    waveCrestMax: 8,
    kineticMin: 0.2,
    kineticMax: 2,
    trappedAirRate: 200,
    waveCrestRate: 200,
    sprayMaxNeighbours: 6,
    bubbleMinNeighbours: 20,
    buoyancy: 2,
    drag: 0.5,
    dragStep: 1 / 120,
    lifetimeMin: 1,
    lifetimeMax: 2,
    surfaceThreshold: 0.75,
    crestAlignment: 0.6,
    spawnRadius: spacing / 2,
    capacity: diffuseCapacity(fluidCount),
    seed: 0x2545f491,
    ...overrides,
  };
}

/** A slot's state, stored in the w of its velocity: 0 is an empty slot. */
export const DiffuseKind = { none: 0, spray: 1, foam: 2, bubble: 3 } as const;
export type DiffuseKind = (typeof DiffuseKind)[keyof typeof DiffuseKind];

/** The share of a bubble's velocity gap to the fluid closed in a step of `dt` (see DiffuseParams.drag). */
export function dragShare(params: Pick<DiffuseParams, 'drag' | 'dragStep'>, dt: number): number {
  return 1 - (1 - params.drag) ** (dt / params.dragStep);
}

/** Live diffuse particles by kind. */
export interface DiffuseCounts {
  spray: number;
  foam: number;
  bubbles: number;
  /** Particles spawned since the start (the ring's head, before the modulo). */
  spawned: number;
}

/** The paper's clamp map Φ(I, τmin, τmax) = (min(I, τmax) − min(I, τmin)) / (τmax − τmin): 0 below, 1 above. */
export function clampMap(value: number, min: number, max: number): number {
  return (Math.min(value, max) - Math.min(value, min)) / (max - min);
}
