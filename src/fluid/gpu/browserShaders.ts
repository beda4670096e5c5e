import { shaderFilesFromPaths, type ShaderFiles } from './shaderSources';

/** The WGSL passes for a Vite build: inlined at build time as raw strings (works in Vitest too). */
export const browserShaderFiles: ShaderFiles = shaderFilesFromPaths(
  import.meta.glob('./shaders/*.wgsl', { query: '?raw', import: 'default', eager: true }) as Record<
    string,
    string
  >,
);
