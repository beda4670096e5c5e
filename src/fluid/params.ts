/** Solver parameters in SI units (m, kg, s). */
export interface FluidParams {
  /** Kernel support radius h (m). */
  smoothingRadius: number;
  /** ρ0 (kg/m³). */
  restDensity: number;
  /** k in p = k(ρ − ρ0) (m²/s², i.e. c²). */
  stiffness: number;
  /** Dynamic viscosity μ (Pa·s) of Müller's Laplacian term; an artificial viscosity, see defaultViscosity. */
  viscosity: number;
  /** Gravity (m/s²). */
  gravity: [number, number, number];
  /** Fixed time step (s); null = CFL-adaptive. */
  timeStep: number | null;
  /** Mass of one fluid particle (kg). */
  particleMass: number;
  /** CFL factor λ in dt ≤ λ·h/(c + v_max). */
  cflFactor: number;
  /** Upper bound on the adaptive step (s), so slow scenes still resolve motion. */
  maxTimeStep: number;
  /** Clamp p ≥ 0: free-surface particles then do not pull together (tensile instability). */
  clampNegativePressure: boolean;
}

/** Default h = 1.9·d: the poly6 sum over a full cubic lattice is then 0.998 (27 neighbours), see defaultSmoothingRadius. */
export const SMOOTHING_RADIUS_PER_SPACING = 1.9;

/**
 * h = 1.9·d makes a lattice of mass m = ρ0·d³ sit at 0.998·ρ0 (sph.md tabulates 1.0098 at
 * 2d and 0.9954 at 2.5d with 81 neighbours): rest density is right without recalibrating m,
 * with the 27-neighbour cost of h = 2d.
 */
export function defaultSmoothingRadius(spacing: number): number {
  return SMOOTHING_RADIUS_PER_SPACING * spacing;
}

/** c = 10·√(2 g H): keeps the density error of weakly compressible SPH near (v_max/c)² ≈ 1%. */
export function speedOfSoundFor(fluidHeight: number, gravityMagnitude: number): number {
  const vMax = Math.sqrt(2 * Math.max(gravityMagnitude, 1e-9) * Math.max(fluidHeight, 1e-9));
  return 10 * vMax;
}

/**
 * Viscosity default: Monaghan's artificial viscosity α·h·c/(2(d+2)) as a kinematic viscosity,
 * with α = 0.1 (3D: ν = 0.01·h·c), times ρ0. Physical water (1e-3 Pa·s) is far too little
 * to damp the pressure waves of a stiff equation of state at these resolutions; α ≈ 0.1 is the
 * usual stable choice and it keeps the viscous step limit (0.125 h²/ν = 12.5 h/c) well above the CFL one.
 */
export function defaultViscosity(restDensity: number, smoothingRadius: number, speedOfSound: number): number {
  return restDensity * 0.01 * smoothingRadius * speedOfSound;
}

export interface ParamContext {
  spacing: number;
  /** Height of the scene's fluid (m), for the speed of sound. */
  fluidHeight: number;
}

/** Fills every parameter the caller did not give from the physical defaults above. */
export function resolveParams(overrides: Partial<FluidParams>, context: ParamContext): FluidParams {
  const restDensity = overrides.restDensity ?? 1000;
  const gravity = overrides.gravity ?? [0, -9.81, 0];
  const smoothingRadius = overrides.smoothingRadius ?? defaultSmoothingRadius(context.spacing);
  const g = Math.hypot(gravity[0], gravity[1], gravity[2]);
  const stiffness = overrides.stiffness ?? speedOfSoundFor(context.fluidHeight, g) ** 2;
  const viscosity =
    overrides.viscosity ?? defaultViscosity(restDensity, smoothingRadius, Math.sqrt(stiffness));
  return {
    smoothingRadius,
    restDensity,
    stiffness,
    viscosity,
    gravity: [gravity[0], gravity[1], gravity[2]],
    timeStep: overrides.timeStep ?? null,
    particleMass: overrides.particleMass ?? restDensity * context.spacing ** 3,
    cflFactor: overrides.cflFactor ?? 0.4,
    maxTimeStep: overrides.maxTimeStep ?? 5e-3,
    clampNegativePressure: overrides.clampNegativePressure ?? true,
  };
}
