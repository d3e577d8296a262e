// The three engines of the cross-engine suite and how to find them. Only this file and the
// per-engine driver modules know that engines differ; the page, the scenes and the checks are
// shared. Importing this file is cheap (drivers load lazily), so scripts/test.mjs can ask which
// engines are installed before anything starts.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';

/**
 * @typedef {object} Session a loaded engine page
 * @property {string} version the engine's own version string
 * @property {(method: 'info' | 'scene', arg?: string) => Promise<any>} call runs window.__engineSuite[method](arg)
 * @property {() => Promise<void>} close
 * @property {string[]} log the page's console (Playwright) or the driver's output (WebKit), for failures
 * @property {() => Promise<Record<string, any>>} [extra] engine-specific facts for the report
 *
 * @typedef {object} Engine
 * @property {string} name 'chromium' | 'firefox' | 'webkit'
 * @property {string} title
 * @property {string} pkg the Debian package
 * @property {string} driver how it is driven
 * @property {() => string[]} missing files this engine needs that are not installed
 * @property {string} install how to install it
 * @property {() => string} packageVersion the installed package's version (no browser started)
 * @property {(url: string) => Promise<Session>} launch
 */

export const INSTALL = 'sudo bash scripts/install-browsers.sh';
const exe = (p) => (fs.existsSync(p) ? [] : [p]);
const xvfb = () => (process.env.DISPLAY ? [] : exe('/usr/bin/Xvfb'));
/** @param {string} file @param {string[]} args */
function quietly(file, args) {
  try { return execFileSync(file, args, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'], timeout: 20000 }).trim(); } catch { return ''; }
}
const deb = (pkg) => quietly('dpkg-query', ['-W', '-f=${Version}', pkg]);
/** @param {string} name version of an installed npm package (the drivers) */
const npmVersion = (name) => {
  try { return JSON.parse(fs.readFileSync(new URL(`../../../node_modules/${name}/package.json`, import.meta.url), 'utf8')).version; } catch { return '?'; }
};
const PLAYWRIGHT = `Playwright ${npmVersion('playwright-core')}`, SELENIUM = `selenium-webdriver ${npmVersion('selenium-webdriver')}`;

export const CHROMIUM_PATH = process.env.CHROMIUM_PATH || '/usr/bin/chromium';
export const FIREFOX_PATH = process.env.FIREFOX_PATH || '/usr/bin/firefox-esr';
export const MINIBROWSER = process.env.MINIBROWSER || '/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser';
export const WEBKIT_WEBDRIVER = process.env.WEBKIT_WEBDRIVER || '/usr/bin/WebKitWebDriver';

/** @type {Engine[]} */
export const ENGINES = [
  {
    name: 'chromium', title: 'Chromium', pkg: 'chromium', driver: `${PLAYWRIGHT}, headless`,
    missing: () => exe(CHROMIUM_PATH),
    install: `${INSTALL}   (Debian package chromium; or set CHROMIUM_PATH)`,
    packageVersion: () => quietly(CHROMIUM_PATH, ['--version']).replace(/^Chromium\s+/, '').split(' ')[0] || deb('chromium'),
    launch: async (url) => (await import('./playwright.mjs')).launchChromium(url),
  },
  {
    name: 'firefox', title: 'Firefox ESR', pkg: 'firefox-esr', driver: `${PLAYWRIGHT} (channel 'moz-firefox', WebDriver BiDi), Xvfb`,
    missing: () => [...exe(FIREFOX_PATH), ...xvfb()],
    install: `${INSTALL}   (Debian packages firefox-esr xvfb; or set FIREFOX_PATH)`,
    packageVersion: () => quietly(FIREFOX_PATH, ['--version']).replace(/^Mozilla Firefox\s+/, '') || deb('firefox-esr'),
    launch: async (url) => (await import('./playwright.mjs')).launchFirefox(url),
  },
  {
    name: 'webkit', title: 'WebKitGTK', pkg: 'libwebkit2gtk-4.1-0', driver: `${SELENIUM} + WebKitWebDriver, MiniBrowser, Xvfb`,
    missing: () => [...exe(MINIBROWSER), ...exe(WEBKIT_WEBDRIVER), ...xvfb()],
    install: `${INSTALL}   (Debian packages libwebkit2gtk-4.1-0 webkit2gtk-driver xvfb)`,
    packageVersion: () => deb('libwebkit2gtk-4.1-0').replace(/-.*$/, ''),
    launch: async (url) => (await import('./webkit.mjs')).launchWebKit(url),
  },
];

/** The loud line for an engine that is not installed. @param {Engine} e */
export function skipLine(e) {
  return `\n!!!!! [engines] ${e.title} is NOT installed (missing ${e.missing().join(', ')}): its cross-engine pixel tests are SKIPPED.\n` +
    `!!!!! Install it with: ${e.install}\n`;
}
