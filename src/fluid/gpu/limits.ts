import { assemblePass, PASS_NAMES, type PassName, type ShaderFiles } from './shaderSources';

/** The device limits a pass's WGSL can exceed, read from its declarations (passNeeds). */
export const PASS_LIMIT_NAMES = [
  'maxStorageBuffersPerShaderStage',
  'maxUniformBuffersPerShaderStage',
  'maxComputeWorkgroupSizeX',
  'maxComputeWorkgroupSizeY',
  'maxComputeWorkgroupSizeZ',
  'maxComputeInvocationsPerWorkgroup',
  'maxComputeWorkgroupStorageSize',
] as const;

export type PassLimitName = (typeof PASS_LIMIT_NAMES)[number];

/** What one pass asks of a device, by the name of the limit it must fit. */
export type PassNeeds = Record<PassLimitName, number>;

/** The same limits as a device or adapter reports them (GPUSupportedLimits, or a plain object in tests). */
export type PassLimits = Readonly<Record<PassLimitName, number>>;

/** WebGPU's default ("core") values: every core device has at least these, asked for or not. */
export const WEBGPU_DEFAULT_LIMITS: PassLimits = {
  maxStorageBuffersPerShaderStage: 8,
  maxUniformBuffersPerShaderStage: 12,
  maxComputeWorkgroupSizeX: 256,
  maxComputeWorkgroupSizeY: 256,
  maxComputeWorkgroupSizeZ: 64,
  maxComputeInvocationsPerWorkgroup: 256,
  maxComputeWorkgroupStorageSize: 16384,
};

const WHAT: Record<PassLimitName, string> = {
  maxStorageBuffersPerShaderStage: 'storage buffers per shader stage',
  maxUniformBuffersPerShaderStage: 'uniform buffers per shader stage',
  maxComputeWorkgroupSizeX: 'threads along x per workgroup',
  maxComputeWorkgroupSizeY: 'threads along y per workgroup',
  maxComputeWorkgroupSizeZ: 'threads along z per workgroup',
  maxComputeInvocationsPerWorkgroup: 'invocations per workgroup',
  maxComputeWorkgroupStorageSize: 'bytes of workgroup memory',
};

/** A pass that does not fit a device's (or adapter's) limit; the message names the pass and the limit. */
export class GpuLimitError extends Error {
  constructor(
    readonly pass: PassName,
    readonly limit: PassLimitName,
    readonly needed: number,
    readonly allowed: number,
    holder = 'this device',
  ) {
    const hint =
      limit === 'maxStorageBuffersPerShaderStage'
        ? 'split the pass, or use a device that allows more'
        : 'use a device that allows more';
    super(
      `pass "${pass}" needs ${needed} ${WHAT[limit]} (${limit}), but ${holder} allows ${allowed}: ${hint}`,
    );
    this.name = 'GpuLimitError';
  }
}

function stripComments(code: string): string {
  return code.replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/[^\n]*/g, '');
}

/** `var<storage, …>` bindings declared in a pass (read-only ones count too). */
export function storageBufferCount(code: string): number {
  return [...stripComments(code).matchAll(/@group\(\d+\)\s*@binding\(\d+\)\s*var<storage\b/g)].length;
}

/** `const NAME[: type] = 123u;` integer constants, to resolve `@workgroup_size(NAME)` and array lengths. */
function integerConstants(code: string): Map<string, number> {
  const consts = new Map<string, number>();
  for (const m of code.matchAll(/\bconst\s+(\w+)\s*(?::\s*\w+\s*)?=\s*(0x[0-9a-fA-F]+|\d+)[iu]?\s*;/g)) {
    consts.set(m[1], Number(m[2]));
  }
  return consts;
}

function resolveInteger(text: string, consts: Map<string, number>): number | undefined {
  const t = text.trim();
  const literal = /^(0x[0-9a-fA-F]+|\d+)[iu]?$/.exec(t);
  if (literal) return Number(literal[1]);
  return consts.get(t);
}

