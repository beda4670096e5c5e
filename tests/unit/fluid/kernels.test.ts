import { describe, expect, it } from 'vitest';
import { SphKernels } from '../../../src/fluid/kernels';

/** ∫ f(r) 4πr² dr over [0, h] by composite Simpson's rule. */
function radialIntegral(f: (r: number) => number, h: number, intervals = 4000): number {
  const step = h / intervals;
  let sum = 0;
  for (let i = 0; i <= intervals; i++) {
    const r = i * step;
    const weight = i === 0 || i === intervals ? 1 : i % 2 === 1 ? 4 : 2;
    sum += weight * f(r) * 4 * Math.PI * r * r;
  }
  return (sum * step) / 3;
}

describe('Müller 2003 kernels', () => {
  for (const h of [0.0475, 1, 2.5]) {
    const k = new SphKernels(h);
    it(`poly6 integrates to 1 over its support (h = ${h})`, () => {
      expect(Math.abs(radialIntegral((r) => k.poly6(r * r), h) - 1)).toBeLessThan(1e-3);
    });
    it(`spiky and viscosity kernels integrate to 1 (h = ${h})`, () => {
      expect(Math.abs(radialIntegral((r) => k.spiky(r), h) - 1)).toBeLessThan(1e-3);
      // The viscosity kernel is singular at 0 (h/2r) but r² makes the integrand finite.
      expect(Math.abs(radialIntegral((r) => (r === 0 ? 0 : k.viscosity(r)), h, 200_000) - 1)).toBeLessThan(
        1e-3,
      );
    });
    it(`kernels vanish at and beyond h (h = ${h})`, () => {
      expect(k.poly6(h * h)).toBe(0);
      expect(k.spiky(h)).toBe(0);
      expect(k.viscosityLaplacian(h)).toBe(0);
      expect(k.spikyGradientScale(1.01 * h)).toBe(0);
    });
    it(`spiky gradient matches central finite differences of spiky (h = ${h})`, () => {
      const eps = 1e-6 * h;
      for (const [x, y, z] of [
        [0.3, 0.1, -0.2],
        [0.05, 0.6, 0.2],
        [-0.4, -0.3, 0.1],
      ]) {
        const p = [x * h, y * h, z * h];
        const r = Math.hypot(p[0], p[1], p[2]);
        const analytic = p.map((c) => k.spikyGradientScale(r) * c);
        for (let a = 0; a < 3; a++) {
          const plus = [...p];
          const minus = [...p];
          plus[a] += eps;
          minus[a] -= eps;
          const numeric = (k.spiky(Math.hypot(...plus)) - k.spiky(Math.hypot(...minus))) / (2 * eps);
          expect(Math.abs(analytic[a] - numeric)).toBeLessThan(1e-5 * Math.abs(k.spikyCoefficient * h * h));
        }
      }
    });
    it(`poly6 gradient matches finite differences of poly6 (h = ${h})`, () => {
      const eps = 1e-6 * h;
      const p = [0.2 * h, -0.35 * h, 0.4 * h];
      const r2 = p[0] ** 2 + p[1] ** 2 + p[2] ** 2;
      for (let a = 0; a < 3; a++) {
        const plus = [...p];
        const minus = [...p];
        plus[a] += eps;
        minus[a] -= eps;
        const sq = (v: number[]) => v[0] ** 2 + v[1] ** 2 + v[2] ** 2;
        const numeric = (k.poly6(sq(plus)) - k.poly6(sq(minus))) / (2 * eps);
        const analytic = k.poly6GradientScale(r2) * p[a];
        expect(Math.abs(analytic - numeric)).toBeLessThan(1e-6 * Math.abs(k.poly6Coefficient * h ** 5));
      }
    });
    it(`viscosity Laplacian matches a finite-difference Laplacian of the viscosity kernel (h = ${h})`, () => {
      // Radial Laplacian: W'' + (2/r) W', by central differences.
      for (const q of [0.2, 0.45, 0.8]) {
        const r = q * h;
        const e = 1e-4 * h;
        const w0 = k.viscosity(r);
        const wp = k.viscosity(r + e);
        const wm = k.viscosity(r - e);
        const numeric = (wp - 2 * w0 + wm) / (e * e) + (2 / r) * ((wp - wm) / (2 * e));
        expect(Math.abs(numeric - k.viscosityLaplacian(r)) / k.viscosityLaplacian(r)).toBeLessThan(1e-4);
      }
    });
  }
});
