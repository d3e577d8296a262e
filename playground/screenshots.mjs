// Regenerates the README's playground screenshots (docs/images/*.png) from the deterministic
// mode: the Vite dev server in-process, Debian's Chromium (SwiftShader) through playwright-core.
//   node playground/screenshots.mjs            (about two minutes in software rendering)
import { mkdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { createServer } from 'vite';

const root = fileURLToPath(new URL('..', import.meta.url));
process.chdir(root);
const SHOTS = [
  { file: 'docs/images/playground-plaza.png', query: '?frames=20&res=1' },
  { file: 'docs/images/playground-heatmap.png', query: '?frames=20&res=1&view=heat' },
];
const args = ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
  '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-dev-shm-usage'];

mkdirSync('docs/images', { recursive: true });
const server = await createServer({ configFile: 'playground/vite.config.js', server: { port: 0, host: '127.0.0.1', hmr: false, watch: null }, logLevel: 'warn' });
await server.listen();
const browser = await chromium.launch({ executablePath: process.env.CHROMIUM_PATH || '/usr/bin/chromium', args });
try {
  for (const s of SHOTS) {
    const page = await browser.newPage({ viewport: { width: 1200, height: 675 } });
    await page.goto(`${server.resolvedUrls?.local[0]}${s.query}`);
    await page.waitForFunction(() => /** @type {any} */ (window).__playground?.ready || /** @type {any} */ (window).__playground?.error, null, { timeout: 300_000 });
    const error = await page.evaluate(() => /** @type {any} */ (window).__playground.error);
    if (error) throw new Error(`${s.query}: ${error}`);
    // wait until the stats panel has the cluster statistics and GPU times
    await page.waitForFunction(() => /lights per cluster: mean/.test(document.getElementById('stats')?.textContent || '') &&
      !/waiting for the first timer/.test(document.getElementById('stats')?.textContent || ''), null, { timeout: 120_000 });
    await page.screenshot({ path: s.file });
    console.log(`wrote ${s.file}`);
    await page.close();
  }
} finally {
  await browser.close();
  await server.close();
}
