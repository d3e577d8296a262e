// WebKitGTK (Debian's MiniBrowser) through selenium-webdriver and WebKitWebDriver: Playwright's
// webkit launcher needs Playwright's own patched build (it passes --inspector-pipe), which
// cannot be downloaded here. MiniBrowser has no headless mode, so it runs on Xvfb.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import { Builder } from 'selenium-webdriver';
import { MINIBROWSER, WEBKIT_WEBDRIVER } from './engines.mjs';
import { ensureDisplay } from './xvfb.mjs';

async function freePort() {
  return new Promise((res) => { const s = net.createServer().listen(0, '127.0.0.1', () => { const p = /** @type {net.AddressInfo} */ (s.address()).port; s.close(() => res(p)); }); });
}
/** @param {number} port */
async function waitPort(port, ms = 20000) {
  for (const t0 = Date.now(); Date.now() - t0 < ms;) {
    const ok = await new Promise((res) => { const c = net.connect(port, '127.0.0.1', () => { c.end(); res(true); }); c.on('error', () => res(false)); });
    if (ok) return;
    await new Promise((r) => setTimeout(r, 100));
  }
  throw new Error(`WebKitWebDriver did not listen on port ${port}`);
}

/**
 * WebKit masks UNMASKED_RENDERER_WEBGL ("Apple GPU"), so the evidence of what renders is the GL
 * driver libraries its processes mapped: only descendants of our own WebKitWebDriver, not the
 * WebKit processes of other jobs on this machine.
 * @param {number} root
 */
function glLibrariesOf(root) {
  const parent = new Map();
  for (const pid of fs.readdirSync('/proc').filter((p) => /^\d+$/.test(p))) {
    try { parent.set(Number(pid), Number(fs.readFileSync(`/proc/${pid}/stat`, 'utf8').replace(/^.*\) /, '').split(' ')[1])); } catch { /* gone */ }
  }
  const mine = (pid) => { for (let p = pid, k = 0; p > 1 && k < 64; p = parent.get(p) ?? 0, k++) if (p === root) return true; return false; };
  const libs = new Set();
  for (const pid of parent.keys()) {
    if (pid === root || !mine(pid)) continue;
    try {
      for (const line of fs.readFileSync(`/proc/${pid}/maps`, 'utf8').split('\n')) {
        const m = line.match(/\/((?:[^/\s]*_dri|libgallium[^/\s]*|libEGL_mesa|libGLX_mesa|libLLVM[^/\s]*|[^/\s]*swiftshader[^/\s]*|libvulkan_lvp)\.so[.\d]*)$/i);
        if (m) libs.add(m[1]);
      }
    } catch { /* gone or not ours to read */ }
  }
  return [...libs].sort();
}

// The page's entry point returns a promise; WebDriver classic hands results back through a callback.
const CALL = 'const done = arguments[arguments.length - 1];' +
  'Promise.resolve(window.__engineSuite[arguments[0]](arguments[1])).then((r) => done(JSON.stringify(r)), (e) => done(JSON.stringify({ error: String(e) })));';

/**
 * @param {string} url
 * @returns {Promise<import('./engines.mjs').Session>}
 */
export async function launchWebKit(url) {
  const x = await ensureDisplay();
  const port = await freePort();
  const env = { ...process.env, DISPLAY: x.display };
  /** @type {string[]} */ const log = [];
  const driverProcess = spawn(WEBKIT_WEBDRIVER, [`--port=${port}`, '--host=127.0.0.1'], { stdio: ['ignore', 'pipe', 'pipe'], env });
  driverProcess.stdout.on('data', (b) => log.push(String(b)));
  driverProcess.stderr.on('data', (b) => log.push(String(b)));
  const exited = new Promise((r) => driverProcess.once('exit', r));
  /** @type {import('selenium-webdriver').WebDriver | undefined} */ let d;
  const close = async () => {
    if (d) await d.quit().catch(() => {});
    if (driverProcess.exitCode === null) { driverProcess.kill(); await exited; }
    await x.stop();
  };
  try {
    await waitPort(port);
    d = await new Builder().usingServer(`http://127.0.0.1:${port}`).withCapabilities({
      browserName: 'MiniBrowser',
      'webkitgtk:browserOptions': { binary: MINIBROWSER, args: ['--automation'] },
    }).build();
    const driver = d;
    const caps = await driver.getCapabilities();
    await driver.manage().setTimeouts({ script: 600_000, pageLoad: 120_000 });
    await driver.get(url);
    for (const t0 = Date.now(); !(await driver.executeScript('return window.__engineSuiteReady === true'));) {
      if (Date.now() - t0 > 60_000) throw new Error('the engine page did not load in WebKit');
      await new Promise((r) => setTimeout(r, 100));
    }
    return {
      version: String(caps.get('browserVersion')),
      call: async (method, arg) => JSON.parse(String(await driver.executeAsyncScript(CALL, method, arg ?? null))),
      close,
      log,
      extra: async () => ({ glLibrariesMapped: glLibrariesOf(/** @type {number} */ (driverProcess.pid)) }),
    };
  } catch (e) {
    await close();
    throw e;
  }
}
