import type { CpuSolver } from '../fluid/cpuSolver';
import type { GpuFluidState } from '../fluid/gpu/gpuSolver';

/** Slot of each particle id in a solver's current (sorted) order. */
export function slotsOf(ids: Uint32Array): Uint32Array {
  const slots = new Uint32Array(ids.length);
  for (let s = 0; s < ids.length; s++) slots[ids[s]] = s;
  return slots;
}

/** Largest relative density difference, GPU against CPU, matched by particle id. */
export function maxDensityError(cpu: CpuSolver, gpu: GpuFluidState): number {
  const cpuSlot = slotsOf(cpu.ids);
  let worst = 0;
  for (let k = 0; k < gpu.count; k++) {
    const ref = cpu.densities[cpuSlot[gpu.ids[k]]];
    worst = Math.max(worst, Math.abs(gpu.densities[k] - ref) / ref);
  }
  return worst;
}

/** Mean distance between the GPU's and the CPU's position of each particle. */
export function meanPositionDifference(cpu: CpuSolver, gpu: GpuFluidState): number {
  const cpuSlot = slotsOf(cpu.ids);
  let sum = 0;
  for (let k = 0; k < gpu.count; k++) {
    const j = cpuSlot[gpu.ids[k]];
    let d2 = 0;
    for (let a = 0; a < 3; a++) d2 += (gpu.positions[4 * k + a] - cpu.positions[4 * j + a]) ** 2;
    sum += Math.sqrt(d2);
  }
  return sum / gpu.count;
}

/** Mean distance each particle has moved from its initial position (indexed by id). */
export function meanDisplacement(initial: Float32Array, cpu: CpuSolver): number {
  let sum = 0;
  for (let s = 0; s < cpu.count; s++) {
    const id = cpu.ids[s];
    let d2 = 0;
    for (let a = 0; a < 3; a++) d2 += (cpu.positions[4 * s + a] - initial[4 * id + a]) ** 2;
    sum += Math.sqrt(d2);
  }
  return sum / cpu.count;
}
