// The browser side of the runner: one browser per run, a fresh context and page per group (every
// method in it gets its own canvas and fresh WebGL context, docs/plaza.md), devicePixelRatio 1.
// Chromium renders WebGL2 through SwiftShader here; Firefox ESR through Mesa llvmpipe (needs X).
import { chromium, firefox } from 'playwright-core';

import { chromiumArgs } from '../test/engines/drivers/chromiumArgs.js';

/**
 * @param {'chromium' | 'firefox'} name
 * @returns {Promise<{name: string, version: string, runGroup: (url: string, group: any, timeoutMs: number, onLog: (s: string) => void) => Promise<any>, evaluateIn: (html: string, fn: (arg: any) => any, arg: any) => Promise<any>, close: () => Promise<void>}>}
 */
export async function launch(name) {
  /** @type {{display: string, stop: () => Promise<void>} | null} */ let display = null;
  /** @type {import('playwright-core').Browser} */ let browser;
  if (name === 'chromium') {
    browser = await chromium.launch({ executablePath: process.env.CHROMIUM_PATH || '/usr/bin/chromium', args: chromiumArgs, headless: true });
  } else if (name === 'firefox') {
    // Firefox creates no WebGL context without an X display (browsers/README.md).
    const { ensureDisplay } = await import('../test/engines/drivers/xvfb.mjs');
    display = await ensureDisplay();
    browser = await firefox.launch({
      channel: /** @type {any} */ ('moz-firefox'), executablePath: process.env.FIREFOX_PATH || '/usr/bin/firefox-esr', headless: true,
      firefoxUserPrefs: {
        'webgl.sanitize-unmasked-renderer': false, // the real renderer string for the record
        'privacy.reduceTimerPrecision': false, // performance.now() to the microsecond, not rounded to 1 ms
      },
      env: { ...process.env, HOME: process.env.HOME || '/root', DISPLAY: display.display },
    });
  } else throw new Error(`--browser ${name}: must be chromium or firefox`);
  return {
    name, version: browser.version(),
    /**
     * Run one group in a fresh context and page; `onLog` gets the page's "[bench] ..." lines.
     * @param {string} url @param {any} group @param {number} timeoutMs @param {(s: string) => void} onLog
     */
    async runGroup(url, group, timeoutMs, onLog) {
      const w = Math.max(...group.methods.map((/** @type {any} */ m) => m.width)), h = Math.max(...group.methods.map((/** @type {any} */ m) => m.height));
      const context = await browser.newContext({ viewport: { width: w, height: h }, deviceScaleFactor: 1 });
      const page = await context.newPage();
      /** @type {string[]} */ const errors = [];
      page.on('console', (m) => {
        const t = m.text();
        if (t.startsWith('[bench] ')) onLog(t.slice(8));
        else if (m.type() === 'error' && errors.length < 20 && !/favicon|404/.test(t)) errors.push(t.slice(0, 300));
      });
      page.on('pageerror', (e) => { if (errors.length < 20) errors.push(String(e).slice(0, 300)); });
      /** @type {any} */ let timer;
      try {
        await page.goto(url, { waitUntil: 'load', timeout: 60_000 });
        await page.waitForFunction(() => /** @type {any} */ (window).__benchReady === true, null, { timeout: 60_000 });
        const timeout = new Promise((_, rej) => { timer = setTimeout(() => rej(new Error(`group timed out after ${Math.round(timeoutMs / 1000)} s`)), timeoutMs); });
        const r = await Promise.race([page.evaluate((g) => /** @type {any} */ (window).__runGroup(g), group), timeout]);
        return { ...r, consoleErrors: errors };
      } catch (e) {
        return { failed: String(/** @type {Error} */ (e).message || e).trim().split('\n')[0], consoleErrors: errors };
      } finally {
        clearTimeout(timer);
        await context.close().catch(() => {});
      }
    },
    /**
     * Run `fn(arg)` in a fresh page whose body is `html` (bench/probe.mjs: self-contained pages, no server).
     * @param {string} html @param {(arg: any) => any} fn @param {any} arg
     */
    async evaluateIn(html, fn, arg) {
      const context = await browser.newContext({ viewport: { width: 640, height: 360 }, deviceScaleFactor: 1 });
      try {
        const page = await context.newPage();
        await page.setContent(html);
        return await page.evaluate(fn, arg);
      } finally { await context.close().catch(() => {}); }
    },
    async close() { await browser.close().catch(() => {}); await display?.stop(); },
  };
}
