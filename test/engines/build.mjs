// Builds the engine page (test/engines/page) into one static folder that any driver can load
// without a dev server. The library comes from the published artifact: 'webgl-clustered-lights'
// and 'webgl-clustered-lights/reference' resolve to dist/, and the build fails if any file of
// src/, passes/, gl/ or glsl/ ends up in the bundle.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';

export const ROOT = fileURLToPath(new URL('../..', import.meta.url));
export const DIST = path.join(ROOT, 'dist/webgl-clustered-lights.js');
const DIST_REFERENCE = path.join(ROOT, 'dist/reference.js');

/** @returns {import('vite').Plugin} */
function publishedLibrary() {
  const modules = new Set();
  return {
    name: 'engine-suite-published-library',
    enforce: 'pre',
    resolveId(source, importer) {
      if (source === 'webgl-clustered-lights') return DIST;
      if (source === 'webgl-clustered-lights/reference') return DIST_REFERENCE;
      return null;
    },
    moduleParsed(m) { modules.add(m.id); },
    buildEnd() {
      const leaked = [...modules].filter((id) => ['src', 'passes', 'gl', 'glsl'].some((d) => id.startsWith(path.join(ROOT, d) + path.sep)));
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
