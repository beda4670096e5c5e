import { SHARED_STRUCTS } from './layout';

/**
 * WGSL sources by file name without `.wgsl` (the shared files plus one file per pass). How they are
 * loaded is the caller's choice, so the solver runs in Vite and in Node alike:
 * browserShaders.ts uses import.meta.glob (Vite inlines the text), nodeShaders.ts reads the
 * files with fs (tsx, Vitest, the CLI).
 */
export type ShaderFiles = Readonly<Record<string, string>>;

/** The solver's passes: file name = entry point = pipeline label suffix. */
export const SOLVER_PASS_NAMES = [
  'cellCount',
  'scanBlocks',
  'scanAddBlockSums',
  'scatter',
  'bitonicKeys',
  'bitonicStep',
  'findCellRanges',
  'reorder',
  'density',
  'forces',
  'bodyOffsetApply',
  'bodyForces',
  'bodyForceReduce',
  'bodyOffsetAdvance',
  'stepStats',
  'relaxSums',
  'relaxState',
  'relaxSteer',
  'integrate',
  'emit',
  'neighbourCount',
] as const;

/** Spray, foam and bubbles (GpuDiffuse), compiled only by a solver that has them. */
export const DIFFUSE_PASS_NAMES = ['diffuseSurface', 'diffuseSpawn', 'diffuseAdvect'] as const;

/** Every pass there is (each device is checked against all of them). */
export const PASS_NAMES = [...SOLVER_PASS_NAMES, ...DIFFUSE_PASS_NAMES] as const;

export type PassName = (typeof PASS_NAMES)[number];

/** Shared WGSL that a pass pulls in with a line `#include <name>.wgsl`: the 3x3x3 cell walk. */
export const INCLUDED_WGSL_NAMES = ['neighbourWalk'] as const;

/** The files that are no pass: common.wgsl (every pass gets it, no line needed) and the included ones. */
export const SHARED_WGSL_NAMES = ['common', ...INCLUDED_WGSL_NAMES] as const;

const INCLUDE_LINE = /^#include\s+(\S+)\.wgsl[ \t]*$/gm;

/**
 * A pass's text with each `#include <name>.wgsl` line replaced by that shared file, so a piece of
 * WGSL is written once and both loaders (Vite, fs) compile the same module. Shared files hold no
 * includes of their own (one level keeps the order of declarations obvious).
 */
export function expandIncludes(files: ShaderFiles, source: string): string {
  return source.replace(INCLUDE_LINE, (_line, name: string) => {
    const text = (INCLUDED_WGSL_NAMES as readonly string[]).includes(name) ? files[name] : undefined;
    if (text === undefined) throw new Error(`#include ${name}.wgsl: no such shared WGSL file was loaded`);
    if (/^#include\s/m.test(text)) throw new Error(`#include ${name}.wgsl: shared files include nothing`);
    return text;
  });
}

/** The module compiled for one pass: generated struct text, then common.wgsl, then the pass with its includes. */
export function assemblePass(files: ShaderFiles, name: PassName): string {
  const pass = files[name];
  const common = files.common;
  if (pass === undefined) throw new Error(`WGSL source for pass "${name}" was not loaded`);
  if (common === undefined) throw new Error('WGSL source common.wgsl was not loaded');
  const structs = SHARED_STRUCTS.map((s) => s.wgsl).join('\n');
  return `// generated from layout.ts\n${structs}\n${common}\n${expandIncludes(files, pass)}`;
}

/** `@group(0) @binding(N) var<...> name` declarations of a pass, as name by binding index. */
export function bindingNames(source: string): string[] {
  const names: string[] = [];
  const re = /@group\(0\)\s*@binding\((\d+)\)\s*var(?:<[^>]*>)?\s+(\w+)/g;
  for (const m of source.matchAll(re)) names[Number(m[1])] = m[2];
  for (let i = 0; i < names.length; i++) {
    if (names[i] === undefined) throw new Error(`binding ${i} is missing in a pass`);
  }
  return names;
}

/** Turns `{ './shaders/density.wgsl': text }` (a glob result or a directory listing) into ShaderFiles. */
export function shaderFilesFromPaths(byPath: Readonly<Record<string, string>>): ShaderFiles {
  const files: Record<string, string> = {};
  for (const [path, text] of Object.entries(byPath)) {
    const base = path.split('/').pop() ?? path;
    files[base.replace(/\.wgsl$/, '')] = text;
  }
  return files;
}
