import {
  checkPassLimits,
  largestNeeds,
  PASS_LIMIT_NAMES,
  solverNeeds,
  WEBGPU_DEFAULT_LIMITS,
  type PassLimits,
} from './limits';
import type { ShaderFiles } from './shaderSources';

/** A device and the WGSL sources: everything a GPU solver needs, from the browser or from Node. */
export interface GpuContext {
  device: GPUDevice;
  shaders: ShaderFiles;
  /** Adapter description, e.g. "SwiftShader driver (Google)". */
  adapterName: string;
  /** True for a CPU emulation (SwiftShader, WARP, llvmpipe): timings are not a GPU's. */
  emulated: boolean;
  /**
   * The device's maxStorageBuffersPerShaderStage: no pass may declare more `var<storage>`
   * bindings than this (limits.ts counts them; a pass that needs more must be split).
   */
  maxStorageBuffersPerStage: number;
  /**
   * Held so they live as long as the device: in Node, a collected GPU instance takes Dawn down.
   * Absent when the device came from the caller (gpuContextFromDevice).
   */
  gpu?: GPU;
  adapter?: GPUAdapter;
}

/** Raised from WebGPU's defaults to the adapter's, so buffer sizes (and 1D dispatches) follow the hardware. */
const RAISED_LIMITS = [
  'maxStorageBufferBindingSize',
  'maxBufferSize',
  'maxComputeWorkgroupsPerDimension',
] as const;

/** A readable adapter name and whether it is a CPU emulation, from its GPUAdapterInfo. */
export function describeAdapter(info: Partial<GPUAdapterInfo> = {}): {
  adapterName: string;
  emulated: boolean;
} {
  const adapterName =
    // Browsers often leave description empty and name the emulator only as the architecture.
    [info.description, info.device, info.architecture, info.vendor && `(${info.vendor})`]
      .filter(Boolean)
      .join(' ') || 'unknown adapter';
  const emulated =
    /swiftshader|llvmpipe|lavapipe|warp|software|basic render/i.test(
      `${adapterName} ${info.architecture ?? ''}`,
    ) || (info as { isFallbackAdapter?: boolean }).isFallbackAdapter === true;
  return { adapterName, emulated };
}

/**
 * The requiredLimits for a solver device on this adapter: buffer sizes and workgroups per
 * dimension at the adapter's maximum; every other limit a pass can exceed (storage and uniform
 * buffers per stage, workgroup size and memory) only when a pass needs more than WebGPU's
 * default, and then only as much as that pass needs. Throws GpuLimitError, naming the pass
 * and the limit, when the adapter cannot give it.
 */
export function solverDeviceLimits(
  adapterLimits: GPUSupportedLimits,
  shaders: ShaderFiles,
): Record<string, number> {
  const required: Record<string, number> = {};
  for (const name of RAISED_LIMITS) required[name] = adapterLimits[name];
  const needs = solverNeeds(shaders);
  checkPassLimits(adapterLimits, needs, 'the adapter');
  const largest = largestNeeds(needs);
  for (const name of PASS_LIMIT_NAMES) {
    if (largest[name].needed > WEBGPU_DEFAULT_LIMITS[name]) required[name] = largest[name].needed;
  }
  return required;
}

/**
 * A context for a device the caller already has (Babylon's WebGPUEngine device, say): the
 * solver then shares it instead of making its own. Checks up front that every pass fits the
 * device's limits and throws GpuLimitError, naming the pass and the limit, when one does not
 * (a compatibility-mode device allows only 4 storage buffers per stage; the forces pass needs 8).
 * Buffer sizes are checked per solver (GpuSolver.maxParticles). `adapterInfo` defaults to
 * `device.adapterInfo` where the browser has it.
 */
export function gpuContextFromDevice(
  device: GPUDevice,
  shaders: ShaderFiles,
  adapterInfo?: GPUAdapterInfo,
): GpuContext {
  const limits: PassLimits = device.limits;
  checkPassLimits(limits, solverNeeds(shaders));
  const info: Partial<GPUAdapterInfo> =
    adapterInfo ?? (device as Partial<Pick<GPUDevice, 'adapterInfo'>>).adapterInfo ?? {};
  return {
    device,
    shaders,
    ...describeAdapter(info),
    maxStorageBuffersPerStage: device.limits.maxStorageBuffersPerShaderStage,
  };
}

/**
 * The one entry point for both environments: pass `navigator.gpu` in a page, or the Node
 * `webgpu` package's `create([])` (see node.ts). Fails with a message when no adapter exists,
 * or when the adapter's limits are too small for a pass.
 */
export async function requestGpuContext(gpu: GPU | undefined, shaders: ShaderFiles): Promise<GpuContext> {
  if (!gpu) throw new Error('WebGPU is not available (navigator.gpu is undefined)');
  const adapter = await gpu.requestAdapter({ powerPreference: 'high-performance' });
  if (!adapter) throw new Error('WebGPU found no adapter (requestAdapter returned null)');
  const requiredLimits = solverDeviceLimits(adapter.limits, shaders);
  const device = await adapter.requestDevice({ label: 'GpuSolver.device', requiredLimits });
  // adapter.info is missing in browsers that predate it (they had requestAdapterInfo()).
  return { ...gpuContextFromDevice(device, shaders, adapter.info), gpu, adapter };
}
