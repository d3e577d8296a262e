// Chromium and Firefox ESR through Playwright 1.64.1 (pinned: 1.65+ sends a BiDi command that
// Firefox ESR 153 rejects, emulation.setMediaFeaturesOverride). Debian's browsers, no downloads.
import { chromium, firefox } from 'playwright-core';
import { CHROMIUM_PATH, FIREFOX_PATH } from './engines.mjs';
import { chromiumArgs } from './chromiumArgs.js';
import { ensureDisplay } from './xvfb.mjs';

/**
 * @param {import('playwright-core').Browser} browser @param {string} url @param {() => Promise<void>} after
 * @returns {Promise<import('./engines.mjs').Session>}
 */
async function open(browser, url, after) {
  try {
    const page = await browser.newPage({ viewport: { width: 320, height: 240 } });
    /** @type {string[]} */ const log = [];
    page.on('console', (m) => log.push(m.text()));
    page.on('pageerror', (e) => log.push(`pageerror: ${e.message}`));
    await page.goto(url);
    await page.waitForFunction(() => /** @type {any} */ (window).__engineSuiteReady === true, null, { timeout: 60_000 });
    return {
      version: browser.version(),
      call: (method, arg) => page.evaluate(([m, a]) => /** @type {any} */ (window).__engineSuite[m](a), [method, arg]),
      close: async () => { await browser.close().catch(() => {}); await after(); },
      log,
    };
  } catch (e) {
    await browser.close().catch(() => {});
    await after();
    throw e;
  }
}

/** @param {string} url */
export async function launchChromium(url) {
  const browser = await chromium.launch({ executablePath: CHROMIUM_PATH, headless: true, args: chromiumArgs, timeout: 120_000 });
  return open(browser, url, async () => {});
}

/** @param {string} url */
export async function launchFirefox(url) {
  const x = await ensureDisplay();
  try {
    const browser = await firefox.launch({
      channel: 'moz-firefox', executablePath: FIREFOX_PATH, headless: true, timeout: 120_000,
      firefoxUserPrefs: {
        // the real renderer string ("llvmpipe (LLVM 15.0.6, 256 bits)"), not "llvmpipe, or similar"
        'webgl.sanitize-unmasked-renderer': false,
        'browser.shell.checkDefaultBrowser': false,
        'datareporting.policy.dataSubmissionEnabled': false,
        'toolkit.telemetry.reportingpolicy.firstRun': false,
      },
      // Playwright refuses to start Firefox as root when $HOME is not root's
      env: { ...process.env, HOME: process.env.HOME || '/root', DISPLAY: x.display },
    });
    return open(browser, url, x.stop);
  } catch (e) {
    await x.stop();
    throw e;
  }
}
