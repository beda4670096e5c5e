import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { CpuSolver } from '../../../../src/fluid/cpuSolver';
import {
  gpuContextFromDevice,
  requestGpuContext,
  solverDeviceLimits,
  type GpuContext,
} from '../../../../src/fluid/gpu/context';
import { GpuSolver } from '../../../../src/fluid/gpu/gpuSolver';
import { createKernels } from '../../../../src/fluid/gpu/kernels';
import {
  GpuLimitError,
  passNeeds,
  solverNeeds,
  storageBufferCount,
  WEBGPU_DEFAULT_LIMITS,
} from '../../../../src/fluid/gpu/limits';
import { createNodeGpu, detectSystemGpu } from '../../../../src/fluid/gpu/node';
import { cachedPassCount } from '../../../../src/fluid/gpu/pipelineCache';
import {
  assemblePass,
  PASS_NAMES,
  SOLVER_PASS_NAMES,
  type ShaderFiles,
} from '../../../../src/fluid/gpu/shaderSources';
import { buildScene } from '../../../../src/fluid/scene';
import { compareForces, testGpu } from './gpuContext';
import { damBreakScene } from './scenes';

/** The real passes with `scatter` replaced by one that declares `count` storage buffers. */
function withWideScatter(shaders: ShaderFiles, count: number): ShaderFiles {
  const decls = Array.from(
    { length: count },
    (_, i) => `@group(0) @binding(${i}) var<storage, read_write> b${i}: array<u32>;`,
  );
  const sum = Array.from({ length: count - 1 }, (_, i) => `b${i + 1}[i]`).join(' + ');
  const scatter = `${decls.join('\n')}
@compute @workgroup_size(64)
fn scatter(@builtin(global_invocation_id) id: vec3<u32>) {
  let i = id.x;
  b0[i] = ${sum};
}
`;
  return { ...shaders, scatter };
}

/** A copy of a device's or adapter's limits with some changed (WebGPU's limits are prototype getters: spread copies none). */
function limitsWith(
  limits: GPUSupportedLimits,
  changes: Partial<Record<string, number>>,
): GPUSupportedLimits {
  const copy: Record<string, unknown> = {};
  for (const name in limits) copy[name] = limits[name as keyof GPUSupportedLimits];
  return { ...copy, ...changes } as unknown as GPUSupportedLimits;
}

/** Counts shader modules and pipelines created on a device from now on. */
function countCompilations(device: GPUDevice): { modules: number; pipelines: number } {
  const counts = { modules: 0, pipelines: 0 };
  const createShaderModule = device.createShaderModule.bind(device);
  const createComputePipeline = device.createComputePipeline.bind(device);
  device.createShaderModule = (d) => {
    counts.modules++;
    return createShaderModule(d);
  };
  device.createComputePipeline = (d) => {
    counts.pipelines++;
    return createComputePipeline(d);
  };
  return counts;
}

/** A second device on the shared context's GPU instance, so its pipeline cache starts empty. */
async function freshContext(shaders?: ShaderFiles): Promise<GpuContext> {
  const ctx = await testGpu();
  if (!ctx.gpu) throw new Error('the test context holds its GPU instance');
  return requestGpuContext(ctx.gpu, shaders ?? ctx.shaders);
}

