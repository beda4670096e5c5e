import { describe, expect, it } from 'vitest';
import { WgslReflect } from 'wgsl_reflect/wgsl_reflect.module.js';
import { browserShaderFiles } from '../../../../src/fluid/gpu/browserShaders';
import { loadShaderFilesFromDisk } from '../../../../src/fluid/gpu/nodeShaders';
import { passNeeds, storageBufferCount } from '../../../../src/fluid/gpu/limits';
import {
  PASS_NAMES,
  SHARED_WGSL_NAMES,
  assemblePass,
  bindingNames,
  expandIncludes,
} from '../../../../src/fluid/gpu/shaderSources';

describe('WGSL sources', () => {
  it('load the same through Vite (import.meta.glob) and through fs', () => {
    const disk = loadShaderFilesFromDisk();
    expect(Object.keys(browserShaderFiles).sort()).toEqual(Object.keys(disk).sort());
    for (const name of Object.keys(disk)) expect(browserShaderFiles[name]).toBe(disk[name]);
  });

  it('one file per pass, one entry point named as the file', () => {
    const files = loadShaderFilesFromDisk();
    expect(Object.keys(files).sort()).toEqual([...PASS_NAMES, ...SHARED_WGSL_NAMES].sort());
    for (const name of PASS_NAMES) {
      const entries = [...files[name].matchAll(/@compute[^]*?fn\s+(\w+)/g)].map((m) => m[1]);
      expect(entries, name).toEqual([name]);
      expect(files[name].length, `${name} should stay small`).toBeLessThan(150 * 100);
      expect(files[name].split('\n').length, name).toBeLessThan(150);
      expect(bindingNames(assemblePass(files, name)).length).toBeGreaterThan(0);
    }
    for (const name of SHARED_WGSL_NAMES) expect(files[name], name).not.toMatch(/@compute/);
  });

  it('write the neighbour walk once: passes include neighbourWalk.wgsl, none walks the cells itself', () => {
    const files = loadShaderFilesFromDisk();
    const walkers = PASS_NAMES.filter((name) => files[name].includes('#include neighbourWalk.wgsl'));
    expect(walkers.sort()).toEqual(
      [
        'bodyForces',
        'density',
        'diffuseAdvect',
        'diffuseSpawn',
        'diffuseSurface',
        'forces',
        'neighbourCount',
      ].sort(),
    );
    for (const name of PASS_NAMES) {
      expect(files[name], name).not.toMatch(/neighbourLo|neighbourHi|rowBase/);
      const code = assemblePass(files, name);
      expect(code, name).not.toMatch(/^#include/m);
      expect(code.split('fn walkNeighbourRows(').length - 1, name).toBe(walkers.includes(name) ? 1 : 0);
    }
  });

  it('expand an include line into the shared file, and refuse unknown or nested ones', () => {
    const files = { neighbourWalk: 'fn walk() {}', common: '' };
    expect(expandIncludes(files, 'a\n#include neighbourWalk.wgsl\nb')).toBe('a\nfn walk() {}\nb');
    expect(expandIncludes(files, '// #include neighbourWalk.wgsl')).toBe('// #include neighbourWalk.wgsl');
    expect(() => expandIncludes(files, '#include missing.wgsl')).toThrow(/missing\.wgsl/);
    expect(() => expandIncludes(files, '#include common.wgsl')).toThrow(/common\.wgsl/);
    const nested = { ...files, neighbourWalk: '#include neighbourWalk.wgsl' };
    expect(() => expandIncludes(nested, '#include neighbourWalk.wgsl')).toThrow(/include nothing/);
  });

  // The solver reads bindings with regular expressions at run time (shaderSources.ts, limits.ts):
  // a WGSL parser would double the GPU chunk of the bundle. wgsl_reflect, a real WGSL parser,
  // checks here that they read every pass as it does.
  it('the binding readers agree with a WGSL parser (wgsl_reflect) on every pass', () => {
    const files = loadShaderFilesFromDisk();
    for (const name of PASS_NAMES) {
      const code = assemblePass(files, name);
      const reflect = new WgslReflect(code);
      const groups = reflect.getBindGroups();
      expect(groups.length, `${name}: bind groups`).toBe(1);
      const parsed: string[] = [];
      for (const v of groups[0]) parsed[v.binding] = v.name;
      expect(bindingNames(code), name).toEqual(parsed);
      const needs = passNeeds(code);
      expect(storageBufferCount(code), name).toBe(reflect.storage.length);
      expect(needs.maxStorageBuffersPerShaderStage, name).toBe(reflect.storage.length);
      expect(needs.maxUniformBuffersPerShaderStage, name).toBe(reflect.uniforms.length);
      const entry = reflect.entry.compute.find((f) => f.name === name);
      expect(entry?.workgroupSize, `${name}: @workgroup_size`).toBeTruthy();
      const [x, y, z] = entry?.workgroupSize ?? [0, 0, 0];
      expect(
        [needs.maxComputeWorkgroupSizeX, needs.maxComputeWorkgroupSizeY, needs.maxComputeWorkgroupSizeZ],
        name,
      ).toEqual([x, y, z]);
      expect(needs.maxComputeInvocationsPerWorkgroup, name).toBe(x * y * z);
    }
  });
});
