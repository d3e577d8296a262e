// The playground's core: owns the clustered lighting (through the public API only), the scene,
// the lights (CPU-animated or GPU-resident), the renderer and the debug views, and turns the
// state into GL objects. set() applies changes and rebuilds only what they touch; a change the
// device cannot take (a grid that does not fit, a mask format that fails its self-test) is
// undone and reported in plain words. frame(t) draws one frame at animation time t.

import { createClusteredLighting } from 'webgl-clustered-lights';
import { cameraMatrices } from './camera.js';
import { createDiff } from './diff.js';
import { createGpuLights } from './gpuLights.js';
import { animateOnCpu, makeLights } from './lights.js';
import { createOverlays } from './overlays.js';
import { createRenderer } from './render.js';
import { SCENES } from './scenes/index.js';
import { SCENE_KEYS, coerce, defaultOf, SCHEMA } from './state.js';
import { createShadeTimer } from './stats.js';

/** Store capacity for n lights: the next power of two (a count change rarely rebuilds). @param {number} n */
const maxLightsFor = (n) => Math.min(65536, Math.max(256, 2 ** Math.ceil(Math.log2(n))));

/**
 * @param {{canvas: HTMLCanvasElement, gl: WebGL2RenderingContext, state: Record<string, any>,
 *          notify: (msg: string) => void}} o
 */
