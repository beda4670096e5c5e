/**
 * Asynchronous read-backs: the only way data leaves the GPU. Nothing here waits inside a step.
 * Latency: a read resolves once the GPU has finished every command submitted before it plus
 * the copy, i.e. one queue drain; measured in the benchmark (docs/gpu-solver.md).
 */

/** Grow-only staging buffer for probes and tests: copies several buffers, maps once. */
export class BufferReader {
  private staging: GPUBuffer | null = null;
  private queue: Promise<unknown> = Promise.resolve();

  constructor(
    private readonly device: GPUDevice,
    private readonly label: string,
  ) {}

  /** Copies of the first `size` bytes of each buffer, in order; calls run one after another. */
  read(sources: readonly { buffer: GPUBuffer; size: number }[]): Promise<ArrayBuffer[]> {
    const run = this.queue.then(() => this.readNow(sources));
    this.queue = run.catch(() => undefined);
    return run;
  }

  private async readNow(sources: readonly { buffer: GPUBuffer; size: number }[]): Promise<ArrayBuffer[]> {
    const offsets: number[] = [];
    let total = 0;
    for (const s of sources) {
      offsets.push(total);
      total += Math.ceil(s.size / 4) * 4;
    }
    if (!this.staging || this.staging.size < total) {
      this.staging?.destroy();
      this.staging = this.device.createBuffer({
        label: `${this.label}.staging`,
        size: Math.max(total, 16),
        usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST,
      });
    }
    const staging = this.staging;
    const encoder = this.device.createCommandEncoder({ label: `${this.label}.readback` });
    sources.forEach((s, k) => {
      if (s.size > 0) encoder.copyBufferToBuffer(s.buffer, 0, staging, offsets[k], Math.ceil(s.size / 4) * 4);
    });
    this.device.queue.submit([encoder.finish()]);
    await staging.mapAsync(GPUMapMode.READ, 0, Math.max(total, 16));
    const mapped = staging.getMappedRange(0, Math.max(total, 16));
    const out = sources.map((s, k) => mapped.slice(offsets[k], offsets[k] + s.size));
    staging.unmap();
    return out;
  }

  dispose(): void {
    this.staging?.destroy();
    this.staging = null;
  }
}

/** What stepStats.wgsl and integrate.wgsl leave in the stats buffer (bodyForceReduce appends the bodies). */
export interface StepStats {
  /** Step whose forces these are (the state before that step's integration). */
  step: number;
  maxSpeed: number;
  maxAcceleration: number;
  /** Particle-steps caught outside the domain, since the start. */
  escaped: number;
  /** Particles caught outside, each counted again only ESCAPE_RECOUNT_SECONDS after it last was (CpuSolver.escapedParticles). */
  escapedParticles: number;
  /** Non-finite components met, since the start. */
  nonFinite: number;
  /** Particles recycled through open faces, since the start. */
  recycled: number;
  /** Particles emitters took from their sinks, since the start. */
  emitted: number;
  /** The largest density in that step (kg/m³; Infinity where one was not finite). */
  maxDensity: number;
  /** The fluid's force and torque on each body in that step, and their sums over the averaging window. */
  bodies: BodyStats[];
  /** performance.now() when the read-back landed (what a pool's submission-to-read-back time ends at). */
  landedAt: number;
}

export interface BodyStats {
  force: [number, number, number];
  torque: [number, number, number];
  contacts: number;
  /** Σ F·dt and Σ τ·dt over the steps since beginForceAverage(), and their Σ dt. */
  impulse: [number, number, number];
  angularImpulse: [number, number, number];
  elapsed: number;
}

/** Bytes per body after the statistics: (force, contacts), (torque, 0), (Σ F·dt, Σ dt), (Σ τ·dt, 0). */
export const BODY_STATS_BYTES = 64;

/** maxV², maxA², escaped, nonFinite, recycled, emitted, max ρ, escaped particles: bodies start on a vec4. */
export const STATS_BYTES = 32;

