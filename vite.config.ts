import { defineConfig } from 'vite';

export default defineConfig({
  server: { host: '127.0.0.1', port: 5173, strictPort: true },
  // Havok ships its own .wasm; Vite must not try to pre-bundle it.
  optimizeDeps: { exclude: ['@babylonjs/havok'] },
  build: {
    target: 'es2022',
    chunkSizeWarningLimit: 4096,
    // The game, and the fluid engine's in-browser self-check (GPU solver against the CPU reference).
    rollupOptions: { input: { main: 'index.html', fluidCheck: 'fluid-check.html' } },
  },
  assetsInclude: ['**/*.wasm'],
});