export function createApp({ canvas, gl, state, notify }) {
  const renderer = createRenderer(gl);
  const overlays = createOverlays(gl);
  const diff = createDiff(gl);
  const gpu = createGpuLights(gl);
  const shadeTimer = createShadeTimer(gl);
  /** @type {ReturnType<typeof createClusteredLighting> | null} */ let cl = null;
  /** @type {import('./lights.js').LightSet | null} */ let lights = null;
  const built = { scene: '', cl: '', lights: '', gpu: false };
  let lightsDirty = true, size = [0, 0];
  /** CPU ms of the last frame: all, moving the lights (CPU: every light; GPU: one draw), cl.update, drawing. */
  const last = { cpuMs: 0, lightMs: 0, lightWrites: 0, updateMs: 0, drawMs: 0, time: 0 };

  /** Drawing-buffer size for the canvas's CSS size and the resolution control. */
  function wantedSize() {
    const dpr = window.devicePixelRatio || 1;
    return [Math.max(1, Math.round(canvas.clientWidth * dpr * state.res)), Math.max(1, Math.round(canvas.clientHeight * dpr * state.res))];
  }

  /** Make the GL objects match the state (each part only when its inputs changed). */
  function sync() {
    const scene = SCENES[state.scene];
    if (built.scene !== state.scene) { renderer.setScene(scene.parts()); built.scene = state.scene; }
    const clKey = [state.tile, state.slices, state.capacity, state.mask, maxLightsFor(state.lights)].join();
    if (built.cl !== clKey || !cl) {
      const next = createClusteredLighting(gl, {
        maxLights: maxLightsFor(state.lights), tileSize: state.tile || 'auto', slices: state.slices || 'auto', maxLightsPerCluster: state.capacity || 'auto',
        maskFormat: state.mask, gpuTimers: true,
      });
      try {
        renderer.setChunk(next.glsl);
        const [w, h] = wantedSize();
        next.resize(w, h);
      } catch (e) { next.dispose(); throw e; }
      if (cl) cl.dispose();
      cl = next;
      built.cl = clKey; built.lights = ''; built.gpu = false; size = [0, 0];
    }
    const lightsKey = ['scene', 'lights', 'seed', 'spots', 'falloff', 'radius', 'cutoff', 'intensity'].map((k) => state[k]).join();
    const c = /** @type {NonNullable<typeof cl>} */ (cl);
    if (built.lights !== lightsKey || built.gpu !== state.gpuLights) {
      if (built.lights !== lightsKey) lights = makeLights(state);
      const L = /** @type {import('./lights.js').LightSet} */ (lights);
      if (state.gpuLights) {
        c.setCulling('gpu');
        gpu.setLights(L);
        c.useGpuLights({ buffer: gpu.buffer, count: L.count });
      } else {
        c.useGpuLights(null);
        c.setLights(/** @type {any[]} */ (L.specs));
      }
      built.lights = lightsKey; built.gpu = state.gpuLights; lightsDirty = true;
    }
    c.setCulling(state.mode === 'cpu' ? 'cpu' : 'gpu');
    const [w, h] = wantedSize();
    c.resize(w, h); // throws (and changes nothing) when the grid does not fit the device
  }

  /**
   * Apply changes (validated), resolve conflicts, rebuild; undo and report what cannot be built.
   * @param {Record<string, any>} partial
   * @returns {string[]} notices
   */
  function set(partial) {
    const notices = [];
    /** @type {Record<string, any>} */ const ch = {};
    for (const [k, v] of Object.entries(partial)) ch[k] = coerce(k, v);
    if ('scene' in ch && ch.scene !== state.scene) {
      for (const k of SCENE_KEYS) if (!(k in partial)) ch[k] = defaultOf(SCHEMA[k], ch.scene);
    }
    if (ch.mode === 'cpu' && (ch.gpuLights ?? state.gpuLights)) {
      ch.gpuLights = false;
      notices.push('CPU-culled mode runs the reference culler on the CPU, which needs the lights on the CPU: GPU light motion is now off.');
    } else if (ch.gpuLights === true && (ch.mode ?? state.mode) === 'cpu') {
      ch.mode = 'gpu';
      notices.push('GPU light motion keeps the lights on the GPU, where the CPU culler cannot read them: culling is now GPU clustered.');
    }
    const prev = { ...state };
    Object.assign(state, ch);
    try {
      sync();
    } catch (e) {
      if (!(e instanceof RangeError || (e instanceof Error && e.name === 'CapabilityError'))) throw e;
      Object.assign(state, prev);
      sync();
      notices.push(`That change cannot be built on this device, so it was undone: ${e.message}`);
    }
    notices.forEach(notify);
    return notices;
  }

  /** Clear and draw the scene (lit or a debug view) into the bound framebuffer. @param {string} view @param {string} mode @param {any} cam */
  function drawView(view, mode, cam) {
    const sky = SCENES[state.scene].sky;
    gl.viewport(0, 0, size[0], size[1]);
    gl.clearColor(sky[0], sky[1], sky[2], 1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    renderer.draw({
      viewProj: cam.viewProj, eye: cam.eye, exposure: state.exposure, cl, view, mode, reach: state.reach, heatMax: state.heatMax,
      markers: state.markers, lightCount: lights ? lights.count : 0, pixelScale: (size[1] / 2) * cam.projection[5],
    });
  }

  /**
   * Draw one frame at animation time t.
   * @param {number} t @param {{countDiff?: boolean}} [opt]
   */
  function frame(t, opt = {}) {
    const t0 = performance.now();
    const c = /** @type {NonNullable<typeof cl>} */ (cl), L = /** @type {import('./lights.js').LightSet} */ (lights);
    const [w, h] = wantedSize();
    if (w !== size[0] || h !== size[1]) {
      try {
        c.resize(w, h);
        canvas.width = w; canvas.height = h; size = [w, h];
      } catch (e) {
        notify(`The canvas cannot grow to ${w} x ${h} with these grid settings (${/** @type {Error} */ (e).message}); lower the resolution.`);
        if (!size[0]) throw e;
      }
    }
    const scene = SCENES[state.scene];
    const cam = cameraMatrices(state, size[0] / size[1], scene);
    last.lightWrites = 0;
    const tl = performance.now();
    if (state.gpuLights) gpu.run(t);
    else if (lightsDirty || (state.animate && t !== last.time)) { last.lightWrites = animateOnCpu(L, t, c); lightsDirty = false; }
    const t1 = performance.now();
    // The fast path of the README: the module's depth pre-pass of the opaque parts, then update()
    // with that depth (depth-aware culling, 'auto'). The CPU culler knows no depth.
    const depth = state.mode === 'gpu' ? c.depthPrepass(renderer.drawDepth(cam.viewProj)) : null;
    c.update(depth ? { view: cam.view, projection: cam.projection, depth } : { view: cam.view, projection: cam.projection });
    const t2 = performance.now();
    shadeTimer.begin();
    if (state.view === 'diff') {
      const ref = state.mode === 'brute' ? 'gpu' : 'brute';
      diff.render(size[0], size[1], (i) => drawView('lit', i === 0 ? state.mode : ref, cam), opt.countDiff !== false, `${JSON.stringify(state)} ${t} ${size}`);
    } else {
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      drawView(state.view, state.mode, cam);
    }
    if (state.grid) overlays.drawGrid(c.info.grid?.tileSize ?? 16); // the tile size in use ('auto' included)
    if (state.volumes) overlays.drawVolumes(/** @type {WebGLTexture} */ (c.uniforms.clLights), cam.viewProj, L.count); // never null once c.update() ran (above)
    shadeTimer.end();
    const t3 = performance.now();
    Object.assign(last, { cpuMs: t3 - t0, lightMs: t1 - tl, updateMs: t2 - t1, drawMs: t3 - t2, time: t });
    return cam;
  }

  try { sync(); } catch (e) { cleanup(); throw e; }

  function cleanup() {
    if (cl) cl.dispose();
    renderer.dispose(); overlays.dispose(); diff.dispose(); gpu.dispose(); shadeTimer.dispose();
    cl = null;
  }

  return {
    set, frame,
    get cl() { return /** @type {NonNullable<typeof cl>} */ (cl); },
    get lights() { return lights; },
    get size() { return size; },
    get last() { return last; },
    get diff() { return diff.result; },
    /** Collect a finished difference readback (cheap; call every animation frame). */
    poll() { diff.poll(); },
    get shadeMs() { return shadeTimer.latest; },
    dispose: cleanup,
  };
}
