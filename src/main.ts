import { createEngine } from './app/createEngine';
import { createPlaceholderScene } from './app/placeholderScene';

/** What the page reports about itself, for players (the label) and tests (`window.eoeBoot`). */
export interface BootReport {
  engine: 'webgpu' | 'webgl2';
  adapter: string;
  fallbackReason?: string;
  framesRendered: number;
}

declare global {
  interface Window {
    eoeBoot?: BootReport;
  }
}

async function main(): Promise<void> {
  const canvas = document.getElementById('render-canvas') as HTMLCanvasElement;
  const label = document.getElementById('engine-label') as HTMLDivElement;
  const choice = await createEngine(canvas);
  const report: BootReport = {
    engine: choice.kind,
    adapter: choice.adapter,
    fallbackReason: choice.fallbackReason,
    framesRendered: 0,
  };
  window.eoeBoot = report;
  label.textContent = `${choice.kind === 'webgpu' ? 'WebGPU' : 'WebGL2'} · ${choice.adapter}`;

  const scene = createPlaceholderScene(choice.engine, canvas);
  choice.engine.runRenderLoop(() => {
    scene.render();
    report.framesRendered++;
  });
  window.addEventListener('resize', () => choice.engine.resize());
}

main().catch((error: unknown) => {
  const label = document.getElementById('engine-label');
  if (label) label.textContent = `Failed to start: ${(error as Error).message}`;
  console.error(error);
});
