// Playground entry: reads the state from the URL, starts WebGL2 and the app, runs the frame loop
// (real time, or the deterministic mode: ?frames=N renders N frames of a fixed 1/60 s clock and
// then redraws the same instant on demand), keeps the URL in step with every control, shows
// errors on the page in plain words, and exposes window.__playground for the tests.

import { createApp } from './app.js';
import { attachCamera } from './camera.js';
import { legendHtml } from './legend.js';
import { createStats } from './stats.js';
import { SCENE_KEYS, defaultOf, parseUrl, SCHEMA, toUrl } from './state.js';
import { createGui } from './ui.js';
import { SCENES } from './scenes/index.js';
import { capturePixels, showFatal, showNotice, sliceDepths } from './page.js';

const canvas = /** @type {HTMLCanvasElement} */ (document.getElementById('view'));
const statsEl = /** @type {HTMLElement} */ (document.getElementById('stats'));
const legendEl = /** @type {HTMLElement} */ (document.getElementById('legend'));

/** @type {any} */ const hook = { ready: false, error: null, frame: 0, notices: [] };
/** @type {any} */ (window).__playground = hook;
window.addEventListener('error', (e) => fatal('Something went wrong in the playground.', e.error || e.message));
window.addEventListener('unhandledrejection', (e) => fatal('Something went wrong in the playground.', e.reason));

let stopped = false;
/** @param {string} title @param {unknown} e */
function fatal(title, e) {
  if (stopped) return;
  stopped = true;
  hook.error = `${title} ${e instanceof Error ? e.message : String(e)}`;
  showFatal(title, e);
}
/** @param {string} msg */
function notify(msg) { hook.notices.push(msg); showNotice(msg); }

