import { afterAll, describe, expect, it } from 'vitest';
import { CpuSolver, type FluidSetup } from '../../../../src/fluid/cpuSolver';
import { workgroupGrid } from '../../../../src/fluid/gpu/dispatch';
import { GpuSolver } from '../../../../src/fluid/gpu/gpuSolver';
import { GridGeometry } from '../../../../src/fluid/grid';
import { resolveParams } from '../../../../src/fluid/params';
import { compareForces, testGpu } from './gpuContext';
import type { Box } from '../../../../src/core/box';
import { xorshift32 } from '../../../../src/core/random';

/** Random points, plus points on cell faces, on the domain's corners and 300 in one cell. */
function cloud(domain: Box, h: number, n: number): Float32Array {
  const r = xorshift32(12345);
  const points: number[] = [];
  const ext = [0, 1, 2].map((a) => domain.max[a] - domain.min[a]);
  for (let i = 0; i < n; i++) points.push(...[0, 1, 2].map((a) => domain.min[a] + r() * ext[a]), 0);
  for (let i = 0; i < 200; i++)
    points.push(...[0, 1, 2].map((a) => domain.min[a] + Math.floor(r() * (ext[a] / h)) * h), 0);
  for (const x of [domain.min[0], domain.max[0]])
    for (const y of [domain.min[1], domain.max[1]])
      for (const z of [domain.min[2], domain.max[2]]) points.push(x, y, z, 0);
  for (let i = 0; i < 300; i++)
    points.push(...[0, 1, 2].map((a) => domain.min[a] + (1.2 + 0.6 * r()) * h), 0);
  return new Float32Array(points);
}

function setupFor(domain: Box, spacing: number, n: number): FluidSetup {
  const params = resolveParams({}, { spacing, fluidHeight: 0.3 });
  return {
    domain,
    params,
    positions: cloud(domain, params.smoothingRadius, n),
    boundary: new Float32Array(0),
  };
}

/** Within 1e-5·h of a cell face, f32 (GPU) and f64 (CPU) may floor to different cells. */
function nearFace(grid: GridGeometry, p: ArrayLike<number>, at: number): boolean {
  for (let a = 0; a < 3; a++) {
    const u = (p[at + a] - grid.origin[a]) / grid.cellSize;
    if (Math.abs(u - Math.round(u)) < 1e-5) return true;
  }
  return false;
}

async function expectGroupedPermutation(setup: FluidSetup, gpu: GpuSolver): Promise<void> {
  gpu.updateForces();
  const state = await gpu.readState();
  const order = await gpu.readOrder();
  const n = gpu.count;
  const seen = new Uint8Array(n);
  for (let s = 0; s < n; s++) seen[state.ids[s]]++;
  expect(seen.every((c) => c === 1)).toBe(true);
  expect(Array.from(order)).toEqual(Array.from(state.ids));
  for (let s = 0; s < n; s++)
    for (let a = 0; a < 4; a++)
      expect(state.positions[4 * s + a]).toBe(setup.positions[4 * state.ids[s] + a]);
  const starts = state.cellStarts;
  const grid = gpu.grid;
  expect(starts[0]).toBe(0);
  expect(starts[grid.cellCount]).toBe(n);
  let misplaced = 0;
  for (let c = 0; c < grid.cellCount; c++) {
    expect(starts[c + 1]).toBeGreaterThanOrEqual(starts[c]);
    for (let s = starts[c]; s < starts[c + 1]; s++) {
      const p = state.positions;
      if (grid.cellIndexOf(p[4 * s], p[4 * s + 1], p[4 * s + 2]) !== c && !nearFace(grid, p, 4 * s))
        misplaced++;
    }
  }
  expect(misplaced).toBe(0);
}

describe('GPU neighbour sort', () => {
  const solvers: GpuSolver[] = [];
  afterAll(() => solvers.forEach((s) => s.dispose()));
  const domain: Box = { min: [0, 0, 0], max: [0.5, 0.4, 0.3] };

  for (const sort of ['counting', 'bitonic'] as const) {
    it(`${sort} sort: a permutation grouped by cell`, async () => {
      const setup = setupFor(domain, 0.02, 5000);
      const gpu = await GpuSolver.create(await testGpu(), setup, { sort });
      solvers.push(gpu);
      await expectGroupedPermutation(setup, gpu);
    });

    it(`${sort} sort: a 3-level scan (300k cells) with 2D dispatches (at most 31 per dimension) gives the CPU's densities`, async () => {
      const big: Box = { min: [0, 0, 0], max: [2.1, 2.1, 2.1] };
      const setup = setupFor(big, 0.0165, 3000); // h = 0.03135 m: 67³ = 300,763 cells
      const gpu = await GpuSolver.create(await testGpu(), setup, { sort, maxWorkgroupsPerDimension: 31 });
      solvers.push(gpu);
      expect(gpu.grid.cellCount).toBeGreaterThan(512 * 512);
      await expectGroupedPermutation(setup, gpu);
      const cpu = new CpuSolver(setup);
      cpu.updateForces();
      expect(compareForces(cpu, await gpu.readState()).density).toBeLessThan(1e-4);
    });
  }

  it('splits workgroup counts over 65,535 into a 2D grid that covers them', () => {
    expect(workgroupGrid(100, 65535)).toEqual([100, 1]);
    for (const groups of [65536, 1e6, 4e6 / 64, 7_000_000]) {
      const [x, y] = workgroupGrid(groups, 65535);
      expect(x).toBeLessThanOrEqual(65535);
      expect(x * y).toBeGreaterThanOrEqual(groups);
      expect(x * (y - 1)).toBeLessThan(groups);
    }
  });
});
