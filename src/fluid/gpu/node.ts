import { existsSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { requestGpuContext, type GpuContext } from './context';
import { loadShaderFilesFromDisk } from './nodeShaders';

/** Chromium's SwiftShader Vulkan driver: Dawn's device here when the machine has no GPU. */
export const SWIFTSHADER_ICD = '/usr/lib/chromium/vk_swiftshader_icd.json';

/**
 * Which adapter createNodeGpu opens. 'system': the Vulkan loader as the process found it
 * (a real GPU's driver where one is installed). 'swiftshader': Chromium's CPU emulation,
 * deterministic, what the tests use. 'auto' (default): the system's when a GPU looks present
 * (detectSystemGpu) and its adapter is not an emulation, else SwiftShader, saying why.
 */
export type AdapterChoice = 'auto' | 'swiftshader' | 'system';

export const ADAPTER_CHOICES: readonly AdapterChoice[] = ['auto', 'swiftshader', 'system'];

export interface NodeGpuOptions {
  /** Default 'auto'. */
  adapter?: AdapterChoice;
  /** SwiftShader's Vulkan ICD manifest (default SWIFTSHADER_ICD). */
  swiftshaderIcd?: string;
  /** Where 'auto' and 'system' report a missing or emulated system adapter (default console.warn). */
  log?: (message: string) => void;
  /** How 'auto' decides whether to try the system adapter (default detectSystemGpu; tests replace it). */
  detect?: () => SystemGpuProbe;
}

/** A Node context and how its adapter was chosen. */
export interface NodeGpuContext extends GpuContext {
  selection: { requested: AdapterChoice; used: 'system' | 'swiftshader'; reason: string };
}

/** The loader's variables as the process started, before any createNodeGpu() changed them. */
const STARTUP_ENV = {
  VK_ICD_FILENAMES: process.env.VK_ICD_FILENAMES,
  VK_DRIVER_FILES: process.env.VK_DRIVER_FILES,
};

/** Where the Vulkan loader looks for driver manifests without VK_ICD_FILENAMES. */
export const VULKAN_ICD_DIRS = [
  '/etc/vulkan/icd.d',
  '/usr/local/share/vulkan/icd.d',
  '/usr/share/vulkan/icd.d',
];

/** Manifests of CPU drivers: Mesa's lavapipe (llvmpipe) and SwiftShader. */
const SOFTWARE_ICD = /lvp|lavapipe|llvmpipe|swiftshader/i;

export interface SystemGpuProbe {
  found: boolean;
  /** One line: what was found and why it counts (or not) as a GPU. */
  reason: string;
}

export interface SystemGpuProbeInputs {
  platform?: NodeJS.Platform;
  env?: Readonly<Record<string, string | undefined>>;
  icdDirs?: readonly string[];
  /** The folder holding nvidia* and dri/renderD* device nodes (default /dev). */
  devDir?: string;
}

function listDir(dir: string): string[] {
  try {
    return readdirSync(dir);
  } catch {
    return [];
  }
}

/**
 * Whether the system's Vulkan loader is likely to find a real GPU, decided before Dawn loads.
 * Linux: a hardware driver manifest (not lavapipe or SwiftShader) in the loader's folders and
 * a GPU device node (/dev/nvidia<N>, /dev/dri/renderD<N>); both are needed, since Mesa installs
 * manifests for Intel and AMD on machines without either. A VK_ICD_FILENAMES or VK_DRIVER_FILES
 * set when the process started (not to SwiftShader) counts as the user's choice of a GPU. On
 * other systems Dawn uses Metal or Direct3D, so the system adapter is always tried.
 */
export function detectSystemGpu(inputs: SystemGpuProbeInputs = {}): SystemGpuProbe {
  const platform = inputs.platform ?? process.platform;
  const env = inputs.env ?? STARTUP_ENV;
  if (platform !== 'linux') return { found: true, reason: `${platform}: Dawn's native backend` };
  const userIcd = env.VK_DRIVER_FILES ?? env.VK_ICD_FILENAMES;
  if (userIcd) {
    return SOFTWARE_ICD.test(userIcd)
      ? { found: false, reason: `the Vulkan driver set at startup is a CPU emulation (${userIcd})` }
      : { found: true, reason: `the Vulkan driver set at startup (${userIcd})` };
  }
  const manifests = (inputs.icdDirs ?? VULKAN_ICD_DIRS).flatMap((d) =>
    listDir(d).filter((f) => f.endsWith('.json')),
  );
  const hardware = manifests.filter((f) => !SOFTWARE_ICD.test(f));
  const dev = inputs.devDir ?? '/dev';
  const nodes = [
    ...listDir(dev)
      .filter((f) => /^nvidia\d+$/.test(f))
      .map((f) => join(dev, f)),
    ...listDir(join(dev, 'dri'))
      .filter((f) => /^renderD\d+$/.test(f))
      .map((f) => join(dev, 'dri', f)),
  ];
  if (hardware.length > 0 && nodes.length > 0)
    return {
      found: true,
      reason: `Vulkan drivers ${hardware.join(', ')} and GPU devices ${nodes.join(', ')}`,
    };
  if (nodes.length > 0)
    return { found: false, reason: `GPU devices ${nodes.join(', ')} but no hardware Vulkan driver manifest` };
  const drivers = hardware.length > 0 ? `Vulkan drivers ${hardware.join(', ')} but ` : '';
  return { found: false, reason: `${drivers}no GPU device (/dev/nvidia*, /dev/dri/renderD*)` };
}

/** GPU instances and adapters tried and not used: kept, since a collected one can abort Dawn. */
const retained: unknown[] = [];

function setLoaderEnv(icd: string | undefined, driverFiles: string | undefined): void {
  for (const [name, value] of [
    ['VK_ICD_FILENAMES', icd],
    ['VK_DRIVER_FILES', driverFiles],
  ] as const) {
    if (value === undefined) delete process.env[name];
    else process.env[name] = value;
  }
}

/**
 * WebGPU in Node through the `webgpu` package (Dawn), on the adapter `options.adapter` picks.
 * The Vulkan loader reads VK_ICD_FILENAMES (VK_DRIVER_FILES) when Dawn creates its instance,
 * so the choice is made by setting them before each create(): 'system' restores them to the
 * process's startup values, 'swiftshader' points both at SwiftShader's manifest.
 */
export async function createNodeGpu(options: NodeGpuOptions = {}): Promise<NodeGpuContext> {
  const requested = options.adapter ?? 'auto';
  if (!ADAPTER_CHOICES.includes(requested))
    throw new Error(`adapter: expected ${ADAPTER_CHOICES.join(', ')}; got "${String(requested)}"`);
  const icd = options.swiftshaderIcd ?? SWIFTSHADER_ICD;
  const log = options.log ?? ((m: string) => console.warn(m));
  const { create, globals } = await import('webgpu');
  Object.assign(globalThis, globals);
  const shaders = loadShaderFilesFromDisk();

  const open = async (used: 'system' | 'swiftshader', reason: string): Promise<NodeGpuContext> => {
    if (used === 'swiftshader') {
      if (!existsSync(icd))
        throw new Error(`SwiftShader's Vulkan driver is missing (${icd}; apt install chromium libvulkan1)`);
      setLoaderEnv(icd, icd);
    } else {
      setLoaderEnv(STARTUP_ENV.VK_ICD_FILENAMES, STARTUP_ENV.VK_DRIVER_FILES);
    }
    const gpu = create([]);
    try {
      return { ...(await requestGpuContext(gpu, shaders)), selection: { requested, used, reason } };
    } catch (e) {
      retained.push(gpu);
      throw e;
    }
  };

  if (requested === 'swiftshader') return open('swiftshader', 'requested');
  if (requested === 'system') {
    const ctx = await open('system', 'requested').catch((e: unknown) => {
      throw new Error(
        `no system WebGPU adapter (${(e as Error).message}); 'swiftshader' runs the CPU emulation`,
      );
    });
    if (ctx.emulated) log(`WebGPU: the system adapter is ${ctx.adapterName}, a CPU emulation, not a GPU`);
    return ctx;
  }
  const probe = (options.detect ?? detectSystemGpu)();
  if (!probe.found) return open('swiftshader', `auto: ${probe.reason}`);
  let why: string;
  try {
    const ctx = await open('system', `auto: ${probe.reason}`);
    if (!ctx.emulated) return ctx;
    why = `the system adapter is ${ctx.adapterName}, a CPU emulation`;
    if (!existsSync(icd)) {
      log(`WebGPU: ${why}; SwiftShader is not installed (${icd}), so using it`);
      return { ...ctx, selection: { requested, used: 'system', reason: `auto: ${why}, no SwiftShader` } };
    }
    ctx.device.destroy();
    retained.push(ctx.gpu, ctx.adapter);
  } catch (e) {
    why = `no usable system adapter (${(e as Error).message})`;
  }
  log(`WebGPU: ${why} although ${probe.reason}; using SwiftShader`);
  return open('swiftshader', `auto: ${why}`);
}