/** Each body's BodyStats from the stats buffer's floats, after the 8 words of statistics. */
function parseBodyResults(f: Float32Array, bodies: number): StepStats['bodies'] {
  return Array.from({ length: bodies }, (_, k) => {
    const o = 8 + 16 * k;
    return {
      force: [f[o], f[o + 1], f[o + 2]],
      contacts: f[o + 3],
      torque: [f[o + 4], f[o + 5], f[o + 6]],
      impulse: [f[o + 8], f[o + 9], f[o + 10]],
      elapsed: f[o + 11],
      angularImpulse: [f[o + 12], f[o + 13], f[o + 14]],
    };
  });
}

/** The stats buffer's bytes (STATS_BYTES, then BODY_STATS_BYTES per body) as StepStats of `step`. */
export function parseStats(bytes: ArrayBuffer, step: number, bodies: number): Omit<StepStats, 'landedAt'> {
  const u = new Uint32Array(bytes);
  const f = new Float32Array(bytes);
  return {
    step,
    maxSpeed: Math.sqrt(f[0]),
    maxAcceleration: Math.sqrt(f[1]),
    escaped: u[2],
    nonFinite: u[3],
    recycled: u[4],
    emitted: u[5],
    maxDensity: f[6],
    escapedParticles: u[7],
    bodies: parseBodyResults(f, bodies),
  };
}

/**
 * A ring of small mappable buffers for the adaptive time step's v_max and a_max: each step
 * copies the stats into a free slot and maps it; the slot's result lands when the GPU has run
 * that step. If every slot is still in flight the step records no copy (the game loop never
 * waits); `latest` is then simply older.
 */
export class StatsRing {
  latest: StepStats | null = null;
  private readonly free: GPUBuffer[] = [];
  private readonly pending: Promise<void>[] = [];
  private readonly all: GPUBuffer[] = [];

  private readonly bytes: number;

  /** `bodies`: rigid bodies whose (force, torque) follow the 16 bytes of statistics. */
  constructor(
    device: GPUDevice,
    slots = 3,
    private readonly bodies = 0,
  ) {
    this.bytes = STATS_BYTES + BODY_STATS_BYTES * bodies;
    for (let s = 0; s < slots; s++) {
      const b = device.createBuffer({
        label: `GpuSolver.statsReadback${s}`,
        size: this.bytes,
        usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST,
      });
      this.free.push(b);
      this.all.push(b);
    }
  }

  /** Records a copy into a free slot; returns the slot to map after submit, or null. */
  record(encoder: GPUCommandEncoder, stats: GPUBuffer): GPUBuffer | null {
    const slot = this.free.pop() ?? null;
    if (slot) encoder.copyBufferToBuffer(stats, 0, slot, 0, this.bytes);
    return slot;
  }

  /** Starts the asynchronous map of a slot recorded for `step` (call after queue.submit). */
  map(slot: GPUBuffer, step: number): void {
    const onMapped = (): void => {
      const bytes = slot.getMappedRange().slice(0);
      slot.unmap();
      this.free.push(slot);
      if (!this.latest || step >= this.latest.step)
        this.latest = { ...parseStats(bytes, step, this.bodies), landedAt: performance.now() };
    };
    const done: Promise<void> = slot
      .mapAsync(GPUMapMode.READ)
      .then(onMapped, () => undefined) // rejected: destroyed while mapping (dispose)
      .then(() => {
        this.pending.splice(this.pending.indexOf(done), 1);
      });
    this.pending.push(done);
  }

  get inFlight(): number {
    return this.pending.length;
  }

  /** Waits until at most `count` reads are in flight (the CLI's throttle; the game does not call it). */
  async drainTo(count = 0): Promise<void> {
    while (this.pending.length > count) await this.pending[0];
  }

  dispose(): void {
    for (const b of this.all) b.destroy();
  }
}
