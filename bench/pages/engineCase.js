// The shared part of the other engines' methods: the engine builds the plaza scene (its page's
// setup), this wraps its render call in the protocol's interface (ours.js has the same one),
// times the whole frame on the GPU where a timer query exists, and compares the final canvas
// (RGBA8, bottom row first, as the engine wrote it) with the group's reference.

import { createGpuTimer, median } from './gpuTimer.js';
import { imageError } from './imageError.js';
import { makeCanvas, readOnePixel, rendererInfo } from './loop.js';
import { JITTER } from './ours.js';
import { sceneDef } from './scene.js';

/**
 * @typedef {object} EngineScene what an engine page's setup returns
 * @property {WebGL2RenderingContext} gl the engine's context
 * @property {() => Promise<void> | void} ready waits until the engine can render (shaders compiled)
 * @property {() => void} render renders one frame to the canvas
 * @property {(dy: number) => void} moveCamera puts the camera dy metres above its place (ours.js: JITTER)
 * @property {() => number} lightsUsed lights the engine actually shades (docs/plaza.md)
 * @property {Record<string, any>} config what was configured, for the record
 * @property {() => void} dispose
 */

/**
 * @param {any} cfg the case (method, scene, lights, width, height, eps)
 * @param {(canvas: HTMLCanvasElement, def: ReturnType<typeof sceneDef>, cfg: any) => Promise<EngineScene>} setup
 * @param {boolean} comparable whether its image may be compared with the physical reference
 */
export async function createEngine(cfg, setup, comparable) {
  const t0 = performance.now();
  const canvas = makeCanvas(cfg.width, cfg.height);
  const def = sceneDef(cfg.scene, cfg.lights, cfg.eps);
  const s = await setup(canvas, def, cfg);
  const setupMs = performance.now() - t0;
  const f0 = performance.now();
  await s.ready();
  s.render();
  readOnePixel(s.gl);
  const firstFrameMs = performance.now() - f0;
  const gpu = createGpuTimer(s.gl);
  let k = 0;
  return {
    name: cfg.method,
    // Every other frame 1 mm higher, as ours, so no engine can reuse a still frame's culling.
    submit: () => { s.moveCamera(k++ & 1 ? JITTER : 0); gpu.time(() => s.render()); }, finish: () => { readOnePixel(s.gl); }, afterFrame: () => gpu.poll(),
    facts: { info: rendererInfo(s.gl), setupMs, firstFrameMs, engineConfig: s.config },
    /** @param {Float32Array | null} ref @param {{image: boolean}} want */
    async measure(ref, want) {
      await new Promise((r) => setTimeout(r, 50));
      gpu.poll();
      /** @type {any} */ const out = { lightsUsed: s.lightsUsed(), gpuMsByPass: gpu.available ? { frame: median(gpu.samples) } : null, gpuTimerSamples: gpu.samples.length };
      if (want.image && ref && comparable) {
        s.moveCamera(0);
        s.render(); // read at once: without preserveDrawingBuffer the canvas is valid until the task ends
        const px = new Uint8Array(cfg.width * cfg.height * 4);
        s.gl.readPixels(0, 0, cfg.width, cfg.height, s.gl.RGBA, s.gl.UNSIGNED_BYTE, px);
        out.error = imageError(px, ref, 1 / 255);
      }
      out.glError = s.gl.getError();
      return out;
    },
    dispose() { gpu.dispose(); s.dispose(); },
  };
}