describe('GPU context: limits', () => {
  const devices: GPUDevice[] = [];
  afterAll(() => devices.forEach((d) => d.destroy()));

  it('every pass needs no more storage buffers than the device allows, and no more than the default 8', async () => {
    const ctx = await testGpu();
    expect(ctx.maxStorageBuffersPerStage).toBe(ctx.device.limits.maxStorageBuffersPerShaderStage);
    const needs = solverNeeds(ctx.shaders);
    for (const name of PASS_NAMES) {
      const n = storageBufferCount(assemblePass(ctx.shaders, name));
      expect(n, name).toBe(needs[name].maxStorageBuffersPerShaderStage);
      expect(n, name).toBeGreaterThan(0);
      expect(n, name).toBeLessThanOrEqual(ctx.maxStorageBuffersPerStage);
      expect(n, name).toBeLessThanOrEqual(WEBGPU_DEFAULT_LIMITS.maxStorageBuffersPerShaderStage);
    }
    expect(needs.forces.maxStorageBuffersPerShaderStage).toBe(8);
  });

  it('reads workgroup sizes and workgroup memory from the WGSL', async () => {
    const { shaders } = await testGpu();
    const needs = solverNeeds(shaders);
    expect(needs.density.maxComputeWorkgroupSizeX).toBe(64);
    expect(needs.scanBlocks.maxComputeInvocationsPerWorkgroup).toBe(256);
    expect(needs.scanBlocks.maxComputeWorkgroupStorageSize).toBe(256 * 4);
    expect(needs.stepStats.maxComputeWorkgroupStorageSize).toBe(3 * 64 * 4);
    expect(
      passNeeds('// @group(0) @binding(0) var<storage> x: array<u32>;').maxStorageBuffersPerShaderStage,
    ).toBe(0);
  });

  it('requests buffer sizes at the adapter maximum and other limits only above the defaults', async () => {
    const { adapter, shaders } = await testGpu();
    if (!adapter) throw new Error('the test context holds its adapter');
    const limits = solverDeviceLimits(adapter.limits, shaders);
    expect(limits.maxStorageBufferBindingSize).toBe(adapter.limits.maxStorageBufferBindingSize);
    expect(limits.maxBufferSize).toBe(adapter.limits.maxBufferSize);
    expect(limits.maxStorageBuffersPerShaderStage).toBeUndefined(); // 8 = the default
    const wide = limitsWith(adapter.limits, { maxStorageBuffersPerShaderStage: 12 });
    expect(solverDeviceLimits(wide, withWideScatter(shaders, 9)).maxStorageBuffersPerShaderStage).toBe(9);
    const narrow = limitsWith(adapter.limits, { maxStorageBuffersPerShaderStage: 8 });
    expect(() => solverDeviceLimits(narrow, withWideScatter(shaders, 9))).toThrow(
      'pass "scatter" needs 9 storage buffers per shader stage (maxStorageBuffersPerShaderStage), but the adapter allows 8',
    );
  });

  it('asks the adapter for more storage buffers per stage only when a pass needs them', async () => {
    const { adapter, shaders } = await testGpu();
    const adapterMax = adapter?.limits.maxStorageBuffersPerShaderStage ?? 0;
    const files = withWideScatter(shaders, 9);
    // The path depends on the adapter: say which one ran.
    console.log(
      `adapter allows ${adapterMax} storage buffers per stage: checking ${adapterMax < 9 ? 'the refusal' : 'the raised limit'}`,
    );
    if (adapterMax < 9) {
      await expect(freshContext(files)).rejects.toThrow(GpuLimitError);
      return;
    }
    const ctx = await freshContext(files);
    devices.push(ctx.device);
    expect(ctx.maxStorageBuffersPerStage).toBe(9);
    const { scatter } = await createKernels(ctx.device, files, ['scatter'], 'test');
    expect(scatter.bindings).toHaveLength(9);
  });

  it('a pass that needs more storage buffers than the device allows fails, naming the pass and the limit', async () => {
    const { device, shaders } = await testGpu();
    const allowed = device.limits.maxStorageBuffersPerShaderStage;
    const files = withWideScatter(shaders, allowed + 1);
    const message = `pass "scatter" needs ${allowed + 1} storage buffers per shader stage (maxStorageBuffersPerShaderStage), but this device allows ${allowed}`;
    await expect(createKernels(device, files, ['scatter'], 'test')).rejects.toThrow(message);
    expect(() => gpuContextFromDevice(device, files)).toThrow(message);
  });
});

