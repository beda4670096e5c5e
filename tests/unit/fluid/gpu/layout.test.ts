import { describe, expect, it } from 'vitest';
import {
  BITONIC_STAGE,
  SCAN_LEVEL,
  SHARED_STRUCTS,
  SIM_PARAMS,
  defineStruct,
  writeStruct,
  type StructLayout,
} from '../../../../src/fluid/gpu/layout';
import { testGpu } from './gpuContext';

const COMPONENTS: Record<string, number> = { vec2: 2, vec3: 3, vec4: 4 };

function components(type: string): number {
  return COMPONENTS[type.slice(0, 4)] ?? 1;
}

/** A shader that copies every field of `layout`, component by component, as raw bits into `out`. */
function echoShader(layout: StructLayout): { code: string; words: number } {
  const lines: string[] = [];
  let k = 0;
  for (const f of layout.fields) {
    const n = components(f.type);
    for (let c = 0; c < n; c++) {
      const value = n === 1 ? `u.${f.name}` : `u.${f.name}[${c}]`;
      lines.push(`  out[${k++}] = bitcast<u32>(${value});`);
    }
  }
  const code = `${layout.wgsl}
@group(0) @binding(0) var<uniform> u: ${layout.name};
@group(0) @binding(1) var<storage, read_write> out: array<u32>;
@compute @workgroup_size(1)
fn main() {
${lines.join('\n')}
}`;
  return { code, words: k };
}

describe('struct layout table', () => {
  it('follows the WGSL alignment rules (vec3 aligns to 16, a scalar may fill its 4th word)', () => {
    const s = defineStruct('T', [
      ['a', 'u32'],
      ['b', 'vec3f'],
      ['c', 'f32'],
      ['d', 'vec2u'],
      ['e', 'vec4f'],
    ]);
    expect(s.offsets).toEqual({ a: 0, b: 16, c: 28, d: 32, e: 48 });
    expect(s.size).toBe(64);
    expect(s.wgsl).toContain('b: vec3<f32>,');
    expect(SIM_PARAMS.offsets.gridDims).toBe(16);
    expect(SIM_PARAMS.offsets.cellSize).toBe(28);
    expect(SIM_PARAMS.size % 16).toBe(0);
  });

  it('writeStruct puts each value at its offset', () => {
    const view = new DataView(writeStruct(SIM_PARAMS, { count: 7, gravity: [0, -9.81, 0], h: 0.5 }));
    expect(view.getUint32(SIM_PARAMS.offsets.count, true)).toBe(7);
    expect(view.getFloat32(SIM_PARAMS.offsets.gravity + 4, true)).toBeCloseTo(-9.81, 5);
    expect(view.getFloat32(SIM_PARAMS.offsets.h, true)).toBe(0.5);
  });

  for (const layout of SHARED_STRUCTS) {
    it(`the WGSL compiler reads ${layout.name} at the table's byte offsets`, async () => {
      const { device } = await testGpu();
      const { code, words } = echoShader(layout);
      // Distinct bit patterns per word: word i holds 0x1000 + i as u32 or i + 0.5 as f32.
      const values: Record<string, number[]> = {};
      const expected: number[] = [];
      const bits = new DataView(new ArrayBuffer(4));
      let k = 0;
      for (const f of layout.fields) {
        values[f.name] = [];
        for (let c = 0; c < components(f.type); c++, k++) {
          const isFloat = f.type.endsWith('f') || f.type === 'f32';
          const v = isFloat ? k + 0.5 : 0x1000 + k;
          values[f.name].push(v);
          if (isFloat) bits.setFloat32(0, v, true);
          else bits.setUint32(0, v, true);
          expected.push(bits.getUint32(0, true));
        }
      }
      const scalarValues = Object.fromEntries(
        Object.entries(values).map(([name, list]) => [name, list.length === 1 ? list[0] : list]),
      );
      const uniform = device.createBuffer({
        size: layout.size,
        usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST,
      });
      device.queue.writeBuffer(uniform, 0, writeStruct(layout, scalarValues));
      const out = device.createBuffer({
        size: 4 * words,
        usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_SRC,
      });
      const read = device.createBuffer({
        size: 4 * words,
        usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST,
      });
      const module = device.createShaderModule({ code });
      const info = await module.getCompilationInfo();
      expect(info.messages.filter((m) => m.type === 'error').map((m) => m.message)).toEqual([]);
      const pipeline = device.createComputePipeline({
        layout: 'auto',
        compute: { module, entryPoint: 'main' },
      });
      const bindGroup = device.createBindGroup({
        layout: pipeline.getBindGroupLayout(0),
        entries: [
          { binding: 0, resource: { buffer: uniform } },
          { binding: 1, resource: { buffer: out } },
        ],
      });
      const encoder = device.createCommandEncoder();
      const pass = encoder.beginComputePass();
      pass.setPipeline(pipeline);
      pass.setBindGroup(0, bindGroup);
      pass.dispatchWorkgroups(1);
      pass.end();
      encoder.copyBufferToBuffer(out, 0, read, 0, 4 * words);
      device.queue.submit([encoder.finish()]);
      await read.mapAsync(GPUMapMode.READ);
      const got = Array.from(new Uint32Array(read.getMappedRange().slice(0)));
      read.unmap();
      [uniform, out, read].forEach((b) => b.destroy());
      expect(got).toEqual(expected);
    });
  }

  it('has the uniform structs of every pass', () => {
    expect(SHARED_STRUCTS).toContain(SCAN_LEVEL);
    expect(SHARED_STRUCTS).toContain(BITONIC_STAGE);
  });
});
