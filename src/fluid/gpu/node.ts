import { existsSync } from 'node:fs';
import { requestGpuContext, type GpuContext } from './context';
import { loadShaderFilesFromDisk } from './nodeShaders';

/** Chromium's SwiftShader Vulkan driver: Dawn's device here when the machine has no GPU. */
export const SWIFTSHADER_ICD = '/usr/lib/chromium/vk_swiftshader_icd.json';

export interface NodeGpuOptions {
  /** Vulkan ICD manifest; default SWIFTSHADER_ICD when it exists and VK_ICD_FILENAMES is unset. null: leave the loader alone (a real GPU). */
  icd?: string | null;
}

/**
 * WebGPU in Node through the `webgpu` package (Dawn). The ICD must be chosen before
 * create(), since Dawn's Vulkan backend reads VK_ICD_FILENAMES when it loads.
 */
export async function createNodeGpu(options: NodeGpuOptions = {}): Promise<GpuContext> {
  const icd =
    options.icd === undefined
      ? (process.env.VK_ICD_FILENAMES ?? (existsSync(SWIFTSHADER_ICD) ? SWIFTSHADER_ICD : null))
      : options.icd;
  if (icd) process.env.VK_ICD_FILENAMES = icd;
  const { create, globals } = await import('webgpu');
  Object.assign(globalThis, globals);
  return requestGpuContext(create([]), loadShaderFilesFromDisk());
}
