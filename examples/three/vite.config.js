// `npm run example:three`: the three.js example on 127.0.0.1:5174, the package names aliased to
// src/ (as the playground does), three.js from node_modules.
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

const at = (/** @type {string} */ p) => fileURLToPath(new URL(p, import.meta.url));
export default defineConfig({
  root: at('.'),
  resolve: {
    alias: [
      { find: /^webgl-clustered-lights$/, replacement: at('../../src/index.js') },
      { find: /^webgl-clustered-lights\/three$/, replacement: at('../../src/three/index.js') },
    ],
  },
  optimizeDeps: { include: ['three', 'three/addons/controls/OrbitControls.js', 'twgl.js', 'gl-matrix'] },
  server: { host: '127.0.0.1', port: 5174, strictPort: false, open: false, fs: { allow: [at('../..')] } },
});
