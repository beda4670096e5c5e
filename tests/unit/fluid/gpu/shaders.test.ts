import { describe, expect, it } from 'vitest';
import { browserShaderFiles } from '../../../../src/fluid/gpu/browserShaders';
import { loadShaderFilesFromDisk } from '../../../../src/fluid/gpu/nodeShaders';
import { PASS_NAMES, assemblePass, bindingNames } from '../../../../src/fluid/gpu/shaderSources';

describe('WGSL sources', () => {
  it('load the same through Vite (import.meta.glob) and through fs', () => {
    const disk = loadShaderFilesFromDisk();
    expect(Object.keys(browserShaderFiles).sort()).toEqual(Object.keys(disk).sort());
    for (const name of Object.keys(disk)) expect(browserShaderFiles[name]).toBe(disk[name]);
  });

  it('one file per pass, one entry point named as the file', () => {
    const files = loadShaderFilesFromDisk();
    expect(Object.keys(files).sort()).toEqual([...PASS_NAMES, 'common'].sort());
    for (const name of PASS_NAMES) {
      const entries = [...files[name].matchAll(/@compute[^]*?fn\s+(\w+)/g)].map((m) => m[1]);
      expect(entries, name).toEqual([name]);
      expect(files[name].length, `${name} should stay small`).toBeLessThan(150 * 100);
      expect(files[name].split('\n').length, name).toBeLessThan(150);
      expect(bindingNames(assemblePass(files, name)).length).toBeGreaterThan(0);
    }
    expect(files.common).not.toMatch(/@compute/);
  });
});
