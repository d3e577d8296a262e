// Playground dev server: 127.0.0.1, the package name aliased to src/ so the page uses only the
// public API, exactly as an application would. The page's own dependencies are listed for
// pre-bundling so the first load never triggers a re-optimisation reload.
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

const root = fileURLToPath(new URL('.', import.meta.url));
export default defineConfig({
  root,
  resolve: {
    alias: [
      { find: /^webgl-clustered-lights$/, replacement: fileURLToPath(new URL('../src/index.js', import.meta.url)) },
      { find: /^webgl-clustered-lights\/reference$/, replacement: fileURLToPath(new URL('../src/reference/index.js', import.meta.url)) },
      { find: /^webgl-clustered-lights\/three$/, replacement: fileURLToPath(new URL('../src/three/index.js', import.meta.url)) },
    ],
  },
  optimizeDeps: { include: ['lil-gui', 'twgl.js', 'gl-matrix'] },
  server: { host: '127.0.0.1', port: 5173, strictPort: false, open: false, fs: { allow: [fileURLToPath(new URL('..', import.meta.url))] } },
  build: { outDir: fileURLToPath(new URL('../dist-playground', import.meta.url)), emptyOutDir: true },
});
