// createClusteredLighting: the public object and its lifetime. It builds the GPU pipeline and
// the light store (and rebuilds them after a context loss), runs one frame per update() with no
// readback and no wait (src/frame.js prepares it, passes/pipeline.js runs it), and hands the
// forward shader its GLSL chunk and uniforms.

import * as twgl from 'twgl.js';
import { StateError } from '../gl/errors.js';
import { buildProgram } from '../gl/program.js';
import { baseState, restoreState, saveState } from '../gl/state.js';
import { createTracker } from '../gl/tracker.js';
import { emptyFrameUniforms } from '../glsl/frameUniforms.js';
import { sources } from '../glsl/manifest.js';
import { computeLayout, maxCapacity, memoryOf } from '../passes/layout.js';
import { createPipeline } from '../passes/pipeline.js';
import * as check from './check.js';
import { bindChunkUniforms, chunkSource, chunkTextures, chunkTextureValues } from './chunk.js';
import { watchContext } from './contextLoss.js';
import { cpuLists } from './cpuCulling.js';
import { debugReadback } from './debugReadback.js';
import { createDepthPrepass } from './depthPrepass.js';
import { createForwardProgram } from './forwardProgram.js';
import { createGridController } from './adaptive.js';
import { checkCamera, prepareFrame, sameKey } from './frame.js';
import { createLightSource } from './lightSource.js';
import { createLightStore } from './lightStore.js';
import { parseOptions } from './options.js';
import { viewLights } from './reference/culler.js';

