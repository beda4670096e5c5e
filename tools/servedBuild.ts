import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { build, preview } from 'vite';

/** A production build of the game served on a free loopback port; `close` stops it and deletes the build. */
export interface ServedBuild {
  url: string;
  close(): Promise<void>;
}

/** Builds the game with Vite into a temporary folder and serves it (vite preview) on a free port. */
export async function serveBuild(name: string): Promise<ServedBuild> {
  const dist = mkdtempSync(join(tmpdir(), `eoe-${name}-`));
  try {
    await build({ logLevel: 'error', build: { outDir: dist, emptyOutDir: true } });
    const server = await preview({
      logLevel: 'error',
      build: { outDir: dist },
      preview: { host: '127.0.0.1', port: 0, strictPort: false },
    });
    const address = server.httpServer.address();
    if (!address || typeof address === 'string') {
      await server.close();
      throw new Error('Vite preview did not report a port');
    }
    return {
      url: `http://127.0.0.1:${address.port}/`,
      close: async () => {
        await server.close();
        rmSync(dist, { recursive: true, force: true });
      },
    };
  } catch (error) {
    rmSync(dist, { recursive: true, force: true });
    throw error;
  }
}
