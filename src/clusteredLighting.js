// createClusteredLighting: the public object. It owns the light store and the four passes,
// runs them in update() with no readback and no wait, and hands the forward shader its GLSL
// chunk and uniforms.

import { mat4 } from 'gl-matrix';
import * as twgl from 'twgl.js';
import { sources } from '../glsl/manifest.js';
import * as check from './check.js';
import { CHUNK_TEXTURES, bindChunkUniforms, chunkSource } from './chunk.js';
import { StateError } from './errors.js';
import { checkCamera, fillFrame } from './frame.js';
import { baseState, restoreState, saveState } from './gl/state.js';
import { createTracker } from './gl/tracker.js';
import { emptyFrameUniforms } from './gl/uniforms.js';
import { buildProgram } from './gl/program.js';
import { checkGpuLights, copyGpuLights } from './gpuLights.js';
import { createForwardProgram } from './forwardProgram.js';
import { watchContext } from './contextLoss.js';
import { makeGrid } from './grid.js';
import { BOUNDS_FLOATS, computeLayout, memoryOf } from './layout.js';
import { parseOptions } from './options.js';
import { createLightStore } from './lightStore.js';
import { createPipeline } from './pipeline.js';
import { debugReadback } from './debugReadback.js';
import { createDepthPrepass } from './depthPrepass.js';
import { viewLights } from './reference.js';

/**
 * Camera of one frame. near/far are read from a standard perspective matrix when omitted; pass
 * them for infinite-far or reversed-depth projections (far is then the slicing distance: depths
 * beyond it share the last slice, nothing is culled by it).
 * @typedef {object} Camera
 * @property {ArrayLike<number>} view world-to-view matrix (rigid), column-major
 * @property {ArrayLike<number>} projection perspective projection, column-major, clip w = -z_view
 * @property {number} [near]
 * @property {number} [far]
 */

/** @param {unknown} gl */
function isWebGL2(gl) {
  return typeof WebGL2RenderingContext !== 'undefined' && gl instanceof WebGL2RenderingContext;
}

/**
 * Create the clustered lighting of one WebGL2 context.
 * @param {WebGL2RenderingContext} gl
 * @param {import('./options.js').ClusteredLightingOptions} [options]
 */
