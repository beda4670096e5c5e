import type { ShaderFiles } from './shaderSources';

/** A device and the WGSL sources: everything a GPU solver needs, from the browser or from Node. */
export interface GpuContext {
  device: GPUDevice;
  shaders: ShaderFiles;
  /** Adapter description, e.g. "SwiftShader driver (Google)". */
  adapterName: string;
  /** True for a CPU emulation (SwiftShader, WARP, llvmpipe): timings are not a GPU's. */
  emulated: boolean;
  /** Held so they live as long as the device: in Node, a collected GPU instance takes Dawn down. */
  gpu: GPU;
  adapter: GPUAdapter;
}

/** Limits raised from WebGPU's defaults to the adapter's, so buffer sizes follow the hardware. */
const RAISED_LIMITS = [
  'maxStorageBufferBindingSize',
  'maxBufferSize',
  'maxComputeWorkgroupsPerDimension',
  'maxStorageBuffersPerShaderStage',
] as const;

/**
 * The one entry point for both environments: pass `navigator.gpu` in a page, or the Node
 * `webgpu` package's `create([])` (see node.ts). Fails with a message when no adapter exists.
 */
export async function requestGpuContext(gpu: GPU | undefined, shaders: ShaderFiles): Promise<GpuContext> {
  if (!gpu) throw new Error('WebGPU is not available (navigator.gpu is undefined)');
  const adapter = await gpu.requestAdapter({ powerPreference: 'high-performance' });
  if (!adapter) throw new Error('WebGPU found no adapter (requestAdapter returned null)');
  const requiredLimits: Record<string, number> = {};
  for (const name of RAISED_LIMITS) requiredLimits[name] = adapter.limits[name];
  const device = await adapter.requestDevice({ label: 'GpuSolver.device', requiredLimits });
  // adapter.info is missing in browsers that predate it (they had requestAdapterInfo()).
  const info: Partial<GPUAdapterInfo> = adapter.info ?? {};
  const adapterName =
    // Browsers often leave description empty and name the emulator only as the architecture.
    [info.description, info.device, info.architecture, info.vendor && `(${info.vendor})`]
      .filter(Boolean)
      .join(' ') || 'unknown adapter';
  const emulated =
    /swiftshader|llvmpipe|warp|software/i.test(`${adapterName} ${info.architecture ?? ''}`) ||
    (info as { isFallbackAdapter?: boolean }).isFallbackAdapter === true;
  return { device, shaders, adapterName, emulated, gpu, adapter };
}
