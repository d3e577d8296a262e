// Library build: ES modules in dist/ with every GLSL source inlined (the ?raw imports), and
// twgl.js / gl-matrix left as dependencies for the application's bundler to resolve. Two
// entries: the package itself and its float64 reference (webgl-clustered-lights/reference).
import { defineConfig } from 'vite';

export default defineConfig({
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    sourcemap: true,
    minify: false,
    lib: { entry: { 'webgl-clustered-lights': 'src/index.js', reference: 'src/reference/index.js', three: 'src/three/index.js' }, formats: ['es'], fileName: (_format, name) => `${name}.js` },
    rollupOptions: { external: ['gl-matrix', 'twgl.js', 'three'], output: { chunkFileNames: 'shared/[name].js' } },
  },
});
