/**
 * Struct layouts defined once: each table yields the WGSL struct text that every pass is
 * compiled with and the byte offsets the TS side writes at, so the two cannot drift apart
 * (WebGPU-Ocean hand-counts its offsets). Alignment and size follow the WGSL spec's
 * host-shareable rules (vec3 aligns to 16 but occupies 12 bytes, so a scalar may follow it).
 */
export type FieldType = 'u32' | 'i32' | 'f32' | 'vec2u' | 'vec2f' | 'vec3u' | 'vec3f' | 'vec4u' | 'vec4f';

interface TypeInfo {
  size: number;
  align: number;
  wgsl: string;
  scalar: 'u32' | 'i32' | 'f32';
  components: number;
}

const TYPES: Record<FieldType, TypeInfo> = {
  u32: { size: 4, align: 4, wgsl: 'u32', scalar: 'u32', components: 1 },
  i32: { size: 4, align: 4, wgsl: 'i32', scalar: 'i32', components: 1 },
  f32: { size: 4, align: 4, wgsl: 'f32', scalar: 'f32', components: 1 },
  vec2u: { size: 8, align: 8, wgsl: 'vec2<u32>', scalar: 'u32', components: 2 },
  vec2f: { size: 8, align: 8, wgsl: 'vec2<f32>', scalar: 'f32', components: 2 },
  vec3u: { size: 12, align: 16, wgsl: 'vec3<u32>', scalar: 'u32', components: 3 },
  vec3f: { size: 12, align: 16, wgsl: 'vec3<f32>', scalar: 'f32', components: 3 },
  vec4u: { size: 16, align: 16, wgsl: 'vec4<u32>', scalar: 'u32', components: 4 },
  vec4f: { size: 16, align: 16, wgsl: 'vec4<f32>', scalar: 'f32', components: 4 },
};

export interface FieldLayout {
  name: string;
  type: FieldType;
  offset: number;
  /** Why the field exists; copied into the WGSL text as a comment. */
  doc?: string;
}

export interface StructLayout {
  name: string;
  fields: readonly FieldLayout[];
  /** Byte size, rounded up to 16 so the struct is valid in the uniform address space. */
  size: number;
  offsets: Readonly<Record<string, number>>;
  wgsl: string;
}

export type FieldSpec = readonly [name: string, type: FieldType, doc?: string];

const roundUp = (value: number, to: number): number => Math.ceil(value / to) * to;

export function defineStruct(name: string, specs: readonly FieldSpec[]): StructLayout {
  let offset = 0;
  let align = 4;
  const fields: FieldLayout[] = specs.map(([fieldName, type, doc]) => {
    const info = TYPES[type];
    offset = roundUp(offset, info.align);
    const field = { name: fieldName, type, offset, doc };
    offset += info.size;
    align = Math.max(align, info.align);
    return field;
  });
  const size = roundUp(roundUp(offset, align), 16);
  const offsets = Object.fromEntries(fields.map((f) => [f.name, f.offset]));
  const lines = fields.map(
    (f) => `  ${f.name}: ${TYPES[f.type].wgsl},${f.doc ? ` // ${f.doc}` : ''} (offset ${f.offset})`,
  );
  const wgsl = `struct ${name} {\n${lines.join('\n')}\n}\n`;
  return { name, fields, size, offsets, wgsl };
}

export type StructValues = Record<string, number | readonly number[] | boolean>;

/** Writes `values` at the table's offsets into `target` (a fresh buffer of layout.size when absent). */
export function writeStruct(layout: StructLayout, values: StructValues, target?: ArrayBuffer): ArrayBuffer {
  // A misspelt field would otherwise be silently left at zero.
  for (const key of Object.keys(values))
    if (!(key in layout.offsets)) throw new RangeError(`${layout.name} has no field "${key}"`);
  const buffer = target ?? new ArrayBuffer(layout.size);
  const view = new DataView(buffer);
  for (const f of layout.fields) {
    const value = values[f.name];
    if (value === undefined) continue;
    const info = TYPES[f.type];
    const list = typeof value === 'object' ? value : [Number(value)];
    if (list.length !== info.components)
      throw new RangeError(`${layout.name}.${f.name}: expected ${info.components} components`);
    list.forEach((v, k) => {
      const at = f.offset + 4 * k;
      if (info.scalar === 'f32') view.setFloat32(at, v, true);
      else if (info.scalar === 'u32') view.setUint32(at, v, true);
      else view.setInt32(at, v, true);
    });
  }
  return buffer;
}

