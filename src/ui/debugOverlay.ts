import { h } from './dom';

export interface DebugInfo {
  fps: number;
  /** The engine and adapter, as the boot label says them. */
  device: string;
  /** Wall milliseconds the pools took in the last tick (on the GPU: recording and submitting). */
  fluidMsPerTick: number;
  pools: {
    id: string;
    solver: string;
    /** A CPU pool's kernels (wasm or js). */
    kernels?: string;
    particles: number;
    subSteps: number;
    heldTicks: number;
    simulatedSeconds: number;
    failure?: string;
    sleeping?: boolean;
    /** `auto` water quality's choice (× medium's spacing) and why. */
    auto?: { spacingScale: number; reason: string };
  }[];
}

/**
 * F3: fps, the device, and per pool its solver, particles, sub-steps, held ticks and why it has no
 * water if its rebuild failed, with the fluid's milliseconds per tick. Plain text in a <pre>,
 * rewritten only while shown.
 */
export class DebugOverlay {
  readonly element: HTMLElement;
  private shown = false;

  constructor(parent: HTMLElement) {
    this.element = h('pre', { id: 'debug-overlay', class: 'debug-overlay hidden' });
    parent.append(this.element);
  }

  get visible(): boolean {
    return this.shown;
  }

  toggle(): void {
    this.shown = !this.shown;
    this.element.classList.toggle('hidden', !this.shown);
  }

  update(info: DebugInfo): void {
    if (!this.shown) return;
    const auto = info.pools.find((p) => p.auto)?.auto;
    const lines = [
      `${info.fps.toFixed(0)} fps · ${info.device}`,
      `fluid ${info.fluidMsPerTick.toFixed(2)} ms/tick`,
      ...(auto ? [`auto quality: ${auto.spacingScale.toFixed(2)}× medium's spacing (${auto.reason})`] : []),
      ...info.pools.map(
        (p) =>
          `${p.id}: ${p.solver}${p.kernels ? ` (${p.kernels})` : ''}, ${p.particles.toLocaleString('en')} particles, ${p.subSteps} sub-steps` +
          `, ${p.simulatedSeconds.toFixed(1)} s simulated${p.heldTicks ? `, ${p.heldTicks} ticks held` : ''}` +
          (p.sleeping ? ', asleep' : '') +
          (p.failure ? `, no water: ${p.failure}` : ''),
      ),
    ];
    const text = lines.join('\n');
    if (this.element.textContent !== text) this.element.textContent = text;
  }
}
