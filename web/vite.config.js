import { defineConfig } from 'vite';

// Cross-origin isolation on every response (html, js, wasm, worker), so the page keeps
// working if the core is ever built with -pthread (SharedArrayBuffer needs it).
const isolation = {
  'Cross-Origin-Opener-Policy': 'same-origin',
  'Cross-Origin-Embedder-Policy': 'require-corp',
};

const port = Number.parseInt(process.env.PORT ?? '', 10) || 8080;

export default defineConfig({
  // Relative asset URLs: dist/ can be served from any sub-path.
  base: './',
  worker: { format: 'es' },
  build: {
    outDir: 'dist',
    // three.js alone is ~600 kB; that is expected, not a problem to warn about.
    chunkSizeWarningLimit: 1000,
  },
  server: { host: '127.0.0.1', port, strictPort: true, headers: isolation },
  preview: { host: '127.0.0.1', port, strictPort: true, headers: isolation },
});