/** @typedef {import('./frame.js').Camera} Camera */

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
  const maxTex = gl.getParameter(gl.MAX_TEXTURE_SIZE);
  const maxLayers = gl.getParameter(gl.MAX_ARRAY_TEXTURE_LAYERS);
  const maxDrawBuffers = Math.min(gl.getParameter(gl.MAX_DRAW_BUFFERS), gl.getParameter(gl.MAX_COLOR_ATTACHMENTS));
  const o = parseOptions(options, maxLayers);
  const { maxLights, slices, occupancy, depthCulling } = o;
  const grids = createGridController({ tileSize: o.tileSize, capacity: o.capacity, maxCapacity: maxCapacity(maxLayers) });
  let culling = o.culling, lodPixels = o.lodPixels;

  const tracker = createTracker(gl);
  const uniforms = emptyFrameUniforms();
  const programCache = new WeakMap();
  /** @type {ReturnType<typeof createPipeline>} */ let pipe;
  const store = createLightStore(gl, tracker, maxLights);
  const lights = createLightSource(gl, store, maxLights);
  const prepass = createDepthPrepass(gl, tracker);
  const textureNames = chunkTextures(depthCulling !== 'off');
  /** @type {unknown} */ let restoreError = null;
  /** @type {import('../passes/layout.js').Layout | null} */ let layout = null;
  let size = [0, 0], disposed = false, frames = 0, lastCount = 0;
  /** @type {import('./reference/grid.js').Grid | null} */ let grid = null;
  /** @type {Uint32Array | null} */ let cpuRecordWords = null; // the last frame's records in 'cpu' mode
  // "Nothing changed, nothing done": the key of the last frame that ran the passes, and whether
  // anything outside it (resize, restore, mode, GPU lights) invalidated its results.
  /** @type {number[] | null} */ let lastKey = null;
  let stale = true, skipped = 0;
  /** What the scene of the last update() needs from the forward shader (its variant). */
  let features = { spots: true, overflow: true };

  /** Choose the mask format (self-test) and build every GL object. */
  function build() {
    const snap = saveState(gl, true); // creation: exact restore, a one-time cost
    try {
      baseState(gl);
      pipe = createPipeline(gl, tracker, { wanted: o.maskFormat, occupancy, maxLights, checkErrors: o.checkErrors, gpuTimers: o.gpuTimers, depthCulling, stats: grids.adaptive });
      store.allocate(); // (re)uploads every light from the CPU copy at the next update()
      if (layout) pipe.resize(layout);
      stale = true;
    } catch (e) {
      tracker.disposeAll();
      throw e;
    } finally {
      restoreState(gl, snap, tracker.released);
    }
  }

  /** @param {number} w @param {number} h @param {number} tileSize @param {number} capacity */
  function layoutFor(w, h, tileSize, capacity) {
    return computeLayout({ width: w, height: h, tileSize, slices, maxLights, capacity, mask: pipe.mask, maxTextureSize: maxTex, maxDrawBuffers, maxLayers,
      occupancy, depthCulling: depthCulling !== 'off', memoryBudget: o.memoryBudget });
  }

  /** Put a new layout in use (every grid-sized target reallocated); GL state given back. @param {import('../passes/layout.js').Layout} next */
  function applyLayout(next) {
    layout = next;
    if (gl.isContextLost()) return;
    const snap = saveState(gl, o.preserveAll);
    try {
      stale = true;
      pipe.resize(next);
    } finally {
      restoreState(gl, snap, tracker.released);
    }
  }

  /**
   * The grid controller's decision from statistics frames old (src/adaptive.js). A grid it
   * cannot lay out (over a device limit or the memory budget) is kept out of use: the current one stays.
   */
  function adapt() {
    if (!grids.adaptive || !layout) return false;
    const before = [grids.tileSize, grids.capacity];
    pipe.pollStats();
    const s = pipe.stats;
    if (!grids.observe(s && s.layout === pipe.statsLayout ? s : null)) return false;
    try {
      applyLayout(layoutFor(size[0], size[1], grids.tileSize, grids.capacity));
      return true;
    } catch (e) {
      if (!(e instanceof RangeError)) throw e;
      grids.restore(before[0], before[1]);
      return false;
    }
  }

  function alive() {
    if (disposed) throw new StateError('this clustered lighting was disposed; create a new one');
    if (restoreError) throw restoreError;
  }

  build();
  const unwatch = watchContext(gl, {
    lost() { tracker.forget(); lights.forget(); },
    restored() {
      try { build(); } catch (e) { restoreError = e; }
    },
  });

  const api = {
    /** Mask format in use after the self-test: 'float' or 'rgba8'. */
    get maskFormat() { return pipe.format; },
    /** Light indices a cluster record holds now; more lights in a cluster take the (exact, slower) mask walk. */
    get capacity() { return grids.capacity; },
    /** Store capacity. */
    get maxLights() { return maxLights; },
    /** 'gpu' or 'cpu' (see the culling option). */
    get culling() { return culling; },
    /** Lights currently shaded (indices 0 .. lightCount-1). */
    get lightCount() { return lights.count; },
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
     * @param {import('./lights.js').LightSpec[]} list @param {number} [start]
     */
    setLights(list, start = 0) {
      alive();
      store.set(start, list);
      if (start === 0) store.setCount(list.length);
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
      if (m === 'cpu' && lights.gpu) throw new StateError('culling="cpu" needs the lights on the CPU; call useGpuLights(null) first');
      if (m !== culling) stale = true;
      culling = m;
    },

    /**
     * Lights that live on the GPU: a texture in the store layout (README "GPU lights"), or a
     * buffer of LIGHT_FLOATS floats per light copied GPU-side into the store each update. null:
     * back to the CPU store. No per-light CPU work happens in either case. A buffer must hold
     * count lights (checked); a texture gets NEAREST min/mag filters set (texelFetch reads zeros
     * from an incomplete texture). After a context loss, hand them over again.
     * @param {{texture?: WebGLTexture, buffer?: WebGLBuffer, count: number} | null} src
     */
    useGpuLights(src) {
      alive();
      if (src !== null && culling === 'cpu') throw new StateError('useGpuLights: culling is "cpu", which needs the lights on the CPU; setCulling("gpu") first');
      lights.use(src);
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
      const tileSize = grids.forViewport(width, height);
      const next = layoutFor(width, height, tileSize, grids.capacity); // throws before anything changes
      size = [width, height];
      applyLayout(next);
    },

    /**
     * Build this frame's cluster lists on the GPU. No readback, no wait. When nothing changed
     * since the last frame (camera, grid, lights, mode; CPU-side lights only) no pass runs and
     * no GL call is made: the lists of the last frame stay in use.
     * @param {Camera} camera
     */
    update(camera) {
      alive();
      const cam = checkCamera(camera, depthCulling);
      if (!layout) {
        if (!(gl.drawingBufferWidth > 0 && gl.drawingBufferHeight > 0)) {
          throw new RangeError(`update: no resize() yet and the drawing buffer is ${gl.drawingBufferWidth}x${gl.drawingBufferHeight} ` +
            '(a zero-size canvas): call resize(width, height) with the size you shade, each at least 1');
        }
        api.resize(gl.drawingBufferWidth, gl.drawingBufferHeight);
      }
      const count = lights.count;
      const prepare = () => prepareFrame({
        camera: cam, size, layout: /** @type {import('../passes/layout.js').Layout} */ (layout), tileSize: grids.tileSize, slices, sliceNear: o.sliceNear,
        lodPixels, origin: store.origin, count, spots: lights.spots, capacity: grids.capacity, cpu: culling === 'cpu', uniforms,
      });
      let p = prepare();
      features = p.features;
      grid = p.grid;
      lastCount = count;
      frames++;
      // GPU-resident lights and a depth texture may have changed without us knowing: they always run.
      if (!stale && !lights.changed && !cam.depth && sameKey(lastKey, p.key)) {
        skipped++;
        return;
      }
      lastKey = null;
      if (gl.isContextLost()) return;
      // A frame that runs the passes first lets the grid follow the statistics of frames before.
      if (adapt()) { p = prepare(); grid = p.grid; features = p.features; }
      const snap = saveState(gl, o.preserveAll);
      try {
        baseState(gl);
        gl.activeTexture(gl.TEXTURE0);
        if (culling === 'cpu') {
          store.upload(); // the forward pass still reads the light store
          const made = cpuLists(p.grid, /** @type {any} */ (layout), viewLights(p.view, store.data, count), grids.capacity, pipe.mask);
          pipe.runCpu(p.frame, made);
          cpuRecordWords = made.records;
        } else {
          cpuRecordWords = null;
          pipe.run(p.frame, lights);
        }
        lastKey = p.key;
        stale = false;
      } finally {
        restoreState(gl, snap, tracker.released);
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
      return { ...uniforms, ...chunkTextureValues(textureNames, pipe, lights.texture()) };
    },

    /**
     * With twgl.js: set the chunk's uniforms and textures on a twgl ProgramInfo (program in use).
     * @param {twgl.ProgramInfo} programInfo
     */
    setUniforms(programInfo) { alive(); twgl.setUniforms(programInfo, api.uniforms); },

    /**
     * Without twgl: bind the chunk's textures (textureUniforms, in that order) to units
     * firstUnit.. and set its uniforms on the program in use. Returns the next free unit.
     * @param {WebGLProgram} program @param {number} [firstUnit]
     */
    bindUniforms(program, firstUnit = 0) {
      alive();
      return bindChunkUniforms(gl, program, api.uniforms, programCache, firstUnit, textureNames);
    },

    /** GLSL ES 3.00 forward chunk for this configuration (paste after #version and precision). */
    get glsl() { return chunkSource(sources, pipe.defines); },

    /** Names of the chunk's sampler uniforms (for applications that assign units themselves). */
    textureUniforms: textureNames,

    ...debugReadback(gl, tracker, () => ({ pipe, grid, layout, capacity: grids.capacity, culling, depthCulling: depthCulling !== 'off', frame: frames, lightCount: lastCount, cpuRecordWords }), alive),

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
        maskFormat: pipe.format, selfTest: { ...pipe.selfTest }, capacity: grids.capacity, maxLights, occupancy, culling,
        gpuTimers: pipe.timers.available, framesSkipped: skipped,
        grid: layout ? { tilesX: layout.tilesX, tilesY: layout.tilesY, slices, tileSize: grids.tileSize, clusters: layout.clusters, adaptive: grids.adaptive } : null,
        stats: pipe.stats,
        memory: layout ? memoryOf(layout, pipe.mask, occupancy, depthCulling !== 'off') : null,
        limits: { MAX_TEXTURE_SIZE: maxTex, MAX_ARRAY_TEXTURE_LAYERS: maxLayers, MAX_DRAW_BUFFERS: maxDrawBuffers },
        liveObjects: tracker.live(),
      };
    },

    /** The packed CPU copy of the store (LIGHT_FLOATS floats per light), for references and tests. */
    get packedLights() { return store.data; },

    /** Delete every GL object this created. Idempotent. */
    dispose() {
      if (disposed) return;
      disposed = true;
      unwatch();
      tracker.disposeAll();
    },
  };

  return api;
}
