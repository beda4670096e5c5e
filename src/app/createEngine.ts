import type { AbstractEngine } from '@babylonjs/core/Engines/abstractEngine';
import { Engine } from '@babylonjs/core/Engines/engine';
import { WebGPUEngine } from '@babylonjs/core/Engines/webgpuEngine';

export type EngineKind = 'webgpu' | 'webgl2';

export interface EngineChoice {
  engine: AbstractEngine;
  kind: EngineKind;
  /** Human-readable adapter name (e.g. "SwiftShader"), when the browser tells it. */
  adapter: string;
  /** Why WebGPU was not used, when it was not. */
  fallbackReason?: string;
}

/** Describes a WebGPU adapter the way a player would want to read it. */
function describeAdapter(adapter: GPUAdapter): string {
  const info = adapter.info;
  return (
    [info?.vendor, info?.architecture, info?.description].filter((s) => s && s.length > 0).join(' ') ||
    'unknown'
  );
}

/**
 * WebGPU when `navigator.gpu` yields an adapter, else WebGL2. The adapter is
 * requested here (not only inside Babylon) so the page can say which one runs.
 */
export async function createEngine(canvas: HTMLCanvasElement): Promise<EngineChoice> {
  let fallbackReason = 'navigator.gpu is not available';
  if (typeof navigator !== 'undefined' && 'gpu' in navigator && navigator.gpu) {
    try {
      const adapter = await navigator.gpu.requestAdapter();
      if (adapter) {
        const engine = new WebGPUEngine(canvas, { antialias: true, adaptToDeviceRatio: true });
        await engine.initAsync();
        return { engine, kind: 'webgpu', adapter: describeAdapter(adapter) };
      }
      fallbackReason = 'navigator.gpu returned no adapter';
    } catch (error) {
      fallbackReason = `WebGPU failed to start: ${(error as Error).message}`;
    }
  }
  const engine = new Engine(canvas, true, { preserveDrawingBuffer: true, stencil: true });
  const gl = (engine as Engine)._gl as WebGL2RenderingContext | undefined;
  const adapter = gl ? String(gl.getParameter(gl.RENDERER)) : 'unknown';
  return { engine, kind: 'webgl2', adapter, fallbackReason };
}