function start() {
  const { state, frames, warnings } = parseUrl(location.search);
  warnings.forEach((w) => notify(`URL: ${w}`));
  const gl = canvas.getContext('webgl2', { antialias: false, powerPreference: 'high-performance' });
  if (!gl) {
    fatal('This browser cannot run the playground: it has no WebGL2.',
      'The clustered lighting needs WebGL2 (transform feedback, integer textures). Use a current Chrome, Edge, Firefox or Safari, and check that hardware acceleration is on.');
    return;
  }
  // Context loss: every GL object of the page is gone. The state is in the URL, so when the browser
  // gives the context back the page reloads into the same view.
  canvas.addEventListener('webglcontextlost', (e) => {
    e.preventDefault();
    history.replaceState(null, '', toUrl(state, frames));
    fatal('The WebGL context was lost.', 'The GPU was reset or the browser reclaimed the context. The page reloads with the same settings when the context comes back (or reload it yourself).');
  });
  canvas.addEventListener('webglcontextrestored', () => location.reload());
  // Software renderers (SwiftShader, llvmpipe) take seconds per full-size frame: start smaller.
  const dbg = gl.getExtension('WEBGL_debug_renderer_info');
  const renderer = String(gl.getParameter(dbg ? dbg.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
  const software = /swiftshader|llvmpipe|software|softpipe/i.test(renderer);
  if (!new URLSearchParams(location.search).has('res')) state.res = software ? 0.5 : 1;

  const app = createApp({ canvas, gl, state, notify });
  const fixed = frames !== null;
  let time = 0, lastNow = performance.now(), wanted = true, urlTimer = 0;
  const stats = createStats(statsEl, () => app);

  function stateChanged() {
    gui.refresh();
    wanted = true;
    clearTimeout(urlTimer);
    urlTimer = window.setTimeout(() => history.replaceState(null, '', toUrl(state, frames)), 250);
    updateLegend();
  }
  let legendKey = '';
  function updateLegend() {
    const key = [state.view, state.reach, state.heatMax, app.cl.info.grid?.slices, state.fov, app.size, app.cl.capacity].join();
    if (key === legendKey) return;
    legendKey = key;
    legendEl.innerHTML = legendHtml(state, { capacity: app.cl.capacity, sliceDepths: sliceDepths(app, state) });
    legendEl.style.display = legendEl.innerHTML ? 'block' : 'none';
  }
  /** @param {Record<string, any>} partial */
  function set(partial) { const n = app.set(partial); stateChanged(); return n; }
  /** The panel's changes: a value out of range is reported, not thrown. @param {Record<string, any>} partial */
  function setFromPanel(partial) {
    try { set(partial); } catch (e) {
      if (!(e instanceof RangeError)) throw e;
      notify(`${e.message}.`);
      stateChanged();
    }
  }
  const camera = attachCamera(canvas, state, stateChanged);
  const gui = createGui(state, setFromPanel, {
    resetCamera: () => set(Object.fromEntries(SCENE_KEYS.filter((k) => ['target', 'dist', 'yaw', 'pitch', 'fov'].includes(k)).map((k) => [k, defaultOf(SCHEMA[k], state.scene)]))),
    copyLink: () => { const url = location.origin + location.pathname + toUrl(state, frames); navigator.clipboard?.writeText(url).then(() => notify('Link copied.'), () => notify(url)); },
  });
  stateChanged();

  /** Animation time of a frame: real time scaled by speed, or i/60 s in the deterministic mode. @param {number} i */
  const fixedTime = (i) => (state.animate ? (i / 60) * state.speed : 0);
  const note = () => (fixed ? `deterministic: seed ${state.seed}, t = ${time.toFixed(3)} s after ${frames} frames of 1/60 s` : `${SCENES[state.scene].title}: ${SCENES[state.scene].about}`);
  /** @param {number} t */
  function draw(t) {
    time = t;
    app.frame(t);
    hook.frame++;
    updateLegend();
    stats.frameDone();
    stats.render(state, note(), fixed);
  }

  let warm = 0; // deterministic mode: frames rendered so far of the initial `frames`
  /** @param {number} now requestAnimationFrame's timestamp (ms) */
  function tick(now) {
    if (stopped) return;
    requestAnimationFrame(tick);
    const dt = Math.min(0.1, (now - lastNow) / 1000);
    lastNow = now;
    try {
      app.poll();
      const moved = camera.step(dt);
      if (!fixed) {
        if (state.animate) time += dt * state.speed;
        draw(time);
        hook.ready = true;
      } else if (warm < /** @type {number} */ (frames)) {
        draw(fixedTime(++warm));
        if (warm === frames) { hook.ready = true; stats.readClusters(0); }
      } else if (wanted || moved) {
        wanted = false;
        draw(fixedTime(warm));
      }
    } catch (e) { fatal('The frame could not be drawn.', e); }
  }
  requestAnimationFrame(tick);
  window.setInterval(() => { if (!stopped) stats.render(state, note(), fixed); }, 500);

  Object.defineProperties(hook, Object.getOwnPropertyDescriptors({
    get state() { return JSON.parse(JSON.stringify(state)); },
    get url() { return toUrl(state, frames); },
    get gui() { return gui; },
    /** Apply settings (capture() draws them); returns the notices. @param {Record<string, any>} partial */
    set(partial) { const n = set(partial); wanted = false; return n; },
    /** Draw the current frame and read it back (same task: the drawing buffer is still valid). */
    capture() { draw(fixed ? fixedTime(warm) : time); return capturePixels(gl); },
    getError: () => gl.getError(),
    get stats() { return { ...app.last, clusters: stats.clusters, gpuTimes: app.cl.gpuTimes, gpuTimers: app.cl.info.gpuTimers, memory: app.cl.info.memory, diff: app.diff, maskFormat: app.cl.maskFormat, size: app.size }; },
    readClusters: async () => { draw(fixed ? fixedTime(warm) : time); return (await app.cl.readClusters()).stats; },
  }));
}

try { start(); } catch (e) { fatal('The playground could not start.', e); }
