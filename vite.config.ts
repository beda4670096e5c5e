import { defineConfig } from 'vite';
import { VitePWA } from 'vite-plugin-pwa';

/** Largest file the service worker precaches: Havok's wasm (~2 MB) and the main chunk must fit. */
const PRECACHE_LIMIT_BYTES = 8 * 1024 * 1024;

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
  plugins: [
    // Installable and playable offline: a manifest and a Workbox service worker that precaches the
    // whole build (every chunk, the wasm, the levels bundled into the main chunk). Built only by
    // `vite build` (no service worker on the dev server); src/app/serviceWorker.ts registers it.
    VitePWA({
      strategies: 'generateSW',
      injectRegister: false,
      registerType: 'autoUpdate',
      includeAssets: ['favicon.svg', 'icons/*.png'],
      manifest: {
        name: 'Edge of Equilibrium',
        short_name: 'Equilibrium',
        description: 'A 3D ball-rolling precision platformer with GPU SPH water.',
        start_url: '/',
        scope: '/',
        display: 'fullscreen',
        orientation: 'landscape',
        background_color: '#0b1320',
        theme_color: '#0b1320',
        icons: [
          { src: 'icons/icon-192.png', sizes: '192x192', type: 'image/png' },
          { src: 'icons/icon-512.png', sizes: '512x512', type: 'image/png' },
          { src: 'icons/icon-maskable-512.png', sizes: '512x512', type: 'image/png', purpose: 'maskable' },
          { src: 'favicon.svg', sizes: 'any', type: 'image/svg+xml' },
        ],
      },
      workbox: {
        globPatterns: ['**/*.{js,css,html,wasm,svg,png,json,webmanifest}'],
        maximumFileSizeToCacheInBytes: PRECACHE_LIMIT_BYTES,
        // Any page address (with ?test, ?water=…) opens the cached game offline.
        navigateFallback: 'index.html',
        navigateFallbackDenylist: [/^\/fluid-check/],
        cleanupOutdatedCaches: true,
        // A new build takes over at once; the page reloads onto it only from a menu (serviceWorker.ts).
        skipWaiting: true,
        clientsClaim: true,
      },
    }),
  ],
});
