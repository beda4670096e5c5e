import type { WaterViewSource } from './waterView';
import { JetParticles, type JetShape } from './jetParticles';

/**
 * The dry-land geysers' jets on the GPU: one JetParticles per geyser, its two arrays written into
 * buffers of their own each frame (≈100 KB a jet) and handed to the WaterView as more sources, so
 * the surface pass draws them as it draws the pools. Made with the view, so a lost device rebuilds
 * them with it.
 */
export class JetStreams {
  readonly sources: WaterViewSource[];
  private readonly jets: { particles: JetParticles; positions: GPUBuffer; velocities: GPUBuffer }[];

  constructor(
    private readonly device: GPUDevice,
    shapes: readonly JetShape[],
    gravity: number,
  ) {
    const usage = GPUBufferUsage.STORAGE | GPUBufferUsage.VERTEX | GPUBufferUsage.COPY_DST;
    this.jets = shapes.map((shape, i) => {
      const particles = new JetParticles(shape, gravity);
      const bytes = particles.positions.byteLength;
      return {
        particles,
        positions: device.createBuffer({ label: `jet${i}.positions`, size: bytes, usage }),
        velocities: device.createBuffer({ label: `jet${i}.velocities`, size: bytes, usage }),
      };
    });
    this.sources = this.jets.map(({ particles, positions, velocities }, i) => ({
      id: `jet${i}`,
      positions,
      velocities,
      count: particles.count,
      spacing: particles.spacing,
    }));
  }

  /** The jets at `seconds` of level time, written to their buffers. */
  update(seconds: number): void {
    for (const { particles, positions, velocities } of this.jets) {
      particles.update(seconds);
      this.device.queue.writeBuffer(positions, 0, particles.positions);
      this.device.queue.writeBuffer(velocities, 0, particles.velocities);
    }
  }

  dispose(): void {
    for (const { positions, velocities } of this.jets) {
      positions.destroy();
      velocities.destroy();
    }
  }
}
