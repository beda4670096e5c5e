/**
 * Compiled passes per device, shared by every solver on it: a second GpuSolver on the same
 * device (or the same solver re-created) compiles nothing. Keyed by the pass name and the
 * assembled WGSL, so different sources on one device never share a pipeline. Pipelines are
 * shared; bind groups are not (ComputeKernel.bind makes them from each solver's buffers).
 * The map holds promises, so solvers created at the same time wait for one compilation; a
 * failed compilation is dropped, so the next request tries again.
 */

/** A pass's shader module, pipeline (layout 'auto') and binding names by index. */
export interface CompiledPass {
  readonly module: GPUShaderModule;
  readonly pipeline: GPUComputePipeline;
  readonly bindings: readonly string[];
}

const passes = new WeakMap<GPUDevice, Map<string, Promise<CompiledPass>>>();
/** The last compilation queued on each device (never rejects). */
const queues = new WeakMap<GPUDevice, Promise<unknown>>();

const ignore = (): void => undefined;

/** The pass cached under `key` on `device`, compiled by `compile` the first time (one compilation at a time per device). */
export function cachedPass(
  device: GPUDevice,
  key: string,
  compile: () => Promise<CompiledPass>,
): Promise<CompiledPass> {
  let byKey = passes.get(device);
  if (!byKey) {
    byKey = new Map();
    passes.set(device, byKey);
  }
  const hit = byKey.get(key);
  if (hit) return hit;
  // One after another: Dawn's Node binding aborted (mutex assertion) on concurrent creation.
  const made = (queues.get(device) ?? Promise.resolve()).then(compile);
  queues.set(device, made.then(ignore, ignore));
  byKey.set(key, made);
  const entries = byKey;
  made.catch(() => {
    if (entries.get(key) === made) entries.delete(key);
  });
  return made;
}

/** How many passes are compiled (or compiling) on `device`. */
export function cachedPassCount(device: GPUDevice): number {
  return passes.get(device)?.size ?? 0;
}
