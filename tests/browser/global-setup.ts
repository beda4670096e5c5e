import { build, preview, type PreviewServer } from 'vite';
import type { TestProject } from 'vitest/node';

/** Where the browser tests' production build goes (git-ignored). */
const OUT_DIR = 'dist-test';

let server: PreviewServer | undefined;

/**
 * Builds the game once and serves the build on a free loopback port for every browser test file.
 * The production bundle is what a player gets, and unlike the dev server it never re-optimises
 * dependencies (and reloads the page) in the middle of a test.
 */
export async function setup(project: TestProject): Promise<void> {
  await build({ logLevel: 'error', build: { outDir: OUT_DIR, emptyOutDir: true } });
  server = await preview({
    logLevel: 'error',
    build: { outDir: OUT_DIR },
    preview: { host: '127.0.0.1', port: 0, strictPort: false },
  });
  const address = server.httpServer.address();
  if (!address || typeof address === 'string') throw new Error('Vite preview server did not report a port');
  project.provide('baseUrl', `http://127.0.0.1:${address.port}/`);
}

export async function teardown(): Promise<void> {
  await server?.close();
}

declare module 'vitest' {
  export interface ProvidedContext {
    baseUrl: string;
  }
}
