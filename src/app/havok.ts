import HavokPhysics from '@babylonjs/havok';
import wasmUrl from '@babylonjs/havok/lib/esm/HavokPhysics.wasm?url';

let havok: Promise<unknown> | undefined;

/** Loads Havok's wasm once, from the page's own origin (Vite serves the file). */
export function loadHavok(): Promise<unknown> {
  havok ??= HavokPhysics({ locateFile: () => wasmUrl });
  return havok;
}
