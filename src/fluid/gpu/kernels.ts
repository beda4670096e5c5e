import { checkPassLimits, passNeeds } from './limits';
import { cachedPass, type CompiledPass } from './pipelineCache';
import { assemblePass, bindingNames, type PassName, type ShaderFiles } from './shaderSources';

export type Resource = GPUBuffer | GPUBufferBinding;

/**
 * One compiled pass. Its bindings are read from the WGSL declarations, and bind groups are
 * built from a map of named buffers, so a reordered binding can never bind the wrong buffer
 * (Fluid-Sim's hand-numbered kernels do).
 */
export class ComputeKernel {
  private constructor(
    readonly name: PassName,
    readonly pipeline: GPUComputePipeline,
    readonly bindings: readonly string[],
    private readonly device: GPUDevice,
    private readonly owner: string,
  ) {}

  /**
   * The pass `name` for `owner`'s bind groups. The pipeline comes from the device's cache
   * (pipelineCache.ts): compiled once per device and WGSL source, shared by every solver on it.
   * A pass that declares more bindings, threads or workgroup memory than the device allows
   * fails here with a GpuLimitError naming the pass and the limit.
   */
  static async create(
    device: GPUDevice,
    files: ShaderFiles,
    name: PassName,
    owner: string,
  ): Promise<ComputeKernel> {
    const code = assemblePass(files, name);
    const compiled = await cachedPass(device, `${name}\n${code}`, () =>
      compilePass(device, name, code, `${owner}.${name}`),
    );
    return new ComputeKernel(name, compiled.pipeline, compiled.bindings, device, owner);
  }

  /** A bind group from buffers named as in the WGSL; a missing name is an error, not a silent gap. */
  bind(resources: object, label = `${this.owner}.${this.name}`): GPUBindGroup {
    const named = resources as Readonly<Record<string, Resource | undefined>>;
    const entries = this.bindings.map((name, binding) => {
      const r = named[name];
      if (!r) throw new Error(`pass ${this.name}: no buffer named "${name}"`);
      return { binding, resource: 'buffer' in r ? r : { buffer: r } };
    });
    return this.device.createBindGroup({ label, layout: this.pipeline.getBindGroupLayout(0), entries });
  }
}

/** Checks a pass against the device's limits, then compiles it (what the cache calls once per device and source). */
async function compilePass(
  device: GPUDevice,
  name: PassName,
  code: string,
  label: string,
): Promise<CompiledPass> {
  checkPassLimits(device.limits, { [name]: passNeeds(code) });
  const module = device.createShaderModule({ label, code });
  const info = await module.getCompilationInfo();
  const errors = info.messages.filter((m) => m.type === 'error');
  if (errors.length > 0) {
    const text = errors.map((m) => `${m.lineNum}:${m.linePos} ${m.message}`).join('\n');
    throw new Error(`WGSL pass ${name} failed to compile:\n${text}`);
  }
  // Synchronous on purpose: in Dawn's Node binding createComputePipelineAsync may never
  // resolve for larger shaders (the process then exits with nothing pending).
  const pipeline = device.createComputePipeline({
    label,
    layout: 'auto',
    compute: { module, entryPoint: name },
  });
  return { module, pipeline, bindings: bindingNames(code) };
}

/** The passes, from the device's pipeline cache (compiled on first use; bind groups stay per caller). */
export async function createKernels<N extends PassName>(
  device: GPUDevice,
  files: ShaderFiles,
  names: readonly N[],
  owner: string,
): Promise<Record<N, ComputeKernel>> {
  // One after another (the cache also serialises compilations per device).
  const kernels: Partial<Record<N, ComputeKernel>> = {};
  for (const n of names) kernels[n] = await ComputeKernel.create(device, files, n, owner);
  return kernels as Record<N, ComputeKernel>;
}
