import { readdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { shaderFilesFromPaths, type ShaderFiles } from './shaderSources';

/** The WGSL passes read from src/fluid/gpu/shaders with fs: for tsx and Node (no bundler). */
export function loadShaderFilesFromDisk(): ShaderFiles {
  const dir = fileURLToPath(new URL('./shaders/', import.meta.url));
  const byPath: Record<string, string> = {};
  for (const name of readdirSync(dir)) {
    if (name.endsWith('.wgsl')) byPath[name] = readFileSync(dir + name, 'utf8');
  }
  return shaderFilesFromPaths(byPath);
}
