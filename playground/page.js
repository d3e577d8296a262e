// Page helpers: errors and notices in plain words (never a blank canvas), pixel capture for the
// tests, and the slice depths the slice legend lists.

import { makeGrid, sliceDepthRange } from 'webgl-clustered-lights/reference';
import { cameraMatrices } from './camera.js';
import { SCENES } from './scenes/index.js';

/**
 * Cover the page with what went wrong. A shader failure shows its log; other errors their message.
 * @param {string} title @param {unknown} e
 */
export function showFatal(title, e) {
  const el = /** @type {HTMLElement} */ (document.getElementById('error'));
  const err = e instanceof Error ? e : null;
  const text = err ? err.message : String(e);
  const [first, ...rest] = text.split('\n');
  el.innerHTML = '';
  const h = document.createElement('h2'); h.textContent = title;
  const p = document.createElement('p'); p.textContent = first;
  el.append(h, p);
  if (rest.length || (err && err.stack)) {
    const d = document.createElement('details');
    const s = document.createElement('summary'); s.textContent = 'details';
    const pre = document.createElement('pre'); pre.textContent = [rest.join('\n'), err && err.stack].filter(Boolean).join('\n\n');
    d.append(s, pre); el.append(d);
  }
  const tip = document.createElement('p');
  tip.textContent = 'Reload the page to try again, or open it without URL parameters for the default scene.';
  el.append(tip);
  el.style.display = 'block';
  console.warn(title, e); // a warning: the page handled it, and says so on screen
}

let noticeTimer = 0;
/** Notices shown at once: a URL with many wrong values gets each one said (the oldest go beyond this). */
const MAX_NOTICES = 12;
/** A passing message (a setting that was undone, a bad URL value). @param {string} msg */
export function showNotice(msg) {
  const el = /** @type {HTMLElement} */ (document.getElementById('notice'));
  const line = document.createElement('div');
  line.textContent = msg;
  el.append(line);
  while (el.childElementCount > MAX_NOTICES) el.firstElementChild?.remove();
  el.style.display = 'block';
  clearTimeout(noticeTimer);
  noticeTimer = window.setTimeout(() => { el.style.display = 'none'; el.innerHTML = ''; }, 12000);
}

/**
 * Read the drawing buffer (call right after drawing, in the same task) as base64 RGBA rows,
 * bottom row first, with summary statistics.
 * @param {WebGL2RenderingContext} gl
 */
export function capturePixels(gl) {
  const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
  const px = new Uint8Array(w * h * 4);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
  let bin = '';
  for (let i = 0; i < px.length; i += 0x8000) bin += String.fromCharCode.apply(null, /** @type {any} */ (px.subarray(i, i + 0x8000)));
  return { width: w, height: h, data: btoa(bin) };
}

/**
 * Depth range of every slice for the current view (the library's grid functions), for the slice
 * count in use (the automatic one follows the lights: cl.info.grid).
 * @param {{size: number[], cl: any}} app @param {Record<string, any>} s
 */
export function sliceDepths(app, s) {
  if (s.view !== 'slices' || !app.size[0]) return [];
  const scene = SCENES[s.scene];
  const { projection } = cameraMatrices(s, app.size[0] / app.size[1], scene);
  const slices = app.cl?.info.grid?.slices ?? (s.slices || 64);
  // the slice depths do not depend on the tile size (0: automatic)
  const g = makeGrid({ width: app.size[0], height: app.size[1], tileSize: s.tile || 16, slices, near: scene.near, far: scene.far, sliceNear: null, projection });
  return Array.from({ length: slices }, (_, i) => sliceDepthRange(g, i));
}
