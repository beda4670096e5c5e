/**
 * Müller, Charypar & Gross 2003 smoothing kernels in 3D, support radius h.
 * spiky for density and its gradient for pressure, viscosity's Laplacian for viscosity.
 * One kernel for density and pressure makes the pressure force the gradient of the energy that
 * the density defines, so a fluid at rest stays at rest. Müller's poly6 density with spiky's
 * gradient is not: it fed a still pool 0.05 W/kg (docs/water-coupling.md). poly6's own gradient
 * vanishes at r → 0 and packed particles pair.
 * Constants are precomputed once per h; the hot loops call the inlined forms in cpuSolver.
 */
export class SphKernels {
  readonly h: number;
  readonly h2: number;
  /** 315 / (64 π h⁹) */
  readonly poly6Coefficient: number;
  /** −945 / (32 π h⁹) */
  readonly poly6GradientCoefficient: number;
  /** 15 / (π h⁶) */
  readonly spikyCoefficient: number;
  /** κ · 15 / (π h⁶): the density kernel's constant (FluidParams.densityKernelScale). */
  readonly densityCoefficient: number;
  /** κ · −45 / (π h⁶): the density kernel's gradient. */
  readonly densityGradientCoefficient: number;
  /** −45 / (π h⁶) */
  readonly spikyGradientCoefficient: number;
  /** 15 / (2 π h³) */
  readonly viscosityCoefficient: number;
  /** 45 / (π h⁶) */
  readonly viscosityLaplacianCoefficient: number;

  /** `densityScale`: κ on the density kernel (FluidParams.densityKernelScale); 1 is spiky itself. */
  constructor(h: number, densityScale = 1) {
    if (!(h > 0) || !Number.isFinite(h))
      throw new RangeError(`smoothing radius must be a positive number, got ${h}`);
    this.h = h;
    this.h2 = h * h;
    const h3 = h * h * h;
    const h6 = h3 * h3;
    const h9 = h6 * h3;
    this.poly6Coefficient = 315 / (64 * Math.PI * h9);
    this.poly6GradientCoefficient = -945 / (32 * Math.PI * h9);
    this.spikyCoefficient = 15 / (Math.PI * h6);
    this.spikyGradientCoefficient = -45 / (Math.PI * h6);
    this.densityCoefficient = densityScale * this.spikyCoefficient;
    this.densityGradientCoefficient = densityScale * this.spikyGradientCoefficient;
    this.viscosityCoefficient = 15 / (2 * Math.PI * h3);
    this.viscosityLaplacianCoefficient = 45 / (Math.PI * h6);
  }

  /** W_poly6(r) for squared distance r². */
  poly6(r2: number): number {
    if (r2 >= this.h2) return 0;
    const q = this.h2 - r2;
    return this.poly6Coefficient * q * q * q;
  }

  /** ∇W_poly6 = coefficient · (h² − r²)² · r⃗; returns the scalar that multiplies r⃗. */
  poly6GradientScale(r2: number): number {
    if (r2 >= this.h2) return 0;
    const q = this.h2 - r2;
    return this.poly6GradientCoefficient * q * q;
  }

  /** The density kernel κ·W_spiky for squared distance r² (the solvers inline it). */
  density(r2: number): number {
    if (r2 >= this.h2) return 0;
    const q = this.h - Math.sqrt(r2);
    return this.densityCoefficient * q * q * q;
  }

  spiky(r: number): number {
    if (r >= this.h) return 0;
    const q = this.h - r;
    return this.spikyCoefficient * q * q * q;
  }

  /** ∇W_spiky = −45/(π h⁶) (h − r)² r⃗/r; returns the scalar that multiplies r⃗ (0 at r = 0). */
  spikyGradientScale(r: number): number {
    if (r >= this.h || r <= 0) return 0;
    const q = this.h - r;
    return (this.spikyGradientCoefficient * q * q) / r;
  }

  viscosity(r: number): number {
    if (r >= this.h || r <= 0) return 0;
    const h = this.h;
    return this.viscosityCoefficient * ((-r * r * r) / (2 * h * h * h) + (r * r) / (h * h) + h / (2 * r) - 1);
  }

  /** ∇²W_viscosity = 45/(π h⁶) (h − r). */
  viscosityLaplacian(r: number): number {
    if (r >= this.h) return 0;
    return this.viscosityLaplacianCoefficient * (this.h - r);
  }
}