/** Byte size of a workgroup variable's type (scalars, atomics, vectors, fixed arrays); undefined if not understood. */
function typeBytes(type: string, consts: Map<string, number>): { size: number; align: number } | undefined {
  const t = type.replace(/\s+/g, '');
  if (/^(f32|u32|i32|atomic<(u32|i32)>)$/.test(t)) return { size: 4, align: 4 };
  if (/^f16$/.test(t)) return { size: 2, align: 2 };
  const vec = /^vec([234])(?:<(f32|u32|i32)>|[fui])$/.exec(t);
  if (vec) {
    const n = Number(vec[1]);
    return { size: 4 * n, align: n === 2 ? 8 : 16 };
  }
  const array = /^array<(.+),([^,<>]+)>$/.exec(t);
  if (array) {
    const element = typeBytes(array[1], consts);
    const length = resolveInteger(array[2], consts);
    if (!element || length === undefined) return undefined;
    const stride = Math.ceil(element.size / element.align) * element.align;
    return { size: stride * length, align: element.align };
  }
  return undefined;
}

/**
 * The limits one assembled pass needs: storage and uniform bindings counted from the
 * `@group @binding var<…>` declarations (as bindingNames reads them), the workgroup size of its
 * `@workgroup_size` (integer literals or integer `const`s), and the bytes of its `var<workgroup>`
 * variables. What cannot be read this way counts as 0 here and is left to pipeline creation.
 */
export function passNeeds(code: string): PassNeeds {
  const src = stripComments(code);
  const consts = integerConstants(src);
  const uniforms = [...src.matchAll(/@group\(\d+\)\s*@binding\(\d+\)\s*var<uniform\b/g)].length;
  const size = [0, 0, 0];
  for (const m of src.matchAll(/@workgroup_size\(([^)]*)\)/g)) {
    const dims = m[1].split(',').map((d) => resolveInteger(d, consts));
    dims.forEach((d, i) => {
      if (i < 3 && d !== undefined) size[i] = Math.max(size[i], d);
    });
    for (let i = dims.length; i < 3; i++) size[i] = Math.max(size[i], 1);
  }
  let workgroupBytes = 0;
  for (const m of src.matchAll(/var<workgroup>\s+\w+\s*:\s*([^;=]+);/g)) {
    workgroupBytes += typeBytes(m[1], consts)?.size ?? 0;
  }
  return {
    maxStorageBuffersPerShaderStage: storageBufferCount(src),
    maxUniformBuffersPerShaderStage: uniforms,
    maxComputeWorkgroupSizeX: size[0],
    maxComputeWorkgroupSizeY: size[1],
    maxComputeWorkgroupSizeZ: size[2],
    maxComputeInvocationsPerWorkgroup: size[0] * size[1] * size[2],
    maxComputeWorkgroupStorageSize: workgroupBytes,
  };
}

/** passNeeds of each pass as assembled (layout structs + common.wgsl + the pass). */
export function solverNeeds(
  shaders: ShaderFiles,
  names: readonly PassName[] = PASS_NAMES,
): Record<PassName, PassNeeds> {
  const needs: Partial<Record<PassName, PassNeeds>> = {};
  for (const name of names) needs[name] = passNeeds(assemblePass(shaders, name));
  return needs as Record<PassName, PassNeeds>;
}

/** The largest need over the passes, per limit, and the pass that needs it. */
export function largestNeeds(
  needs: Partial<Record<PassName, PassNeeds>>,
): Record<PassLimitName, { needed: number; pass: PassName | undefined }> {
  const largest = Object.fromEntries(
    PASS_LIMIT_NAMES.map((l) => [l, { needed: 0, pass: undefined as PassName | undefined }]),
  ) as Record<PassLimitName, { needed: number; pass: PassName | undefined }>;
  for (const [pass, need] of Object.entries(needs) as [PassName, PassNeeds][]) {
    for (const l of PASS_LIMIT_NAMES) {
      if (need[l] > largest[l].needed) largest[l] = { needed: need[l], pass };
    }
  }
  return largest;
}

/** Throws GpuLimitError for the first limit (in PASS_LIMIT_NAMES order) that a pass exceeds. */
export function checkPassLimits(
  limits: PassLimits,
  needs: Partial<Record<PassName, PassNeeds>>,
  holder = 'this device',
): void {
  const largest = largestNeeds(needs);
  for (const l of PASS_LIMIT_NAMES) {
    const { needed, pass } = largest[l];
    if (pass !== undefined && needed > limits[l]) throw new GpuLimitError(pass, l, needed, limits[l], holder);
  }
}
