import { GRAVITY, WATER_DENSITY } from '../core/constants';
import { SphKernels } from './kernels';

/** Solver parameters in SI units (m, kg, s). */
export interface FluidParams {
  /** Kernel support radius h (m). */
  smoothingRadius: number;
  /** ρ0 (kg/m³). */
  restDensity: number;
  /** k in p = k(ρ − ρ0) (m²/s², i.e. c²). */
  stiffness: number;
  /** Dynamic viscosity μ (Pa·s) of Müller's Laplacian term: physical, water's 1.0e-3 by default. */
  viscosity: number;
  /**
   * Monaghan's α: artificial viscosity between approaching pairs only, Π = −α c h μ_ij / ρ̄
   * (h the kernel's support radius). As little as a stable flow needs; see ARTIFICIAL_VISCOSITY_ALPHA.
   */
  artificialViscosity: number;
  /**
   * Static walls: 'free' (default) takes no tangential momentum from the fluid; 'no-slip' adds
   * the physical viscosity against wall samples at rest (μ, never an artificial damper).
   */
  wallSlip: 'free' | 'no-slip';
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
  /**
   * κ on the density kernel, ρ_i = κ Σ m W_spiky: 1/(d³ Σ_lattice W_spiky), so the rest lattice
   * reads ρ0 with m = ρ0·d³, the water's real mass. Spiky alone sums to 1.28/d³ at h = 1.9·d (its
   * peak at r = 0 is 70% of it). A global constant: the force stays the density's own gradient.
   */
  densityKernelScale: number;
  /** β on the Akinci boundary pressure; boundaryPressureCorrection() in boundary.ts computes the value that holds the first layer at d/2. */
  boundaryPressureCorrection: number;
  /** β on the same term for a rigid body's samples (the fluid's push on a body and the body's on it). */
  bodyPressureCorrection: number;
}

/** Default h = 1.9·d: 27 neighbours on a cubic lattice, see defaultSmoothingRadius. */
export const SMOOTHING_RADIUS_PER_SPACING = 1.9;

/**
 * h = 1.9·d makes a lattice of mass m = ρ0·d³ sit at 0.998·ρ0 (sph.md tabulates 1.0098 at
 * 2d and 0.9954 at 2.5d with 81 neighbours): rest density is right without recalibrating m,
 * with the 27-neighbour cost of h = 2d.
 */
export function defaultSmoothingRadius(spacing: number): number {
  return SMOOTHING_RADIUS_PER_SPACING * spacing;
}

/** A setup's lattice spacing d: as given, else h / SMOOTHING_RADIUS_PER_SPACING. */
export function setupSpacing(setup: { spacing?: number; params: { smoothingRadius: number } }): number {
  return setup.spacing ?? setup.params.smoothingRadius / SMOOTHING_RADIUS_PER_SPACING;
}

/**
 * The step to take toward the end of an interval: the stable one, or the rest when it fits; the
 * last stretch shorter than 1.5 steps is split in two even halves rather than leave a sliver.
 */
export function nextSubStep(stable: number, remaining: number): number {
  if (stable >= remaining) return remaining;
  if (stable * 1.5 > remaining) return remaining / 2;
  return stable;
}

/** c = 10·√(2 g H): keeps the density error of weakly compressible SPH near (v_max/c)² ≈ 1%. */
export function speedOfSoundFor(fluidHeight: number, gravityMagnitude: number): number {
  const vMax = Math.sqrt(2 * Math.max(gravityMagnitude, 1e-9) * Math.max(fluidHeight, 1e-9));
  return 10 * vMax;
}

/**
 * λ in dt ≤ λ·h/(c + v_max), h the support radius. At 0.4 the finest lattice modes ran near
 * symplectic Euler's limit ω·dt = 2: a still 4.5 × 1.2 × 3 m pool with every dissipation off gained
 * 0.013 W/kg, and with α = 0.05 rang at 1e-3 J/kg for good. At 0.3 it gains 1e-3 W/kg, which α
 * takes: the relaxed pool's jitter falls below 6e-5 J/kg within 3 s, as at 0.25, for 20% fewer
 * steps (docs/water-coupling.md).
 */
export const CFL_FACTOR = 0.3;

/** Water's kinematic viscosity at 20 °C (m²/s). */
export const WATER_KINEMATIC_VISCOSITY = 1.0e-6;

/**
 * Monaghan's α (on approaching pairs only, h = support radius) as small as stability allows:
 * measured in docs/scene-format.md. The literature uses 0.01–0.1 for water.
 */
export const ARTIFICIAL_VISCOSITY_ALPHA = 0.05;

/** Physical viscosity μ = ρ0·ν, with water's ν. */
export function defaultViscosity(restDensity: number): number {
  return restDensity * WATER_KINEMATIC_VISCOSITY;
}

