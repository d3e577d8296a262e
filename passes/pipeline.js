// The GPU frame: the mask format chosen by the self-test, the five passes, their per-pass
// timers and error checks, and the two ways a frame's lists are made: on the GPU (run), or
// uploaded from the CPU culler (runCpu) into the same textures.

import { CapabilityError } from '../gl/errors.js';
import { sources } from '../glsl/manifest.js';
import { createCompactPass } from './compact.js';
import { createDepthBoundsPass } from './depthBounds.js';
import { layoutDefines, maskFormatInfo } from './layout.js';
import { createLightBoundsPass } from './lightBounds.js';
import { createLightRasterPass } from './lightRaster.js';
import { maskSelfTest } from './maskSelfTest.js';
import { createOccupancyPass } from './occupancy.js';
import { createFinishTimers } from './finishTimers.js';
import { createSliceLevelsPass } from './sliceLevels.js';
import { createStatsPass } from './stats.js';
import { createPassTimers } from './timers.js';

/**
 * One frame as the passes see it (src/frame.js prepares it).
 * @typedef {object} Frame
 * @property {import('../glsl/frameUniforms.js').FrameUniforms} uniforms
 * @property {number} clusters clusters of the grid
 * @property {number} count lights 0..count-1 are culled
 * @property {import('./depthBounds.js').DepthInput | null} depth the scene's depth (depth-aware culling)
 * @property {number} widen the tiles' depths widened by this fraction each way (glsl/depthTiles.frag)
 * @property {boolean} occupancy does the occupancy pass run (the lights fill more than passes/occupancy.js OCCUPANCY_MIN_WORDS words; the uniforms say so to the shaders)
 */

/**
 * Where the passes read this frame's lights from: the CPU store, or a texture or buffer of the
 * application's (src/lightSource.js).
 * @typedef {object} LightSource
 * @property {() => void} upload bring the store up to date (uploads what changed, or copies the GPU buffer)
 * @property {() => WebGLTexture} texture the light store texture of this frame
 * @property {boolean} spots might a light be a spot (compaction drops the cone test where none is)
 */

/**
 * Records (and, when a cluster overflows, the masks the shader then walks) made on the CPU:
 * `records` cluster by cluster (recordLayers * 4 uints each, cluster index order), `layers` the
 * same laid out as the records texture's layers.
 * @typedef {{records: Uint32Array, layers: Uint32Array, overflowed: number, masks: {tile: ArrayBufferView, slice: ArrayBufferView} | null}} CpuLists
 */

/**
 * @param {WebGL2RenderingContext} gl @param {import('../gl/tracker.js').Tracker} tracker
 * @param {{wanted: 'auto' | 'rgba8' | 'float', occupancy: boolean, maxLights: number, checkErrors: boolean,
 *          gpuTimers: boolean | 'finish', depthCulling: 'auto' | 'off' | 'behind' | 'range', stats: boolean}} o stats: reduce the records
 *          to statistics every STATS_EVERY frames or more (statsInterval), read back frames later (passes/stats.js), for the grid controller
 */
