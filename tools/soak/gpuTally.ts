/**
 * The page's WebGPU memory, counted from the calls that allocate it: an init script wraps
 * GPUDevice.prototype.createBuffer / createTexture and their destroy() (and createBindGroup), and keeps the live bytes of
 * every buffer, ours (labelled by src/fluid/gpu and the jets, OUR_BUFFER_LABELS) apart from
 * Babylon's. A buffer dropped without destroy() leaves the tally when it is garbage-collected
 * (a FinalizationRegistry), and is counted as such: the soak forces a collection before it reads.
 */

/** What `window.eoeGpuTally()` returns. */
export interface GpuTally {
  ourBufferBytes: number;
  ourBuffers: number;
  babylonBufferBytes: number;
  babylonBuffers: number;
  /** Live textures (any owner; our code makes none directly, Babylon makes them for us). */
  textures: number;
  /** Buffers that were garbage-collected without destroy(), since the page opened. */
  collectedUndestroyed: number;
  /** Live bind groups (they have no destroy(): they go when garbage-collected). */
  bindGroups: number;
}

/**
 * Label patterns of the buffers we allocate: GpuSolver.* (solverBuffers, the prefix scan, the
 * stats and staging read-backs), GpuCountingSort.* / GpuBitonicSort.* (cellSorts), GpuDiffuse.*
 * (spray, foam, bubbles) and jet<i>.positions / velocities (render/waterSurface/jetStreams).
 */
export const OUR_BUFFER_LABELS = [
  '^GpuSolver\\.',
  '^GpuCountingSort\\.',
  '^GpuBitonicSort\\.',
  '^GpuDiffuse\\.',
  '^jet\\d+\\.',
];

declare global {
  interface Window {
    eoeGpuTally?: () => GpuTally;
  }
}

/**
 * The init script's text: installGpuTally called with the labels. tsx (esbuild's keepNames) wraps
 * named functions in a `__name(fn, "name")` helper that the page does not have: it is given one.
 */
export function gpuTallyScript(ourLabels: readonly string[] = OUR_BUFFER_LABELS): string {
  return `var __name = (fn) => fn;\n(${installGpuTally.toString()})(${JSON.stringify(ourLabels)});`;
}

/**
 * The tally itself (runs in the page before its scripts: it may use nothing from outside its body).
 * Without WebGPU (a WebGL2 page) it installs a tally that stays at zero.
 */
function installGpuTally(ourLabels: string[]): void {
  const ours = ourLabels.map((pattern) => new RegExp(pattern));
  const buffers = new Map<number, { bytes: number; ours: boolean }>();
  const textures = new Set<number>();
  let bindGroups = 0;
  const collectedGroups = new FinalizationRegistry<number>(() => bindGroups--);
  const ids = new WeakMap<object, number>();
  let nextId = 0;
  let collectedUndestroyed = 0;
  const collected = new FinalizationRegistry<{ id: number; buffer: boolean }>(({ id, buffer }) => {
    if (buffer ? buffers.delete(id) : textures.delete(id)) collectedUndestroyed += buffer ? 1 : 0;
  });
  const track = (object: object, buffer: boolean): number => {
    const id = nextId++;
    ids.set(object, id);
    collected.register(object, { id, buffer });
    return id;
  };
  if (typeof GPUDevice !== 'undefined') {
    const device = GPUDevice.prototype;
    const createBuffer = device.createBuffer;
    device.createBuffer = function (this: GPUDevice, descriptor: GPUBufferDescriptor) {
      const buffer = createBuffer.call(this, descriptor);
      const label = descriptor.label ?? '';
      buffers.set(track(buffer, true), { bytes: descriptor.size, ours: ours.some((re) => re.test(label)) });
      return buffer;
    };
    const destroyBuffer = GPUBuffer.prototype.destroy;
    GPUBuffer.prototype.destroy = function (this: GPUBuffer) {
      const id = ids.get(this);
      if (id !== undefined) buffers.delete(id);
      return destroyBuffer.call(this);
    };
    const createTexture = device.createTexture;
    device.createTexture = function (this: GPUDevice, descriptor: GPUTextureDescriptor) {
      const texture = createTexture.call(this, descriptor);
      textures.add(track(texture, false));
      return texture;
    };
    const createBindGroup = device.createBindGroup;
    device.createBindGroup = function (this: GPUDevice, descriptor: GPUBindGroupDescriptor) {
      const group = createBindGroup.call(this, descriptor);
      bindGroups++;
      collectedGroups.register(group, 0);
      return group;
    };
    const destroyTexture = GPUTexture.prototype.destroy;
    GPUTexture.prototype.destroy = function (this: GPUTexture) {
      const id = ids.get(this);
      if (id !== undefined) textures.delete(id);
      return destroyTexture.call(this);
    };
  }
  window.eoeGpuTally = () => {
    const tally: GpuTally = {
      ourBufferBytes: 0,
      ourBuffers: 0,
      babylonBufferBytes: 0,
      babylonBuffers: 0,
      textures: textures.size,
      collectedUndestroyed,
      bindGroups,
    };
    for (const b of buffers.values()) {
      if (b.ours) {
        tally.ourBufferBytes += b.bytes;
        tally.ourBuffers++;
      } else {
        tally.babylonBufferBytes += b.bytes;
        tally.babylonBuffers++;
      }
    }
    return tally;
  };
}