/** κ = 1/(d³ Σ_j W_spiky) over a full cubic lattice of spacing d (FluidParams.densityKernelScale). */
export function densityKernelScale(smoothingRadius: number, spacing: number): number {
  return 1 / (spacing ** 3 * latticeDensitySum(smoothingRadius, spacing, 1));
}

/**
 * Σ_j κ W_spiky(x_i − x_j) over a full lattice (1/m³), itself included: cubic of side d, or with
 * the sides (sx, sy, sz) of a lattice fitted to the fluid boxes (scene.ts fittedLattice).
 */
export function latticeDensitySum(
  smoothingRadius: number,
  spacing: number | readonly number[],
  densityScale: number,
): number {
  const [sx, sy, sz] = typeof spacing === 'number' ? [spacing, spacing, spacing] : spacing;
  const reach = [sx, sy, sz].map((s) => Math.ceil(smoothingRadius / s));
  const kernels = new SphKernels(smoothingRadius, densityScale);
  let sum = 0;
  for (let i = -reach[0]; i <= reach[0]; i++) {
    for (let j = -reach[1]; j <= reach[1]; j++) {
      for (let k = -reach[2]; k <= reach[2]; k++)
        sum += kernels.density((i * sx) ** 2 + (j * sy) ** 2 + (k * sz) ** 2);
    }
  }
  return sum;
}

/**
 * m = ρ0 / Σ_j W_ij on the rest lattice, so the lattice sits exactly at ρ0 (sph.md): ρ0·d³ on a cubic
 * lattice, where κ was taken; on a fitted lattice the value that makes it read ρ0 too.
 */
export function calibratedParticleMass(
  restDensity: number,
  smoothingRadius: number,
  spacing: number | readonly number[],
  densityScale: number,
): number {
  return restDensity / latticeDensitySum(smoothingRadius, spacing, densityScale);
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
  /** The fluid lattice's sides where they differ from `spacing` (scene.ts fittedLattice): the mass is calibrated on it. */
  latticeSpacing?: readonly number[];
  /** Height of the scene's fluid (m), for the speed of sound. */
  fluidHeight: number;
}

/** Fills every parameter the caller did not give from the physical defaults above. */
export function resolveParams(overrides: Partial<FluidParams>, context: ParamContext): FluidParams {
  const restDensity = overrides.restDensity ?? WATER_DENSITY;
  const gravity = overrides.gravity ?? [0, -GRAVITY, 0];
  const smoothingRadius = overrides.smoothingRadius ?? defaultSmoothingRadius(context.spacing);
  const g = Math.hypot(gravity[0], gravity[1], gravity[2]);
  const stiffness = overrides.stiffness ?? speedOfSoundFor(context.fluidHeight, g) ** 2;
  const viscosity = overrides.viscosity ?? defaultViscosity(restDensity);
  const densityScale = overrides.densityKernelScale ?? densityKernelScale(smoothingRadius, context.spacing);
  return {
    smoothingRadius,
    restDensity,
    stiffness,
    viscosity,
    artificialViscosity: overrides.artificialViscosity ?? ARTIFICIAL_VISCOSITY_ALPHA,
    wallSlip: overrides.wallSlip ?? 'free',
    gravity: [gravity[0], gravity[1], gravity[2]],
    timeStep: overrides.timeStep ?? null,
    particleMass:
      overrides.particleMass ??
      calibratedParticleMass(
        restDensity,
        smoothingRadius,
        context.latticeSpacing ?? context.spacing,
        densityScale,
      ),
    cflFactor: overrides.cflFactor ?? CFL_FACTOR,
    maxTimeStep: overrides.maxTimeStep ?? 5e-3,
    clampNegativePressure: overrides.clampNegativePressure ?? true,
    pressureGradientCorrection:
      overrides.pressureGradientCorrection ?? latticeGradientCorrection(smoothingRadius, context.spacing),
    // boundary.ts's β (1.83 at h = 1.9·d, 1.87 with samples at d/2) puts the layer at 0.53·d but made a 6-column tank read
    // 10% high and ring (KE 0.3 of its peak after 1.1 s); the default stays at Akinci's 1 (layer at 0.37·d).
    boundaryPressureCorrection: overrides.boundaryPressureCorrection ?? 1,
    // boundaryPressureCorrection(h, d, d/2) on a body holds a fully submerged ball to ρVg (Akinci's 1:
    // 0.86–0.90), but the balls then float 0.3–0.8·d high of the particles' surface, which sits that far
    // under the pressure's p = 0 level (docs/water-coupling.md): not the default until the surface is.
    bodyPressureCorrection: overrides.bodyPressureCorrection ?? 1,
    densityKernelScale: densityScale,
  };
}