export function createPipeline(gl, tracker, o) {
  /** @type {Record<string, {ok: boolean, reason: string}>} */ const selfTest = {};
  const order = o.wanted === 'auto' ? /** @type {const} */ (['float', 'rgba8']) : [o.wanted];
  /** @type {import('./layout.js').MaskFormat | null} */ let format = null;
  for (const f of order) {
    selfTest[f] = maskSelfTest(gl, tracker, sources, f);
    if (selfTest[f].ok) { format = f; break; }
  }
  if (!format) {
    throw new CapabilityError(`maskFormat=${JSON.stringify(o.wanted)}: the mask self-test failed (${order.map((f) => `${f}: ${selfTest[f].reason}`).join('; ')})` +
      (o.wanted === 'float' ? '; use "rgba8" or "auto"' : ''));
  }
  const mask = maskFormatInfo(gl, format);
  /** @type {Record<string, string | number | boolean>} */
  const defines = {
    ...layoutDefines(mask), CL_OCCUPANCY: o.occupancy,
    CL_SPOTS: true, CL_OVERFLOW: true, // the general forward chunk; variants switch these off
    CL_DEPTH_CULLING: ['off', 'behind', 'range', 'auto'].indexOf(o.depthCulling) === 1 ? 1 : o.depthCulling === 'off' ? 0 : 2,
  };
  const ctx = { tracker, sources, defines };
  const bounds = createLightBoundsPass(gl, { ...ctx, maxLights: o.maxLights });
  const raster = createLightRasterPass(gl, { ...ctx, mask });
  const levels = createSliceLevelsPass(gl, { ...ctx, mask });
  const occupancy = createOccupancyPass(gl, { ...ctx, enabled: o.occupancy });
  const compact = createCompactPass(gl, ctx);
  const depthPass = createDepthBoundsPass(gl, { ...ctx, enabled: o.depthCulling !== 'off' });
  const stats = createStatsPass(gl, ctx);
  const passes = [depthPass, bounds, raster, levels, occupancy, compact, stats];
  let frames = 0;
  const timers = o.gpuTimers === 'finish' ? createFinishTimers(gl, tracker) : createPassTimers(gl, tracker, o.gpuTimers);
  /** @type {import('./layout.js').Layout | null} */ let layout = null;
  /** @type {import('./depthBounds.js').DepthInput | null} */ let depth = null; // the last frame's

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
  /** This frame's records (GPU- or CPU-made alike) into the statistics, every STATS_EVERY frames or more (passes/stats.js statsInterval). @param {import('../glsl/frameUniforms.js').FrameUniforms} u */
  function recordStats(u) {
    if (o.stats && !stats.idle(frames)) step('stats', () => stats.run(u, /** @type {WebGLTexture} */ (compact.texture), frames));
  }
  /** Every layer of the records (CPU lists: layer-major uints, passes/layout.js). @param {Uint32Array} layers */
  function uploadRecords(layers) {
    const l = /** @type {import('./layout.js').Layout} */ (layout);
    gl.bindTexture(gl.TEXTURE_2D_ARRAY, compact.texture);
    gl.texSubImage3D(gl.TEXTURE_2D_ARRAY, 0, 0, 0, 0, l.recordWidth, l.recordHeight, l.recordLayers, gl.RGBA_INTEGER, gl.UNSIGNED_INT, layers);
    gl.bindTexture(gl.TEXTURE_2D_ARRAY, null);
  }

  return {
    format, mask, selfTest, defines, timers,
    get records() { return compact.texture; },
    get boundsBuffer() { return bounds.buffer; },
    get tileMask() { return raster.tileMask; },
    get sliceMask() { return raster.sliceMask; },
    get tileOcc() { return occupancy.tileOcc; },
    get sliceOcc() { return occupancy.sliceOcc; },
    get tiles() { return depthPass.tiles; },
    /** the depth the forward chunk may read (glsl/tiles.glsl clHidden), or a placeholder */
    get sceneDepth() { return depthPass.shadedDepth(depth); },
    get tilesFramebuffer() { return depthPass.framebuffer; },
    get layout() { return layout; },
    /** Record statistics of a recent frame (passes/stats.js), or null. */
    get stats() { return stats.latest; },
    /** The layout generation statistics must match to speak of the grid in use. */
    get statsLayout() { return stats.layout; },
    /** Take statistics that have arrived (call before a frame's work is queued: never waits). */
    pollStats() { stats.poll(); },
    /** @param {import('./layout.js').Layout} l */
    resize(l) {
      layout = l;
      for (const p of passes) p.resize(l);
    },
    /**
     * The GPU frame: bounds, masks, occupancy, compaction.
     * @param {Frame} frame @param {LightSource} lights
     */
    run(frame, lights) {
      const u = frame.uniforms;
      depth = frame.depth;
      timers.begin();
      step('upload', () => lights.upload());
      if (o.depthCulling !== 'off') step('depthBounds', () => depthPass.run(u, frame.depth, frame.widen));
      if (frame.count > 0) {
        step('lightBounds', () => bounds.run(u, lights.texture(), frame.count));
        step('lightRaster', () => raster.run(u, bounds.texture, frame.count));
        step('sliceLevels', () => levels.run(u, raster.sliceMask));
        if (frame.occupancy) step('occupancy', () => occupancy.run(u, raster.tileMask, raster.sliceMask, levels.texture, /** @type {any} */ (layout).fineSlices));
        step('compact', () => compact.run(u, {
          tileMask: raster.tileMask, sliceMask: raster.sliceMask, sliceLevels: levels.texture, tileOcc: occupancy.tileOcc, sliceOcc: occupancy.sliceOcc,
          bounds: bounds.texture, tiles: depthPass.tiles,
        }, lights.spots));
        recordStats(u);
      }
      frames++;
      timers.end();
    },
    /**
     * The "cpu" frame: records (and masks, if a cluster overflows) made by the CPU culler, uploaded.
     * @param {Frame} frame @param {CpuLists} made
     */
    runCpu(frame, made) {
      const l = /** @type {import('./layout.js').Layout} */ (layout);
      depth = frame.depth; // the lists ignore it; the forward chunk's clHidden still reads it
      timers.begin();
      // The CPU knows no depths: the slicing texture gets the uniform slicing the records use.
      if (o.depthCulling !== 'off') step('depthBounds', () => depthPass.run(frame.uniforms, null, 0));
      step('upload', () => {
        uploadRecords(made.layers);
        if (made.masks) {
          upload(raster.tileMask, l.tileMask.width, l.tileMask.height, gl.RGBA, mask.type, made.masks.tile);
          upload(raster.sliceMask, l.sliceMask.width, l.sliceMask.height, gl.RGBA, mask.type, made.masks.slice);
        }
      });
      if (made.masks && frame.occupancy) step('occupancy', () => occupancy.run(frame.uniforms, raster.tileMask, raster.sliceMask, levels.texture, l.fineSlices));
      recordStats(frame.uniforms); // an automatic capacity follows the CPU's lists too
      frames++;
      timers.end();
    },
    dispose() {
      for (const p of passes) p.dispose();
    },
  };
}
