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
  /**
   * Factor on the spiky gradient in the pressure terms: 1/M with M = −Σ_j V_j (r_ij)_y (∇W_ij)_y
   * over the rest lattice. The continuous kernel has M = 1; the discrete sum at h = 1.9·d has
   * M = 0.939, so uncorrected the fluid needs 6.5% too much pressure to hold up its own weight.
   * A global constant keeps the force pairwise antisymmetric (momentum is still conserved).
   */
  pressureGradientCorrection: number;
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

/** Monaghan's α for the default viscosity (see defaultViscosity). */
export const ARTIFICIAL_VISCOSITY_ALPHA = 0.05;

/**
 * Viscosity default: Monaghan's artificial viscosity α·h·c/(2(d+2)) read as a kinematic viscosity
 * (3D: ν = α·h·c/10), with α = 0.05, times ρ0. Physical water (1e-3 Pa·s) is far too little to damp
 * the pressure waves of a stiff equation of state at these resolutions; α = 0.1 (the common upper
 * choice) made a dam-break surge crawl like honey; at α = 0.02 a resting tank rang for seconds; α = 0.05
 * settles a tank within 1.5 s. The viscous step limit 0.125·h²/ν = 25·h/c stays far above the CFL one.
 */
export function defaultViscosity(restDensity: number, smoothingRadius: number, speedOfSound: number): number {
  return (restDensity * ARTIFICIAL_VISCOSITY_ALPHA * smoothingRadius * speedOfSound) / 10;
}

/** 1/M of the spiky gradient on a cubic lattice of spacing d (see FluidParams.pressureGradientCorrection). */
export function latticeGradientCorrection(smoothingRadius: number, spacing: number): number {
  const h = smoothingRadius;
  const reach = Math.ceil(h / spacing);
  const coefficient = -45 / (Math.PI * h ** 6);
  let m = 0;
  for (let i = -reach; i <= reach; i++) {
    for (let j = -reach; j <= reach; j++) {
      for (let k = -reach; k <= reach; k++) {
        const r = spacing * Math.hypot(i, j, k);
        if (r <= 0 || r >= h) continue;
        const ry = j * spacing;
        m -= spacing ** 3 * ((coefficient * (h - r) ** 2) / r) * ry * ry;
      }
    }
  }
  // With h ≤ d no lattice neighbour lies inside the support: nothing to correct.
  return m > 0 ? 1 / m : 1;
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
    pressureGradientCorrection:
      overrides.pressureGradientCorrection ?? latticeGradientCorrection(smoothingRadius, context.spacing),
  };
}