export function createClusteredLighting(gl, options) {
  if (!isWebGL2(gl)) {
    throw new TypeError(`gl=${check.show(gl)}, must be a WebGL2RenderingContext (WebGL1 has no transform feedback or integer textures)`);
  }
  const maxTf = gl.getParameter(gl.MAX_TRANSFORM_FEEDBACK_INTERLEAVED_COMPONENTS);
  const maxTex = gl.getParameter(gl.MAX_TEXTURE_SIZE);
  const o = parseOptions(options, maxTf);
  const { maxLights, tileSize, slices, capacity, occupancy, checkErrors, gpuTimers, depthCulling } = o;
  const wanted = o.maskFormat;
  let culling = o.culling, lodPixels = o.lodPixels;

  const res = createTracker(gl);
  const u = emptyFrameUniforms();
  const programCache = new WeakMap();
  /** @type {ReturnType<typeof createPipeline>} */ let pipe;
  const store = createLightStore(gl, res, maxLights);
  const prepass = createDepthPrepass(gl, res);
  /** @type {unknown} */ let restoreError = null;
  /** @type {import('./layout.js').Layout | null} */ let layout = null;
  /** @type {{texture: WebGLTexture | null, buffer: WebGLBuffer | null, count: number} | null} */ let gpuLights = null;
  let size = [0, 0], disposed = false, frames = 0, lastCount = 0;
  /** @type {import('./grid.js').Grid | null} */ let grid = null;
  /** @type {Uint32Array | null} */ let cpuRecordWords = null; // the last frame's records in 'cpu' mode
  // "Nothing changed, nothing done": the inputs of the last frame that ran the passes, and
  // whether anything outside them (resize, restore, mode, GPU lights) invalidated its results.
  /** @type {number[] | null} */ let lastKey = null;
  let stale = true, skipped = 0;
  /** What the scene of the last update() needs from the forward shader (its variant). */
  let features = { spots: true, overflow: true };

  /** Choose the mask format (self-test) and build every GL object. */
  function build() {
    const snap = saveState(gl, true); // creation: exact restore, a one-time cost
    try {
      baseState(gl);
      pipe = createPipeline(gl, res, { wanted, capacity, occupancy, maxLights, checkErrors, gpuTimers, depthCulling });
      store.allocate(); // (re)uploads every light from the CPU copy at the next update()
      if (layout) pipe.resize(layout);
      stale = true;
    } catch (e) {
      res.disposeAll();
      throw e;
    } finally {
      restoreState(gl, snap, res.released);
    }
  }

  /** @param {number} w @param {number} h */
  function layoutFor(w, h) {
    return computeLayout({ width: w, height: h, tileSize, slices, maxLights, capacity, mask: pipe.mask, maxTextureSize: maxTex, maxTfComponents: maxTf });
  }

  function alive() {
    if (disposed) throw new StateError('this clustered lighting was disposed; create a new one');
    if (restoreError) throw restoreError;
  }

  /** The texture the passes read lights from this frame (uploads or GPU-copies what changed). */
  function lightTexture() {
    if (!gpuLights) { store.upload(); return /** @type {WebGLTexture} */ (store.texture); }
    if (gpuLights.texture) return gpuLights.texture;
    copyGpuLights(gl, /** @type {WebGLBuffer} */ (gpuLights.buffer), gpuLights.count, /** @type {WebGLTexture} */ (store.texture));
    return /** @type {WebGLTexture} */ (store.texture);
  }

  build();
  const unwatch = watchContext(gl, {
    lost() { res.forget(); gpuLights = null; }, // the application's GPU lights died with the context
    restored() {
      try { build(); } catch (e) { restoreError = e; }
    },
  });

  const api = {
    /** Mask format in use after the self-test: 'float' or 'rgba8'. */
    get maskFormat() { return pipe.format; },
    /** Light indices a cluster record holds; more lights in a cluster take the (exact, slower) mask walk. */
    get capacity() { return capacity; },
    /** Store capacity. */
    get maxLights() { return maxLights; },
    /** 'gpu' or 'cpu' (see the culling option). */
    get culling() { return culling; },
    /** Lights currently shaded (indices 0 .. lightCount-1). */
    get lightCount() { return gpuLights ? gpuLights.count : store.count; },
    set lightCount(n) { api.setLightCount(n); },

    /** @param {number} n lights 0..n-1 are shaded */
    setLightCount(n) { alive(); store.setCount(n); },

    /**
     * Set one light. Only changed lights are uploaded at the next update().
     * @param {number} i index < maxLights @param {import('./lights.js').LightSpec} light
     */
    setLight(i, light) { alive(); store.set(check.int('light index', i, 0, maxLights - 1), [light]); },

    /**
     * Set lights start.. from an array and, when start is 0, make their number the light count.
     * All are checked before any is written.
     * @param {import('./lights.js').LightSpec[]} lights @param {number} [start]
     */
    setLights(lights, start = 0) {
      alive();
      store.set(start, lights);
      if (start === 0) store.setCount(lights.length);
    },

    /** @param {number} i @returns {import('./lights.js').LightSpec | null} */
    getLight(i) { return store.get(i); },

    /**
     * Light level of detail: skip lights whose volume projects narrower than n pixels (0: off).
     * @param {number} n
     */
    setLodPixels(n) { alive(); lodPixels = check.int('lodPixels', n, 0, 4096); },
    get lodPixels() { return lodPixels; },

    /**
     * Switch between GPU culling and the CPU reference culler (the classic approach).
     * @param {'gpu' | 'cpu'} mode
     */
    setCulling(mode) {
      alive();
      const m = check.oneOf('culling', mode, /** @type {const} */ (['gpu', 'cpu']));
      if (m === 'cpu' && gpuLights) throw new StateError('culling="cpu" needs the lights on the CPU; call useGpuLights(null) first');
      if (m !== culling) stale = true;
      culling = m;
    },

    /**
     * Lights that live on the GPU: a texture in the store layout (README "GPU lights"), or a
     * buffer of 12 floats per light copied GPU-side into the store each update. null: back to
     * the CPU store. No per-light CPU work happens in either case. A buffer must hold count
     * lights (checked); a texture gets NEAREST min/mag filters set (texelFetch reads zeros from
     * an incomplete texture). After a context loss, hand them over again.
     * @param {{texture?: WebGLTexture, buffer?: WebGLBuffer, count: number} | null} src
     */
    useGpuLights(src) {
      alive();
      if (src === null) { gpuLights = null; store.markAll(); return; }
      if (culling === 'cpu') throw new StateError('useGpuLights: culling is "cpu", which needs the lights on the CPU; setCulling("gpu") first');
      gpuLights = checkGpuLights(gl, src, maxLights);
    },

    /**
     * Subtract `origin` from every light position before it reaches the GPU (float32). Render
     * your geometry relative to the same origin and pass the view matrix of the real camera.
     * @param {ArrayLike<number>} origin
     */
    setOrigin(origin) { alive(); store.setOrigin(origin); },
    get origin() { return store.origin; },

    /**
     * Size of the viewport that will be shaded, in pixels (gl_FragCoord units). Cheap to call
     * every frame: only a new size reallocates the grid-sized targets.
     * @param {number} width @param {number} height
     */
    resize(width, height) {
      alive();
      check.int('width', width, 1, maxTex);
      check.int('height', height, 1, maxTex);
      if (layout && size[0] === width && size[1] === height) return; // unchanged: nothing to do
      const L = layoutFor(width, height); // throws before anything changes
      layout = L;
      size = [width, height];
      if (gl.isContextLost()) return;
      const snap = saveState(gl, o.preserveAll);
      try {
        stale = true;
        pipe.resize(L);
      } finally {
        restoreState(gl, snap, res.released);
      }
    },

    /**
     * Build this frame's cluster lists on the GPU. No readback, no wait. When nothing changed
     * since the last frame (camera, grid, lights, mode; CPU-side lights only) no pass runs and
     * no GL call is made: the lists of the last frame stay in use.
     * @param {Camera} camera
     */
    update(camera) {
      alive();
      const { view, projection, near, far, depth } = checkCamera(camera);
      if (depth && depthCulling === 'off') throw new TypeError('camera.depth: create with depthCulling "behind" or "range" to use the scene depth');
      if (!layout) {
        if (!(gl.drawingBufferWidth > 0 && gl.drawingBufferHeight > 0)) {
          throw new RangeError(`update: no resize() yet and the drawing buffer is ${gl.drawingBufferWidth}x${gl.drawingBufferHeight} ` +
            '(a zero-size canvas): call resize(width, height) with the size you shade, each at least 1');
        }
        api.resize(gl.drawingBufferWidth, gl.drawingBufferHeight);
      }
      const L = /** @type {import('./layout.js').Layout} */ (layout);
      const g = makeGrid({ width: size[0], height: size[1], tileSize, slices, near, far, sliceNear: o.sliceNear, projection, lodPixels });
      const rel = mat4.translate(new Float64Array(16), /** @type {any} */ (view), /** @type {any} */ (store.origin));
      const count = api.lightCount;
      features = { spots: gpuLights ? true : store.hasSpots(), overflow: count > capacity };
      fillFrame(u, g, L, rel, count);
      grid = g;
      lastCount = count;
      frames++;
      // Same camera, grid, lights and mode as the last frame: its lists are still right.
      // (GPU-resident lights and a depth texture may have changed without us knowing: they always run.)
      const key = [...u.clGrid, ...u.clScreen, ...u.clSlicing, ...u.clProj, ...u.clView, ...u.clCounts, culling === 'cpu' ? 1 : 0];
      if (!stale && !gpuLights && !depth && !store.dirty && lastKey && key.every((v, i) => v === /** @type {number[]} */ (lastKey)[i])) {
        skipped++;
        return;
      }
      lastKey = null;
      if (gl.isContextLost()) return;
      const snap = saveState(gl, o.preserveAll);
      try {
        baseState(gl);
        gl.activeTexture(gl.TEXTURE0);
        if (culling === 'cpu') {
          store.upload(); // the forward pass still reads the light store
          cpuRecordWords = pipe.runCpu(u, g, viewLights(rel, store.data, count), capacity).records;
        } else {
          cpuRecordWords = null;
          pipe.run(u, g.clusterCount, lightTexture, count, depth, projection);
        }
        lastKey = key;
        stale = false;
      } finally {
        restoreState(gl, snap, res.released);
      }
    },

    /**
     * GPU milliseconds per pass of a recent frame ({frame, upload, lightBounds, lightRaster,
     * occupancy, compact, total}), or null: gpuTimers off, no timer extension, or no result yet.
     */
    get gpuTimes() { return pipe.timers.latest; },

    /**
     * Uniform values of the forward chunk, ready for twgl.setUniforms(programInfo, cl.uniforms).
     * Valid after update(); read it again after every update() (textures change on resize).
     */
    get uniforms() {
      return {
        ...u, clLights: gpuLights && gpuLights.texture ? gpuLights.texture : store.texture,
        clRecords: pipe.records, clTileMask: pipe.tileMask, clSliceMask: pipe.sliceMask,
        clTileOcc: pipe.tileOcc, clSliceOcc: pipe.sliceOcc, ...(depthCulling !== 'off' ? { clSlicingTex: pipe.slicing } : {}),
      };
    },

    /**
     * With twgl.js: set the chunk's uniforms and textures on a twgl ProgramInfo (program in use).
     * @param {twgl.ProgramInfo} programInfo
     */
    setUniforms(programInfo) { alive(); twgl.setUniforms(programInfo, api.uniforms); },

    /**
     * Without twgl: bind the chunk's 6 textures to units firstUnit.. and set its uniforms on the
     * program in use. Returns the next free unit.
     * @param {WebGLProgram} program @param {number} [firstUnit]
     */
    bindUniforms(program, firstUnit = 0) {
      alive();
      return bindChunkUniforms(gl, program, api.uniforms, programCache, firstUnit, api.textureUniforms);
    },

    /** GLSL ES 3.00 forward chunk for this configuration (paste after #version and precision). */
    get glsl() { return chunkSource(sources, pipe.defines); },

    /** Names of the chunk's sampler uniforms (for applications that assign units themselves). */
    textureUniforms: depthCulling !== 'off' ? [...CHUNK_TEXTURES, 'clSlicingTex'] : CHUNK_TEXTURES,

    ...debugReadback(gl, res, () => ({ pipe, grid, layout, capacity, culling, frame: frames, lightCount: lastCount, cpuRecordWords }), alive),

    /**
     * Run a depth pre-pass into the module's own depth texture (the shaded viewport's size):
     * clears it, turns on depth testing with colour writes off, calls draw(gl) for you to draw
     * your opaque geometry (a depth-only program is cheapest), restores your state, and returns
     * what update() takes as camera.depth. reversed: clear to 0 and keep the nearer GREATER depth.
     * @param {(gl: WebGL2RenderingContext) => void} draw @param {{reversed?: boolean}} [opt]
     */
    depthPrepass(draw, opt) {
      alive();
      if (!layout) throw new StateError('depthPrepass: call resize(width, height) first');
      return prepass.run(size[0], size[1], draw, check.options('depthPrepass', opt, { reversed: false }).reversed);
    },

    /**
     * Compile and link an application program whose sources may `#include "clustered"` (the
     * forward chunk, with this configuration's defines) instead of pasting cl.glsl. Errors throw
     * ShaderError naming `name`, the file (yours or the chunk's) and the numbered source at the
     * failing line. The program is yours: dispose() does not delete it.
     * @param {string} vertexSource @param {string} fragmentSource @param {{name?: string}} [opt]
     * @returns {WebGLProgram}
     */
    createProgram(vertexSource, fragmentSource, opt) {
      alive();
      const { name } = check.options('createProgram', opt, { name: 'forward' });
      const own = { [`${name}.vert`]: String(vertexSource), [`${name}.frag`]: String(fragmentSource) };
      return buildProgram(gl, createTracker(gl), { pass: name, vert: `${name}.vert`, frag: `${name}.frag`, sources: { ...sources, ...own }, defines: pipe.defines });
    },

    /**
     * Your forward program in variants picked per frame: `.program` (or `.programInfo` for twgl)
     * is the leanest build that is right for the last update(): no spot code when no light is a
     * spot, no overflow mask walk when lightCount <= capacity. Other variants compile without
     * waiting where KHR_parallel_shader_compile exists; the general build serves meanwhile.
     * Sources may `#include "clustered"`. dispose() on the returned object deletes its programs.
     * @param {string} vertexSource @param {string} fragmentSource @param {{name?: string}} [opt]
     */
    createForwardProgram(vertexSource, fragmentSource, opt) {
      alive();
      const { name } = check.options('createForwardProgram', opt, { name: 'forward' });
      return createForwardProgram(gl, { name, vs: String(vertexSource), fs: String(fragmentSource), sources, defines: pipe.defines, features: () => features });
    },

    /** What the last frame's scene needs: {spots, overflow} (the forward variant's switches). */
    get features() { return { ...features }; },

    /** True while the WebGL context is lost; update() does nothing then, and everything is rebuilt on restore. */
    get contextLost() { return gl.isContextLost(); },

    /** What was chosen and what it costs. */
    get info() {
      return {
        maskFormat: pipe.format, selfTest: { ...pipe.selfTest }, capacity, maxLights, occupancy, culling,
        gpuTimers: pipe.timers.available, framesSkipped: skipped,
        grid: layout ? { tilesX: layout.tilesX, tilesY: layout.tilesY, slices, tileSize, clusters: layout.clusters } : null,
        memory: layout ? memoryOf(layout, pipe.mask, occupancy) : null,
        limits: { MAX_TEXTURE_SIZE: maxTex, MAX_TRANSFORM_FEEDBACK_INTERLEAVED_COMPONENTS: maxTf },
        liveObjects: res.live(),
      };
    },

    /** The packed CPU copy of the store (12 floats per light), for references and tests. */
    get packedLights() { return store.data; },

    /** Delete every GL object this created. Idempotent. */
    dispose() {
      if (disposed) return;
      disposed = true;
      unwatch();
      res.disposeAll();
    },
  };

  return api;
}
