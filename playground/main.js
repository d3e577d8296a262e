// Playground: the plaza scene with moving coloured lights, lit through the public API only.
import { mat4 } from 'gl-matrix';
import { createClusteredLighting } from 'webgl-clustered-lights';
import { PLAZA_CAMERA, plazaLights, plazaMesh } from '../scenes/plaza.js';
import { createSceneRenderer } from '../scenes/renderer.js';

const canvas = /** @type {HTMLCanvasElement} */ (document.getElementById('view'));
const statsEl = /** @type {HTMLElement} */ (document.getElementById('stats'));
const errorEl = /** @type {HTMLElement} */ (document.getElementById('error'));

/** Errors in plain words on the page, never a blank canvas. @param {string} title @param {unknown} e */
function showError(title, e) {
  errorEl.style.display = 'block';
  errorEl.textContent = `${title}\n\n${e instanceof Error ? `${e.name}: ${e.message}` : String(e)}`;
  console.error(e);
}

function start() {
  const params = new URLSearchParams(location.search);
  const count = Number(params.get('lights') || 2048);
  const gl = canvas.getContext('webgl2', { antialias: false });
  if (!gl) { showError('This browser has no WebGL2.', 'canvas.getContext("webgl2") returned null'); return; }
  const cl = createClusteredLighting(gl, { maxLights: Math.max(count, 1) });
  const base = plazaLights(count);
  cl.setLights(base);
  const renderer = createSceneRenderer(gl, cl, plazaMesh());
  const view = mat4.create(), proj = mat4.create(), viewProj = mat4.create();
  let angle = 0, last = performance.now(), frames = 0, fpsT = last, fps = 0;

  function frame(now) {
    const dt = Math.min(0.1, (now - last) / 1000);
    last = now;
    const w = Math.max(1, Math.round(canvas.clientWidth * devicePixelRatio));
    const h = Math.max(1, Math.round(canvas.clientHeight * devicePixelRatio));
    if (canvas.width !== w || canvas.height !== h) { canvas.width = w; canvas.height = h; cl.resize(w, h); }
    angle += dt * 0.1;
    const eye = [Math.sin(angle) * 40, PLAZA_CAMERA.eye[1], Math.cos(angle) * 40];
    mat4.lookAt(view, eye, PLAZA_CAMERA.target, PLAZA_CAMERA.up);
    mat4.perspective(proj, PLAZA_CAMERA.fovY, w / h, PLAZA_CAMERA.near, PLAZA_CAMERA.far);
    mat4.multiply(viewProj, proj, view);
    const t = now / 1000;
    for (let i = 0; i < count; i += 1) {
      const b = base[i], p = b.position;
      cl.setLight(i, { ...b, position: [p[0] + Math.sin(t + i) * 1.5, p[1], p[2] + Math.cos(t * 0.7 + i) * 1.5] });
    }
    const t0 = performance.now();
    cl.update({ view, projection: proj });
    gl.viewport(0, 0, w, h);
    gl.clearColor(0, 0, 0, 1);
    gl.enable(gl.DEPTH_TEST);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    renderer.draw({ viewProj, eye, mode: 0 });
    const cpu = performance.now() - t0;
    frames++;
    if (now - fpsT > 1000) { fps = (frames * 1000) / (now - fpsT); frames = 0; fpsT = now; }
    statsEl.textContent = `${count} lights · ${cl.maskFormat} masks · ${fps.toFixed(1)} fps · CPU ${cpu.toFixed(1)} ms/frame`;
    requestAnimationFrame(frame);
  }
  requestAnimationFrame(frame);
}

try { start(); } catch (e) { showError('The clustered lighting could not start.', e); }
