import type { CpuSolver } from '../../../../src/fluid/cpuSolver';
import type { GpuContext } from '../../../../src/fluid/gpu/context';
import type { GpuFluidState } from '../../../../src/fluid/gpu/gpuSolver';
import { createNodeGpu } from '../../../../src/fluid/gpu/node';

let shared: Promise<GpuContext> | null = null;

/**
 * One device per test file (Vitest forks a process per file), always SwiftShader so results do
 * not depend on the machine's GPU. No adapter is a failure, never a skip.
 */
export function testGpu(): Promise<GpuContext> {
  shared ??= createNodeGpu({ adapter: 'swiftshader' }).catch((e: unknown) => {
    throw new Error(
      `GPU tests need a WebGPU adapter: in Node, the webgpu package with Chromium's SwiftShader ` +
        `(/usr/lib/chromium/vk_swiftshader_icd.json, apt install chromium libvulkan1). Cause: ${String(e)}`,
    );
  });
  return shared;
}

/** CPU slot of each particle id (the CPU reorders its arrays every step). */
export function slotsById(ids: Uint32Array): Uint32Array {
  const slots = new Uint32Array(ids.length);
  for (let s = 0; s < ids.length; s++) slots[ids[s]] = s;
  return slots;
}

/**
 * Largest relative differences of densities and of acceleration vectors, matched by particle id.
 * `floor` (m/s²) bounds the acceleration scale from below, for particles at rest whose forces cancel.
 */
export function compareForces(
  cpu: CpuSolver,
  gpu: GpuFluidState,
  floor = 0,
): { density: number; acceleration: number } {
  const cpuSlot = slotsById(cpu.ids);
  let density = 0;
  let acceleration = 0;
  for (let k = 0; k < gpu.count; k++) {
    const j = cpuSlot[gpu.ids[k]];
    density = Math.max(density, Math.abs(gpu.densities[k] - cpu.densities[j]) / cpu.densities[j]);
    let diff2 = 0;
    let norm2 = 0;
    for (let a = 0; a < 3; a++) {
      diff2 += (gpu.accelerations[4 * k + a] - cpu.accelerations[4 * j + a]) ** 2;
      norm2 += cpu.accelerations[4 * j + a] ** 2;
    }
    acceleration = Math.max(acceleration, Math.sqrt(diff2 / Math.max(norm2, floor * floor)));
  }
  return { density, acceleration };
}
