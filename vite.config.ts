import { fileURLToPath } from 'node:url';
import { defineConfig, type Plugin } from 'vite';
import { VitePWA } from 'vite-plugin-pwa';

/** Largest file the service worker precaches: Havok's wasm (~2 MB) and the main chunk must fit. */
const PRECACHE_LIMIT_BYTES = 8 * 1024 * 1024;

/**
 * The Content Security Policy: the page runs and loads only files of its own origin. Why each
 * source beyond 'self' is there (docs/security.md):
 * - script-src 'wasm-unsafe-eval': Havok and the fluid kernels compile WebAssembly. It allows
 *   WebAssembly compilation only; JavaScript eval, new Function and inline scripts stay blocked.
 * - worker-src blob:: Tone.js runs the music's clock in a Worker made from a Blob (Ticker.ts) so
 *   that it keeps time where a page's timers are throttled; the fluid worker is a file of ours.
 * - style-src 'unsafe-inline' on the dev server only: Vite injects each imported stylesheet as a
 *   <style> element there (the build links files).
 * frame-ancestors (no framing of the game) works only as a header, so the meta tag leaves it out.
 */
const CSP: Record<string, string[]> = {
  'default-src': ["'self'"],
  'script-src': ["'self'", "'wasm-unsafe-eval'"],
  'worker-src': ["'self'", 'blob:'],
  'style-src': ["'self'"],
  'img-src': ["'self'"],
  'connect-src': ["'self'"],
  'object-src': ["'none'"],
  'base-uri': ["'self'"],
  'form-action': ["'self'"],
};
const HEADER_ONLY_CSP: Record<string, string[]> = { 'frame-ancestors': ["'none'"] };
const DEV_CSP: Record<string, string[]> = { 'style-src': ["'self'", "'unsafe-inline'"] };

function policyText(directives: Record<string, string[]>): string {
  return Object.entries(directives)
    .map(([name, sources]) => `${name} ${sources.join(' ')}`)
    .join('; ');
}

/** The built pages carry the policy as a meta tag, for hosts that send no header (right after the charset). */
function cspMetaTag(): Plugin {
  const tag = `<meta http-equiv="Content-Security-Policy" content="${policyText(CSP)}" />`;
  return {
    name: 'eoe-csp-meta',
    apply: 'build',
    transformIndexHtml(html, context) {
      const charset = /<meta charset="utf-8" \/>/;
      if (!charset.test(html))
        throw new Error(`${context.filename}: no <meta charset="utf-8" /> to put the CSP after`);
      return html.replace(charset, (found) => `${found}\n    ${tag}`);
    },
  };
}

export default defineConfig({
  server: {
    host: '127.0.0.1',
    port: 5173,
    strictPort: true,
    headers: { 'Content-Security-Policy': policyText({ ...CSP, ...DEV_CSP, ...HEADER_ONLY_CSP }) },
  },
  preview: { headers: { 'Content-Security-Policy': policyText({ ...CSP, ...HEADER_ONLY_CSP }) } },
  // Zod without its `new Function` parsers, which the CSP forbids (src/zodJitless.ts).
  resolve: {
    alias: [{ find: /^zod$/, replacement: fileURLToPath(new URL('./src/zodJitless.ts', import.meta.url)) }],
  },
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
    cspMetaTag(),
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
