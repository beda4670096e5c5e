import './ui/ui.css';
import { createEngine } from './app/createEngine';
import { GameApp } from './app/gameApp';
import { installTestApi } from './app/testApi';
import { registerServiceWorker, wantsServiceWorker } from './app/serviceWorker';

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

/** A message in place of the game when even the engine cannot start: never a blank page. */
function showFatal(error: unknown): void {
  const label = document.getElementById('engine-label');
  if (label) label.textContent = `Failed to start: ${(error as Error)?.message ?? String(error)}`;
  const box = document.createElement('pre');
  box.id = 'fatal-error';
  box.textContent = `Edge of Equilibrium could not start.\n\n${(error as Error)?.stack ?? String(error)}`;
  document.body.append(box);
  console.error(error);
}

async function main(): Promise<void> {
  const canvas = document.getElementById('render-canvas') as HTMLCanvasElement;
  const label = document.getElementById('engine-label') as HTMLDivElement;
  const testMode = new URLSearchParams(window.location.search).has('test');
  const choice = await createEngine(canvas);
  const report: BootReport = {
    engine: choice.kind,
    adapter: choice.adapter,
    fallbackReason: choice.fallbackReason,
    framesRendered: 0,
  };
  window.eoeBoot = report;
  label.textContent = `${choice.kind === 'webgpu' ? 'WebGPU' : 'WebGL2'} · ${choice.adapter}`;

  const app = new GameApp(choice.engine, canvas, testMode, label.textContent);
  if (testMode) installTestApi(app);
  choice.engine.runRenderLoop(() => {
    app.frame();
    report.framesRendered = app.framesRendered;
  });
  window.addEventListener('resize', () => choice.engine.resize());
}

main().catch(showFatal);
// Offline play: the service worker precaches the build. Builds only: MODE, not PROD, since a
// build made under Vitest (NODE_ENV=test, tests/browser/global-setup.ts) has PROD false.
if (wantsServiceWorker(import.meta.env.MODE === 'production', window.location.search))
  registerServiceWorker();
