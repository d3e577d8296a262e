// Library build: one ES module in dist/ with every GLSL source inlined (the ?raw imports), and
// twgl.js / gl-matrix left as dependencies for the application's bundler to resolve.
import { defineConfig } from 'vite';

export default defineConfig({
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    sourcemap: true,
    minify: false,
    lib: { entry: 'src/index.js', formats: ['es'], fileName: () => 'webgl-clustered-lights.js' },
    rollupOptions: { external: ['gl-matrix', 'twgl.js'] },
  },
});