/**
 * Bodies per solver on the GPU: the bodyForces pass keeps one force and torque per body per
 * thread (bodyForces.wgsl's MAX_BODIES must match).
 */
export const MAX_GPU_BODIES = 16;

/** Uniforms of the SPH passes: grid, kernel constants, material, the step's dt. */
export const SIM_PARAMS = defineStruct('SimParams', [
  ['count', 'u32', 'fluid particles'],
  ['boundaryCount', 'u32', 'boundary particles'],
  ['cellCount', 'u32', 'grid cells'],
  ['clampNegativePressure', 'u32', '1: p = max(p, 0)'],
  ['gridDims', 'vec3u', 'cells per axis'],
  ['cellSize', 'f32', 'cell edge = h'],
  ['gridOrigin', 'vec3f', 'domain.min'],
  ['h', 'f32', 'kernel support radius'],
  ['domainMin', 'vec3f', 'safety-net box'],
  ['h2', 'f32', 'h squared'],
  ['domainMax', 'vec3f', 'safety-net box'],
  ['densityCoefficient', 'f32', 'kappa 15 / (pi h^6): the density kernel, spiky'],
  ['gravity', 'vec3f', 'm/s^2'],
  ['pressureGradientCoefficient', 'f32', '-45 / (pi h^6) * pressureGradientCorrection'],
  ['particleMass', 'f32', 'kg'],
  ['restDensity', 'f32', 'rho0'],
  ['stiffness', 'f32', 'k in p = k (rho - rho0)'],
  ['viscosity', 'f32', 'mu'],
  ['viscosityLaplacianCoefficient', 'f32', '45 / (pi h^6)'],
  ['timeStep', 'f32', 'dt of this step, written every step'],
  ['stepEndTime', 'f32', 'the time this step ends at, written with timeStep'],
  ['escapeRecountSeconds', 'f32', 'a particle caught outside counts again this long after it last did'],
  ['restitution', 'f32', 'safety net: normal velocity kept'],
  ['artificialViscosityFactor', 'f32', '2 m alpha c h C_spiky (Monaghan, approaching pairs)'],
  ['noSlip', 'u32', '1: physical viscosity against resting wall samples'],
  ['boundaryPressureCoefficient', 'f32', 'pressureGradientCoefficient * boundaryPressureCorrection'],
  ['bodyCount', 'u32', 'rigid bodies (at most 16, MAX_GPU_BODIES)'],
  ['bodyPartialCount', 'u32', 'workgroups of the bodyForces pass: partials per body'],
  ['respawnMin', 'vec3f', 'open domains: recycled particles re-enter in this box'],
  ['openFaces', 'u32', 'bit 2a (min side) / 2a+1 (max side) of axis a: no wall there'],
  ['respawnDims', 'vec3u', 'slots per axis of the respawn lattice (spacing d)'],
  ['spacing', 'f32', 'lattice spacing d'],
  ['respawnVelocity', 'vec3f', 'along gravity, sqrt(2 |g| d)'],
  ['emitterCount', 'u32', 'emitters (at most 8)'],
  ['bodyPressureCoefficient', 'f32', 'pressureGradientCoefficient * bodyPressureCorrection'],
]);

/** One level of the multi-level prefix scan. */
export const SCAN_LEVEL = defineStruct('ScanLevel', [['length', 'u32', 'elements at this level']]);

/** One compare-exchange stage of the bitonic sort (stage k, distance j). */
export const BITONIC_STAGE = defineStruct('BitonicStage', [
  ['k', 'u32', 'size of the bitonic sequences being merged'],
  ['j', 'u32', 'compare distance'],
  ['pairCount', 'u32', 'padded length / 2'],
]);