describe('GPU context from an existing device', () => {
  it('wraps the caller’s device, naming its adapter', async () => {
    const base = await testGpu();
    const ctx = gpuContextFromDevice(base.device, base.shaders, base.adapter?.info);
    expect(ctx.device).toBe(base.device);
    expect(ctx.adapterName).toBe(base.adapterName);
    expect(ctx.emulated).toBe(true);
    expect(ctx.maxStorageBuffersPerStage).toBe(base.device.limits.maxStorageBuffersPerShaderStage);
    expect(ctx.gpu).toBeUndefined();
  });

  it('rejects a device whose limits are too small, naming the limit (a compatibility-mode device, say)', async () => {
    const { device, shaders } = await testGpu();
    const limited = (limits: Partial<Record<string, number>>): GPUDevice =>
      ({ limits: limitsWith(device.limits, limits) }) as unknown as GPUDevice;
    expect(() => gpuContextFromDevice(limited({ maxStorageBuffersPerShaderStage: 4 }), shaders)).toThrow(
      /pass "\w+" needs \d+ storage buffers per shader stage \(maxStorageBuffersPerShaderStage\), but this device allows 4/,
    );
    expect(() => gpuContextFromDevice(limited({ maxComputeInvocationsPerWorkgroup: 128 }), shaders)).toThrow(
      /pass "scan\w+" needs 256 invocations per workgroup \(maxComputeInvocationsPerWorkgroup\)/,
    );
  });
});

describe('pipelines shared per device', () => {
  const solvers: GpuSolver[] = [];
  const devices: GPUDevice[] = [];
  afterAll(() => {
    solvers.forEach((s) => s.dispose());
    devices.forEach((d) => d.destroy());
  });

  it('a second solver on the device compiles nothing, and both match the CPU after a step', async () => {
    const ctx = await freshContext();
    devices.push(ctx.device);
    const counts = countCompilations(ctx.device);
    const setups = [
      buildScene({ ...damBreakScene(0.02), jitter: 0.1 }),
      buildScene({ ...damBreakScene(0.025), jitter: 0.2 }),
    ];
    const first = await GpuSolver.create(ctx, setups[0], { sort: 'counting' });
    solvers.push(first);
    expect(counts).toEqual({ modules: SOLVER_PASS_NAMES.length, pipelines: SOLVER_PASS_NAMES.length });
    // Its own context object on the same device, as a second caller would make it.
    const second = await GpuSolver.create(gpuContextFromDevice(ctx.device, ctx.shaders), setups[1], {
      sort: 'bitonic',
    });
    solvers.push(second);
    expect(counts).toEqual({ modules: SOLVER_PASS_NAMES.length, pipelines: SOLVER_PASS_NAMES.length });
    expect(cachedPassCount(ctx.device)).toBe(SOLVER_PASS_NAMES.length);
    expect(second.count).not.toBe(first.count);

    const cpus = setups.map((s) => new CpuSolver(s));
    const gpus = [first, second];
    for (let step = 0; step < 2; step++) {
      for (let i = 0; i < 2; i++) {
        cpus[i].updateForces();
        gpus[i].updateForces();
        const diff = compareForces(cpus[i], await gpus[i].readState());
        expect(diff.density, `solver ${i}, step ${step}`).toBeLessThan(1e-4);
        expect(diff.acceleration, `solver ${i}, step ${step}`).toBeLessThan(1e-3);
        gpus[i].step(cpus[i].step());
      }
    }
  });

  it('solvers created at the same time on a new device compile each pass once', async () => {
    const ctx = await freshContext();
    devices.push(ctx.device);
    const counts = countCompilations(ctx.device);
    const setup = buildScene(damBreakScene(0.025));
    const made = await Promise.all([GpuSolver.create(ctx, setup), GpuSolver.create(ctx, setup)]);
    solvers.push(...made);
    expect(counts).toEqual({ modules: SOLVER_PASS_NAMES.length, pipelines: SOLVER_PASS_NAMES.length });
  });
});

