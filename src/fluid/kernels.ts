/**
 * Müller, Charypar & Gross 2003 smoothing kernels in 3D, support radius h.
 * poly6 for density, spiky's gradient for pressure (poly6's gradient vanishes
 * at r → 0, so packed particles would not repel), viscosity's Laplacian for viscosity.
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
  /** −45 / (π h⁶) */
  readonly spikyGradientCoefficient: number;
  /** 15 / (2 π h³) */
  readonly viscosityCoefficient: number;
  /** 45 / (π h⁶) */
  readonly viscosityLaplacianCoefficient: number;

  constructor(h: number) {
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