/** FIRE's state (relaxation.ts) on the GPU: relaxState writes it each relaxing step, relaxSteer reads it. */
export const RELAX_STATE = defineStruct('RelaxState', [
  ['alpha', 'f32', 'the mixing factor'],
  ['keep', 'f32', 'this step: v <- keep v + toward a'],
  ['toward', 'f32', 'this step: alpha |v| / |a|, or 0 after a stop'],
  ['stepsSinceStop', 'u32', 'steps with P > 0 since the last stop'],
  ['stops', 'u32', 'stops so far (P <= 0)'],
]);

/** One emitter as the emit pass sees it this step (written by GpuSolver every step). */
export const EMITTER = defineStruct('Emitter', [
  ['position', 'vec3f', 'nozzle centre'],
  ['radius', 'f32', 'nozzle radius'],
  ['direction', 'vec3f', 'unit jet direction'],
  ['speed', 'f32', 'jet speed while on'],
  ['sinkMin', 'vec3f', 'particles are taken from this box'],
  ['pistonLength', 'f32', 'particles this far along the jet are held at its velocity'],
  ['sinkMax', 'vec3f', 'sink box'],
  ['diskStart', 'u32', 'first disk offset in emitterDisks'],
  ['diskCount', 'u32', 'particles per disk'],
  ['emitCount', 'u32', 'particles to take this step: disks x diskCount'],
  ['isOn', 'u32', '1 while on: the piston acts'],
  ['firstOffset', 'f32', 'axial offset of the first disk emitted this step'],
  ['spacing', 'f32', 'between successive disks (each one spacing further back)'],
]);

/** Uniforms of the diffuse passes (diffuse/diffuseParams.ts's DiffuseParams; GpuDiffuse writes them every step). */
export const DIFFUSE_PARAMS = defineStruct('DiffuseParams', [
  ['capacity', 'u32', 'ring slots'],
  ['step', 'u32', 'diffuse step: a key of the random draws, written every step'],
  ['seed', 'u32', 'key of the random draws'],
  ['timeStep', 'f32', 'dt of this step, written every step'],
  ['trappedAirMin', 'f32', 'clamp range of v_diff (m/s)'],
  ['trappedAirMax', 'f32', 'v_diff at which I_ta = 1'],
  ['waveCrestMin', 'f32', 'clamp range of the curvature'],
  ['waveCrestMax', 'f32', 'curvature at which I_wc = 1'],
  ['kineticMin', 'f32', 'clamp range of v^2 / 2 (J/kg)'],
  ['kineticMax', 'f32', 'v^2 / 2 at which I_k = 1'],
  ['trappedAirRate', 'f32', 'k_ta (1/s)'],
  ['waveCrestRate', 'f32', 'k_wc (1/s)'],
  ['sprayMaxNeighbours', 'u32', 'fewer fluid neighbours: spray'],
  ['bubbleMinNeighbours', 'u32', 'more fluid neighbours: a bubble'],
  ['buoyancy', 'f32', 'k_b'],
  [
    'dragShare',
    'f32',
    "share of a bubble's gap to the fluid's velocity closed this step, written every step",
  ],
  ['lifetimeMin', 'f32', "foam's lifetime (s) at birth, uniform in [min, max]"],
  ['lifetimeMax', 'f32', 'longest lifetime at birth (s)'],
  ['surfaceThreshold', 'f32', 'h |n| from which a fluid particle is on the surface'],
  ['crestAlignment', 'f32', 'a crest moves outwards: v.n / |v| at least this'],
  ['spawnRadius', 'f32', "r_V: radius of the spawn cylinder around a fluid particle's velocity (m)"],
]);

/** Every struct the shaders share, in the order they are emitted. */
export const SHARED_STRUCTS: readonly StructLayout[] = [
  SIM_PARAMS,
  RELAX_STATE,
  SCAN_LEVEL,
  BITONIC_STAGE,
  EMITTER,
  DIFFUSE_PARAMS,
];