describe('Node adapter selection', () => {
  const root = mkdtempSync(join(tmpdir(), 'eoe-vulkan-'));
  afterAll(() => rmSync(root, { recursive: true, force: true }));
  const folder = (path: string, files: string[]): string => {
    const dir = join(root, path);
    mkdirSync(dir, { recursive: true });
    for (const f of files) writeFileSync(join(dir, f), '{}');
    return dir;
  };
  const linux = { platform: 'linux' as const, env: {} };

  it('finds a GPU only with a hardware driver manifest and a device node', () => {
    const mesa = folder('mesa/icd.d', [
      'intel_icd.x86_64.json',
      'radeon_icd.x86_64.json',
      'lvp_icd.x86_64.json',
    ]);
    const noDevices = folder('dev-empty', []);
    const noGpu = detectSystemGpu({ ...linux, icdDirs: [mesa], devDir: noDevices });
    expect(noGpu.found).toBe(false);
    expect(noGpu.reason).toMatch(/no GPU device/);

    const nvidia = folder('nvidia/icd.d', ['nvidia_icd.json']);
    const dev = folder('dev-nvidia', ['nvidia0', 'nvidiactl']);
    expect(detectSystemGpu({ ...linux, icdDirs: [nvidia], devDir: dev })).toMatchObject({ found: true });

    const lavapipeOnly = folder('lvp/icd.d', ['lvp_icd.x86_64.json']);
    folder('dev-dri/dri', ['renderD128']);
    const dri = join(root, 'dev-dri');
    expect(detectSystemGpu({ ...linux, icdDirs: [lavapipeOnly], devDir: dri }).found).toBe(false);
    expect(detectSystemGpu({ ...linux, icdDirs: [mesa], devDir: dri }).found).toBe(true);
  });

  it('follows a Vulkan driver set at startup and tries the native backend off Linux', () => {
    const none = { icdDirs: [], devDir: join(root, 'missing') };
    expect(
      detectSystemGpu({ ...none, platform: 'linux', env: { VK_ICD_FILENAMES: '/x/nvidia_icd.json' } }).found,
    ).toBe(true);
    expect(
      detectSystemGpu({ ...none, platform: 'linux', env: { VK_ICD_FILENAMES: '/x/vk_swiftshader_icd.json' } })
        .found,
    ).toBe(false);
    expect(detectSystemGpu({ ...none, platform: 'darwin', env: {} }).found).toBe(true);
  });

  it('auto falls back to SwiftShader, saying why, when the system adapter is missing or emulated', async () => {
    if (detectSystemGpu().found) {
      // Here the system adapter may well be a real GPU: the fallback cannot be forced.
      console.log('a system GPU is present: the SwiftShader fallback path was not exercised');
      return;
    }
    const messages: string[] = [];
    const ctx = await createNodeGpu({
      adapter: 'auto',
      detect: () => ({ found: true, reason: 'a GPU (pretended)' }),
      log: (m) => messages.push(m),
    });
    try {
      expect(ctx.selection.used).toBe('swiftshader');
      expect(ctx.adapterName).toMatch(/swiftshader/i);
      expect(messages).toHaveLength(1);
      expect(messages[0]).toMatch(/although a GPU \(pretended\); using SwiftShader/);
      expect(ctx.selection.reason).toMatch(
        /^auto: (no usable system adapter|the system adapter is .* a CPU emulation)/,
      );
    } finally {
      ctx.device.destroy();
    }
  });

  it('the test helper asks for SwiftShader; auto on this machine says what it chose', async () => {
    const ctx = await testGpu();
    expect(ctx.emulated).toBe(true);
    expect(ctx.adapterName).toMatch(/swiftshader/i);
    const messages: string[] = [];
    const auto = await createNodeGpu({ adapter: 'auto', log: (m) => messages.push(m) });
    try {
      expect(auto.selection.requested).toBe('auto');
      expect(auto.selection.reason).toMatch(/^auto: /);
      console.log(`auto chose ${auto.selection.used}: ${auto.selection.reason}`);
      if (!detectSystemGpu().found) {
        expect(auto.selection.used).toBe('swiftshader');
        expect(messages).toEqual([]);
      } else if (auto.selection.used === 'swiftshader') {
        expect(messages.join('\n')).toMatch(/using SwiftShader/);
      }
    } finally {
      auto.device.destroy();
    }
    await expect(
      createNodeGpu({ adapter: 'swiftshader', swiftshaderIcd: join(root, 'none.json') }),
    ).rejects.toThrow(/SwiftShader's Vulkan driver is missing/);
  });
});
