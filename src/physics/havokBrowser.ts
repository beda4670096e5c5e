import HavokPhysics from '@babylonjs/havok';
import havokWasmUrl from '@babylonjs/havok/lib/esm/HavokPhysics.wasm?url';

let cached: Promise<unknown> | null = null;

/** Havok in the browser: Vite serves the wasm and `?url` gives its address. Kept apart so Node never sees `?url`. */
export function loadHavokBrowser(): Promise<unknown> {
  cached ??= HavokPhysics({ locateFile: () => havokWasmUrl });
  return cached;
}
