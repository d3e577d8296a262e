// Builds the engine page (test/engines/page) into one static folder that any driver can load
// without a dev server. The library comes from the published artifact: 'webgl-clustered-lights'
// and every import of src/index.js (scenes/plaza.js and the test helpers import mulberry32 from
// there) resolve to dist/webgl-clustered-lights.js, and the build fails if any other file of
// src/, passes/ or glsl/ ends up in the bundle.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';

export const ROOT = fileURLToPath(new URL('../..', import.meta.url));
export const DIST = path.join(ROOT, 'dist/webgl-clustered-lights.js');
const SRC_INDEX = path.join(ROOT, 'src/index.js');

/** @returns {import('vite').Plugin} */
function publishedLibrary() {
  const modules = new Set();
  return {
    name: 'engine-suite-published-library',
    enforce: 'pre',
    resolveId(source, importer) {
      if (source === 'webgl-clustered-lights') return DIST;
      if (importer && source.startsWith('.') && path.resolve(path.dirname(importer), source) === SRC_INDEX) return DIST;
      return null;
    },
    moduleParsed(m) { modules.add(m.id); },
    buildEnd() {
      const leaked = [...modules].filter((id) => ['src', 'passes', 'glsl'].some((d) => id.startsWith(path.join(ROOT, d) + path.sep)));
      if (leaked.length) this.error(`the engine page must test dist/, but the bundle holds ${leaked.map((p) => path.relative(ROOT, p)).join(', ')}`);
    },
  };
}

/**
 * Build the page; returns the folder holding index.html.
 * @param {string} outDir
 */
export async function buildPage(outDir) {
  if (!fs.existsSync(DIST)) throw new Error(`${path.relative(ROOT, DIST)} is missing: run \`npm run build\` first (npm test does)`);
  await build({
    configFile: false,
    root: path.join(ROOT, 'test/engines/page'),
    base: './',
    logLevel: 'warn',
    plugins: [publishedLibrary()],
    build: { outDir, emptyOutDir: true, minify: false, target: 'es2022', modulePreload: false, reportCompressedSize: false },
  });
  return outDir;
}
