// The GPU side of one clustered lighting: the mask-format choice (self-test), the four passes,
// their per-frame sequence with optional per-pass GPU timers and error checks, and the "cpu"
// culling mode that uploads CPU-made records into the same textures.

import { sources } from '../glsl/manifest.js';
import { createCompactPass } from '../passes/compact.js';
import { createDepthBoundsPass } from '../passes/depthBounds.js';
import { createLightBoundsPass } from '../passes/lightBounds.js';
import { createLightRasterPass } from '../passes/lightRaster.js';
import { createOccupancyPass } from '../passes/occupancy.js';
import { cpuMasks, cpuRecords } from './cpuCulling.js';
import { CapabilityError } from './errors.js';
import { BOUNDS_PER_ROW, LIGHTS_PER_ROW, maskFormatInfo } from './layout.js';
import { maskSelfTest } from './selfTest.js';
import { createPassTimers } from './timers.js';

/**
 * @param {WebGL2RenderingContext} gl @param {import('./gl/tracker.js').Tracker} res
 * @param {{wanted: 'auto' | 'rgba8' | 'float', capacity: number, occupancy: boolean, maxLights: number,
 *          checkErrors: boolean, gpuTimers: boolean, depthCulling: 'off' | 'behind' | 'range'}} o
 */
export function createPipeline(gl, res, o) {
  /** @type {Record<string, {ok: boolean, reason: string}>} */ const selfTest = {};
  const order = o.wanted === 'auto' ? /** @type {const} */ (['float', 'rgba8']) : [o.wanted];
  /** @type {import('./layout.js').MaskFormat | null} */ let format = null;
  for (const f of order) {
    selfTest[f] = maskSelfTest(gl, res, sources, f);
    if (selfTest[f].ok) { format = f; break; }
  }
  if (!format) {
    throw new CapabilityError(`maskFormat=${JSON.stringify(o.wanted)}: the mask self-test failed (${order.map((f) => `${f}: ${selfTest[f].reason}`).join('; ')})` +
      (o.wanted === 'float' ? '; use "rgba8" or "auto"' : ''));
  }
  const mask = maskFormatInfo(gl, format);
  const recordTexels = Math.ceil((o.capacity + 2) / 8);
  /** @type {Record<string, string | number | boolean>} */
  const defines = {
    CL_LIGHTS_PER_ROW: LIGHTS_PER_ROW, CL_BOUNDS_PER_ROW: BOUNDS_PER_ROW, CL_BITS: mask.bits, CL_MASK_FLOAT: mask.float,
    CL_RECORD_TEXELS: recordTexels, CL_CAPACITY: o.capacity, CL_OCCUPANCY: o.occupancy,
    CL_SPOTS: true, CL_OVERFLOW: true, // the general forward chunk; variants switch these off
    CL_DEPTH_CULLING: ['off', 'behind', 'range'].indexOf(o.depthCulling),
  };
  const ctx = { res, sources, defines };
  const bounds = createLightBoundsPass(gl, { ...ctx, maxLights: o.maxLights });
  const raster = createLightRasterPass(gl, { ...ctx, mask });
  const occupancy = createOccupancyPass(gl, { ...ctx, enabled: o.occupancy });
  const compact = createCompactPass(gl, { ...ctx, recordTexels });
  const depthPass = createDepthBoundsPass(gl, { ...ctx, enabled: o.depthCulling !== 'off' });
  const passes = [depthPass, bounds, raster, occupancy, compact];
  const timers = createPassTimers(gl, res, o.gpuTimers);
  /** @type {import('./layout.js').Layout | null} */ let layout = null;

  /** checkErrors mode: name the pass that raised a GL error. @param {string} pass */
  function after(pass) {
    if (!o.checkErrors) return;
    const e = gl.getError();
    if (e !== gl.NO_ERROR) throw new Error(`GL error 0x${e.toString(16)} after pass ${pass}`);
  }
  /** @param {string} name @param {() => void} fn */
  const step = (name, fn) => { timers.time(name, fn); after(name); };

  /** @param {WebGLTexture | null} tex @param {number} w @param {number} h @param {number} format @param {number} type @param {ArrayBufferView} data */
  function upload(tex, w, h, format, type, data) {
    gl.bindTexture(gl.TEXTURE_2D, tex);
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, w, h, format, type, data);
    gl.bindTexture(gl.TEXTURE_2D, null);
  }

  return {
    format, mask, selfTest, defines, recordTexels, timers,
    get records() { return compact.texture; },
    get recordsBuffer() { return compact.buffer; },
    get boundsBuffer() { return bounds.buffer; },
    get tileMask() { return raster.tileMask; },
    get sliceMask() { return raster.sliceMask; },
    get tileOcc() { return occupancy.tileOcc; },
    get sliceOcc() { return occupancy.sliceOcc; },
    get tileDepth() { return depthPass.tileDepth; },
    get slicing() { return depthPass.slicing; },
    get depthFramebuffers() { return depthPass.framebuffers; },
    /** @param {import('./layout.js').Layout} L */
    resize(L) {
      layout = L;
      for (const p of passes) p.resize(L);
    },
    /**
     * The GPU frame: bounds, masks, occupancy, compaction.
     * @param {import('./gl/uniforms.js').FrameUniforms} u @param {number} clusters
     * @param {() => WebGLTexture} lights uploads what changed, returns the light texture @param {number} count
     * @param {import('../passes/depthBounds.js').DepthInput | null} depth @param {ArrayLike<number>} projection
     */
    run(u, clusters, lights, count, depth, projection) {
      timers.begin();
      /** @type {WebGLTexture} */ let tex = /** @type {any} */ (null);
      step('upload', () => { tex = lights(); });
      if (o.depthCulling !== 'off') step('depthBounds', () => depthPass.run(u, depth, projection));
      if (count > 0) {
        const d = { tileDepth: depthPass.tileDepth, slicing: depthPass.slicing };
        step('lightBounds', () => bounds.run(u, tex, count, d.slicing));
        step('lightRaster', () => raster.run(u, bounds.texture, count, d));
        step('occupancy', () => occupancy.run(u, raster.tileMask, raster.sliceMask));
        step('compact', () => compact.run(u, clusters, {
          tileMask: raster.tileMask, sliceMask: raster.sliceMask, tileOcc: occupancy.tileOcc, sliceOcc: occupancy.sliceOcc, bounds: bounds.texture, ...d,
        }));
      }
      timers.end();
    },
    /**
     * The "cpu" frame: records (and masks, if a cluster overflows) built on the CPU, uploaded.
     * @param {import('./gl/uniforms.js').FrameUniforms} u @param {import('./grid.js').Grid} g
     * @param {import('./bounds.js').ViewLight[]} lights @param {number} capacity
     */
    runCpu(u, g, lights, capacity) {
      const L = /** @type {import('./layout.js').Layout} */ (layout);
      timers.begin();
      // The CPU knows no depths: the slicing texture gets the uniform slicing the records use.
      if (o.depthCulling !== 'off') step('depthBounds', () => depthPass.run(u, null, []));
      const made = cpuRecords(g, L, lights, capacity);
      step('upload', () => {
        upload(compact.texture, L.recordWidth, made.rows, gl.RGBA_INTEGER, gl.UNSIGNED_INT, made.records);
        if (made.overflowed) {
          const m = cpuMasks(g, L, lights, mask);
          upload(raster.tileMask, L.tileMask.width, L.tileMask.height, gl.RGBA, mask.type, m.tile);
          upload(raster.sliceMask, L.sliceMask.width, L.sliceMask.height, gl.RGBA, mask.type, m.slice);
        }
      });
      if (made.overflowed) step('occupancy', () => occupancy.run(u, raster.tileMask, raster.sliceMask));
      timers.end();
      return made;
    },
    dispose() {
      for (const p of passes) p.dispose();
    },
  };
}
