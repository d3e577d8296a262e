// Node-side helpers for tests that drive a page in Chromium through playwright-core (the
// playground, the examples, the packed package's import-map page): start a dev server and the
// browser, see the page's WebGL context, count its frames, collect what went wrong, and read
// its last frame.

import { chromium } from 'playwright-core';
import { createServer } from 'vite';
import { chromiumArgs } from '../engines/drivers/chromiumArgs.js';

/** Debian's Chromium (or CHROMIUM_PATH), headless, WebGL2 through SwiftShader. */
export function launchChromium() {
  return chromium.launch({ executablePath: process.env.CHROMIUM_PATH || '/usr/bin/chromium', args: chromiumArgs, headless: true });
}

/**
 * A Vite dev server of `configFile` on a free loopback port, and Chromium. No watcher and no
 * HMR: an edit elsewhere in the tree must not reload a page mid-test.
 * @param {string} configFile
 */
export async function devServerAndChromium(configFile) {
  const server = await createServer({ configFile, server: { port: 0, host: '127.0.0.1', hmr: false, watch: null }, logLevel: 'warn', clearScreen: false });
  await server.listen();
  const browser = await launchChromium();
  return {
    server, browser, base: /** @type {string} */ (server.resolvedUrls?.local[0]),
    close: async () => { await browser.close(); await server.close(); },
  };
}

/**
 * An init script (before any page script): every WebGL2 context keeps its drawing buffer, so the
 * test can read the last frame, and is window.__gl; window.__frames counts animation frames.
 */
export const WATCH_GL = `(() => {
  const getContext = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (type, attrs) {
    const gl = getContext.call(this, type, { ...attrs, preserveDrawingBuffer: true });
    if (type === 'webgl2') window.__gl = gl;
    return gl;
  };
  const raf = window.requestAnimationFrame.bind(window);
  window.__frames = 0;
  window.requestAnimationFrame = (cb) => raf((t) => { window.__frames++; cb(t); });
})();`;

/**
 * Collect a page's problems: console errors and warnings (WebGL's own warnings included; not the
 * driver's performance notes about the test's readPixels), uncaught errors, failed requests and
 * error responses (the favicon a fragment page asks for excepted).
 * @param {import('playwright-core').Page} page
 * @returns {string[]} filled as the page runs
 */
export function watchProblems(page) {
  /** @type {string[]} */ const problems = [];
  page.on('console', (m) => {
    if ((m.type() === 'error' || m.type() === 'warning') && !/^Failed to load resource|GL Driver Message \(OpenGL, Performance/.test(m.text())) {
      problems.push(`console.${m.type()}: ${m.text()}`);
    }
  });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('requestfailed', (r) => problems.push(`failed: ${r.url()}`));
  page.on('response', (r) => { if (r.status() >= 400 && !r.url().endsWith('/favicon.ico')) problems.push(`${r.status()}: ${r.url()}`); });
  return problems;
}

/** Wait for n more animation frames of the page (WATCH_GL). @param {import('playwright-core').Page} page @param {number} n */
export async function frames(page, n) {
  const start = await page.evaluate(() => /** @type {any} */ (window).__frames);
  await page.waitForFunction((f) => /** @type {any} */ (window).__frames >= f, start + n, { timeout: 60_000 });
}

/**
 * The page's last frame: its size, the fraction of pixels brighter than `threshold` (sum of RGB),
 * and gl.getError().
 * @param {import('playwright-core').Page} page @param {number} [threshold]
 */
export function lastFrame(page, threshold = 0) {
  return page.evaluate((t) => {
    const gl = /** @type {WebGL2RenderingContext} */ (/** @type {any} */ (window).__gl);
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight, px = new Uint8Array(w * h * 4);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    let lit = 0;
    for (let i = 0; i < px.length; i += 4) if (px[i] + px[i + 1] + px[i + 2] > t) lit++;
    return { size: [w, h], lit: lit / (w * h), error: gl.getError() };
  }, threshold);
}
