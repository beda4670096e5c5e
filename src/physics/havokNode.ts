import { readFile } from 'node:fs/promises';
import { createRequire } from 'node:module';
import HavokPhysics from '@babylonjs/havok';

let cached: Promise<unknown> | null = null;

/**
 * Havok in Node (tests, tools): a bare HavokPhysics() would try to fetch the
 * wasm, so its bytes are read from node_modules and handed over. The
 * instance is shared: each PhysicsWorld still gets its own Havok world.
 */
export function loadHavokNode(): Promise<unknown> {
  cached ??= (async () => {
    const require = createRequire(import.meta.url);
    const wasmPath = require.resolve('@babylonjs/havok/lib/esm/HavokPhysics.wasm');
    const bytes = await readFile(wasmPath);
    const wasmBinary = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
    return HavokPhysics({ wasmBinary });
  })();
  return cached;
}
