// Builds the bench page (bench/pages/group.html: ours and every other engine) with Vite into a
// cache folder; serve() (shared with the engine suite) serves it on 127.0.0.1. A static build, not the dev server: nothing is transformed while a
// case is being timed, and Babylon.js's thousands of modules load as one bundle.
// 'webgl-clustered-lights' resolves to src/index.js, as in playground/vite.config.js.
import { execSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';

export const ROOT = fileURLToPath(new URL('..', import.meta.url));
const PAGES = path.join(ROOT, 'bench/pages');

/**
 * The library (src/, passes/, glsl/, scenes/) of a commit, exported into the cache, so a run can
 * measure a fixed commit while the working tree is being edited (`--lib HEAD`).
 * @param {string} rev
 */
export function librarySnapshot(rev) {
  const hash = execSync(`git rev-parse ${rev}`, { cwd: ROOT, encoding: 'utf8' }).trim();
  const dir = path.join(ROOT, 'node_modules/.cache/bench-lib', hash);
  if (!fs.existsSync(path.join(dir, 'src/index.js'))) {
    // Extract beside it, then rename: a concurrent run never sees a half-written snapshot.
    const tmp = `${dir}.${process.pid}`;
    fs.mkdirSync(tmp, { recursive: true });
    execSync(`git archive ${hash} src passes gl glsl scenes | tar -x -C "${tmp}"`, { cwd: ROOT, shell: '/bin/bash' });
    try { fs.renameSync(tmp, dir); } catch { fs.rmSync(tmp, { recursive: true, force: true }); }
  }
  return { hash, dir };
}

/**
 * Build the pages into a folder of this run's own (concurrent runs, e.g. the test inside someone's
 * `npm test`, must not overwrite the page a running benchmark serves); returns it. With `lib`,
 * the library and scenes come from that folder (a librarySnapshot) instead of the working tree.
 * @param {{log?: (s: string) => void, lib?: string}} [o]
 */
export async function buildPages(o = {}) {
  const t0 = Date.now();
  const OUT = path.join(ROOT, 'node_modules/.cache/bench-pages', `${process.pid}-${t0}`);
  const lib = o.lib || ROOT;
  /** @type {import('vite').Plugin} */
  const scenesFrom = {
    name: 'bench-scenes-from', enforce: 'pre',
    resolveId(source, importer) {
      if (lib !== ROOT && importer?.startsWith(PAGES) && source.startsWith('../../scenes/')) return path.join(lib, 'scenes', source.slice(13));
      return null;
    },
  };
  await build({
    configFile: false,
    root: PAGES,
    base: './',
    logLevel: 'warn',
    plugins: [scenesFrom],
    resolve: {
      alias: [
        { find: /^webgl-clustered-lights$/, replacement: path.join(lib, 'src/index.js') },
        { find: /^webgl-clustered-lights\/reference$/, replacement: path.join(lib, 'src/reference/index.js') },
        { find: /^webgl-clustered-lights\/three$/, replacement: path.join(lib, 'src/three/index.js') },
      ],
    },
    build: {
      outDir: OUT, emptyOutDir: true, minify: false, target: 'es2022', modulePreload: false, reportCompressedSize: false,
      chunkSizeWarningLimit: 100000,
      rollupOptions: { input: { group: path.join(PAGES, 'group.html') } },
    },
  });
  o.log?.(`built bench pages in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
  return OUT;
}

export { serve } from '../test/engines/server.mjs';
