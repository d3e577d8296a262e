// createClusteredLighting: the public object and its lifetime. It builds the GPU pipeline and
// the light store (and rebuilds them after a context loss, then tells the application through
// onRestored), runs one frame per update() with no readback and no wait (src/frame.js prepares
// it, passes/pipeline.js runs it); the lights' members (src/lightSide.js) and the shader side's
// (src/shaderSide.js: the GLSL chunk, its uniforms, programs) join the object it returns.
// While the context is lost every call that would reach the GPU returns at once, and after
// dispose() every member but dispose() throws a StateError.

import { StateError } from '../gl/errors.js';
import { baseState, restoreState, saveState } from '../gl/state.js';
import { createTracker } from '../gl/tracker.js';
import { emptyFrameUniforms } from '../glsl/frameUniforms.js';
import { computeLayout, maxCapacity, memoryOf } from '../passes/layout.js';
import { createPipeline } from '../passes/pipeline.js';
import { checkBudget } from './budget.js';
import * as check from './check.js';
import { createRestoreListeners, watchContext } from './contextLoss.js';
import { cpuLists } from './cpuCulling.js';
import { debugReadback } from './debugReadback.js';
import { createDepthPrepass } from './depthPrepass.js';
import { createGridController } from './adaptive.js';
import { checkCamera, prepareFrame, sameKey } from './frame.js';
import { createLightSide } from './lightSide.js';
import { createLightSource } from './lightSource.js';
import { createLightStore } from './lightStore.js';
import { MB, parseOptions } from './options.js';
import { createShaderSide } from './shaderSide.js';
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
  /** @type {number} */ const maxTex = gl.getParameter(gl.MAX_TEXTURE_SIZE);
  /** @type {number} */ const maxLayers = gl.getParameter(gl.MAX_ARRAY_TEXTURE_LAYERS);
  /** @type {number} */ const maxDrawBuffers = Math.min(gl.getParameter(gl.MAX_DRAW_BUFFERS), gl.getParameter(gl.MAX_COLOR_ATTACHMENTS));
  const o = parseOptions(options, maxLayers);
  const { maxLights, occupancy, depthCulling, preserveAll } = o;
  const grids = createGridController({ tileSize: o.tileSize, slices: o.slices, capacity: o.capacity, maxCapacity: maxCapacity(maxLayers) });
  let culling = o.culling, lodPixels = o.lodPixels;

  const tracker = createTracker(gl);
  const uniforms = emptyFrameUniforms();
  /** @type {ReturnType<typeof createPipeline>} */ let pipe;
  const store = createLightStore(gl, tracker, maxLights, o.lightOrder);
  const lights = createLightSource(gl, store, maxLights);
  // A texture of ours, bound nowhere, that finds the application's active texture unit when the
  // state is saved (gl/state.js saveState: the ACTIVE_TEXTURE query waits on the GPU process in Firefox).
  /** @type {WebGLTexture | null} */ let probe = null;
  const prepass = createDepthPrepass(gl, tracker, () => probe);
  /** @type {unknown} */ let restoreError = null;
  /** @type {import('../passes/layout.js').Layout | null} */ let layout = null;
  let size = [0, 0], disposed = false, frames = 0, lastCount = 0;
  /** @type {Int32Array | null} */ let lastOrder = null; // the slot -> index order of the last update()'s lights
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
      probe = tracker.texture();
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
    const next = computeLayout({ width: w, height: h, tileSize, slices: grids.slices, maxLights, capacity, mask: pipe.mask, maxTextureSize: maxTex, maxDrawBuffers, maxLayers });
    checkBudget(next, pipe.mask, occupancy, depthCulling !== 'off', o.memoryBudget, w, h, tileSize);
    return next;
  }

  /** Put a new layout in use (every grid-sized target reallocated); GL state given back. @param {import('../passes/layout.js').Layout} next */
  function applyLayout(next) {
    layout = next;
    if (gl.isContextLost()) return;
    const snap = saveState(gl, o.preserveAll, probe);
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
    const before = grids.save();
    pipe.pollStats();
    const s = pipe.stats;
    if (!grids.observe(s && s.layout === pipe.statsLayout ? s : null)) return false;
    try {
      applyLayout(layoutFor(size[0], size[1], grids.tileSize, grids.capacity));
      return true;
    } catch (e) {
      if (!(e instanceof RangeError)) throw e;
      grids.restore(before);
      return false;
    }
  }

  /** Every member but dispose() starts here: a disposed object, or one whose rebuild failed, throws. */
  function alive() {
    if (disposed) throw new StateError('this clustered lighting was disposed; create a new one');
    if (restoreError) throw restoreError;
  }
  /** Calls that reach the GPU return at once while the context is lost (the browser keeps this flag in-process). */
  const lost = () => gl.isContextLost();
  /** The chunk's uniforms and textures exist only once update() has made a frame. @param {string} what */
  function framed(what) {
    if (!grid) throw new StateError(`${what}: call update() first (it makes the lists and uniforms the chunk reads)`);
  }

  build();
  /** @type {Set<object>} */ const managed = new Set(); // createForwardProgram()'s live programs (lost with the context)
  const restoredListeners = createRestoreListeners();
  const unwatch = watchContext(gl, {
    lost() { tracker.forget(); lights.forget(); },
    restored() {
      managed.clear(); // the programs went with the context; onRestored's listeners make new ones
      try { build(); } catch (e) { restoreError = e; return; }
      restoredListeners.call();
    },
  });
  const lightSide = createLightSide(store, lights, { maxLights, culling: () => culling, alive, lost });
  const shaders = createShaderSide(gl, { pipe: () => pipe, lights, uniforms, depthCulling: depthCulling !== 'off', features: () => features, managed, alive, framed });
  const readback = debugReadback(gl, tracker, () => ({ pipe, grid, layout, capacity: grids.capacity, culling, depthCulling: depthCulling !== 'off', frame: frames, lightCount: lastCount, order: lastOrder, cpuRecordWords }), alive);

  const api = {
    /** Mask format in use after the self-test: 'float' or 'rgba8'. */
    get maskFormat() { alive(); return pipe.format; },
    /** Light indices a cluster record holds now; more lights in a cluster take the (exact, slower) mask walk, or every light in createForwardProgram's variant for few lights. */
    get capacity() { alive(); return grids.capacity; },
    /** 'gpu' or 'cpu' (see the culling option). */
    get culling() { alive(); return culling; },
    /**
     * Light level of detail: skip lights whose volume projects narrower than n pixels (0: off).
     * @param {number} n
     */
    setLodPixels(n) { alive(); lodPixels = check.int('lodPixels', n, 0, 4096); },
    /** Light level of detail in pixels (0: off); see setLodPixels(). */
    get lodPixels() { alive(); return lodPixels; },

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
     * Size of the viewport that will be shaded, in pixels (gl_FragCoord units). Cheap to call
     * every frame: only a new size reallocates the grid-sized targets. A size whose structures
     * exceed MAX_TEXTURE_SIZE or memoryBudgetMB throws a RangeError and the old size stays.
     * Ignored while the context is lost (the lost canvas reports a 0 x 0 drawing buffer).
     * @param {number} width @param {number} height
     */
    resize(width, height) {
      alive();
      if (layout && size[0] === width && size[1] === height) return; // unchanged: nothing to do, no GL call
      if (lost()) return;
      check.int('width', width, 1, maxTex);
      check.int('height', height, 1, maxTex);
      const before = grids.save();
      /** @type {import('../passes/layout.js').Layout} */ let next;
      try {
        next = layoutFor(width, height, grids.forViewport(width, height), grids.capacity); // throws before anything changes
      } catch (e) {
        grids.restore(before);
        throw e;
      }
      size = [width, height];
      applyLayout(next);
    },

    /**
     * Build this frame's cluster lists on the GPU. No readback, no wait. When nothing changed
     * since the last frame (camera, grid, lights, mode; CPU-side lights only) no pass runs and
     * no GL call is made: the lists of the last frame stay in use. Does nothing and throws nothing
     * while the context is lost (a camera made from the lost canvas's 0 x 0 size is not checked).
     * @param {Camera} camera
     */
    update(camera) {
      alive();
      const count = lights.count;
      /** @type {ReturnType<typeof prepareFrame>} */ let p;
      /** @type {() => ReturnType<typeof prepareFrame>} */ let prepare;
      try { // checks and CPU preparation: while the context is lost a failure here is ignored
        const cam = checkCamera(camera, depthCulling);
        if (!layout) {
          if (!(gl.drawingBufferWidth > 0 && gl.drawingBufferHeight > 0)) {
            throw new RangeError(`update: no resize() yet and the drawing buffer is ${gl.drawingBufferWidth}x${gl.drawingBufferHeight} ` +
              '(a zero-size canvas): call resize(width, height) with the size you shade, each at least 1');
          }
          api.resize(gl.drawingBufferWidth, gl.drawingBufferHeight);
        }
        prepare = () => prepareFrame({
          camera: cam, size, layout: /** @type {import('../passes/layout.js').Layout} */ (layout), tileSize: grids.tileSize, sliceNear: o.sliceNear,
          lodPixels, origin: store.origin, count, spots: lights.spots, capacity: grids.capacity, cpu: culling === 'cpu', managed: managed.size > 0, uniforms,
        });
        p = prepare();
      } catch (e) {
        if (lost()) return;
        throw e;
      }
      features = p.features;
      grid = p.grid;
      lastCount = count;
      lastOrder = lights.order;
      frames++;
      // GPU-resident lights and a depth texture may have changed without us knowing: they always run.
      if (!stale && !lights.changed && !p.frame.depth && sameKey(lastKey, p.key)) {
        skipped++;
        return;
      }
      if (lost()) return; // nothing reaches the GPU; restore rebuilds everything and runs the next frame
      lastKey = null;
      // A frame that runs the passes first lets the grid follow the statistics of frames before.
      if (adapt()) { p = prepare(); grid = p.grid; features = p.features; }
      const snap = saveState(gl, o.preserveAll, probe);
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
        // A frame made with a depth is never reused: the next frame without one must rebuild plain lists.
        lastKey = p.frame.depth ? null : p.key;
        stale = false;
      } finally {
        restoreState(gl, snap, tracker.released);
      }
    },

    /**
     * GPU milliseconds per pass of a recent frame ({frame, upload, lightBounds, lightRaster,
     * sliceLevels, occupancy, compact, stats, total}: the passes that ran, so depthBounds only
     * with depth culling, occupancy only where the lights fill more than three mask words, stats
     * only in the frames that take statistics), or null: gpuTimers off, no timer extension, or
     * no result yet. Frames that update() ran inside the application's own
     * TIME_ELAPSED query are not timed (info.gpuTimersSkipped counts them).
     * @returns {Readonly<Record<string, number>> | null}
     */
    get gpuTimes() { alive(); return pipe.timers.latest; },

    /**
     * Call `listener()` each time the WebGL context comes back after a loss, once the module has
     * rebuilt every GL object of its own: rebuild yours there (programs, buffers, textures, GPU
     * lights; the lost ones are gone for good), then draw as before. If the module's own rebuild
     * fails, listeners are not called and every later call throws that error.
     * @param {() => void} listener @returns {() => void} removes the listener
     */
    onRestored(listener) { alive(); return restoredListeners.add(listener); },

    /** This frame's cluster records: counts, index lists (up to capacity), the entries' masks of the tile's parts, and statistics. Async, never stalls. */
    readClusters: readback.readClusters,
    /** This frame's light bounds (view-space sphere, tile rectangle, slice range per light). Async. */
    readBounds: readback.readBounds,
    /** Depth-aware culling: per-tile depth ranges and the slicing the GPU chose. Async. */
    readDepthBounds: readback.readDepthBounds,

    /**
     * Run a depth pre-pass into the module's own depth texture (the shaded viewport's size):
     * clears it, turns on depth testing with colour writes off, calls draw(gl) for you to draw
     * your opaque geometry (a depth-only program is cheapest), restores your state as update() does
     * (preserveState; with 'bindings' it reads back no depth state either, each value a round trip to
     * the GPU process, and leaves depthMask true, depthFunc LESS and clearDepth 1, or GREATER and 0
     * when reversed: the values it drew with), and returns
     * what update() takes as camera.depth. reversed: clear to 0 and keep the nearer GREATER depth.
     * skipHidden: the forward chunk gives a fragment behind this depth at its pixel no light (it is
     * never seen; walking its list was the overdraw's cost). Default: true unless the canvas is
     * antialiased; set false when you shade into a multisampled framebuffer (an edge sample behind
     * the depth of its pixel centre can be visible there).
     * While the context is lost it draws nothing and returns null (update() then does nothing either).
     * @param {(gl: WebGL2RenderingContext) => void} draw @param {{reversed?: boolean, skipHidden?: boolean}} [opt]
     * @returns {import('../passes/depthBounds.js').DepthInput | null}
     */
    depthPrepass(draw, opt) {
      alive();
      if (lost()) return null;
      if (!layout) throw new StateError('depthPrepass: call resize(width, height) first');
      const o = check.options('depthPrepass', opt, { reversed: false, skipHidden: !gl.getContextAttributes()?.antialias });
      check.bool('depthPrepass reversed', o.reversed);
      check.bool('depthPrepass skipHidden', o.skipHidden);
      return { ...prepass.run(size[0], size[1], draw, o.reversed, preserveAll), skipHidden: o.skipHidden };
    },

    /** True while the WebGL context is lost: calls that reach the GPU do nothing then; see onRestored(). */
    get contextLost() { alive(); return lost(); },

    /** What was chosen and what it costs: bytes of every GPU structure, device limits, live GL objects. */
    get info() {
      alive();
      return {
        maskFormat: pipe.format, selfTest: { ...pipe.selfTest }, capacity: grids.capacity, maxLights, occupancy, culling,
        gpuTimers: pipe.timers.available, gpuTimersSkipped: pipe.timers.skipped, framesSkipped: skipped,
        grid: layout ? { tilesX: layout.tilesX, tilesY: layout.tilesY, slices: layout.slices, tileSize: grids.tileSize, clusters: layout.clusters, adaptive: grids.adaptive } : null,
        stats: pipe.stats,
        memory: layout ? memoryOf(layout, pipe.mask, occupancy, depthCulling !== 'off') : null,
        memoryBudgetMB: o.memoryBudget / MB,
        limits: {
          MAX_TEXTURE_SIZE: maxTex, MAX_ARRAY_TEXTURE_LAYERS: maxLayers, MAX_DRAW_BUFFERS: maxDrawBuffers,
          maxLightsPerCluster: maxCapacity(maxLayers),
        },
        liveObjects: tracker.live(),
      };
    },

    /** Delete every GL object this created. Idempotent; afterwards every other member throws StateError. */
    dispose() {
      if (disposed) return;
      disposed = true;
      unwatch();
      restoredListeners.clear();
      tracker.disposeAll();
    },
  };

  // The lights' and the shader side's members join the object as they are (getters stay getters).
  const all = Object.defineProperties(api, { ...Object.getOwnPropertyDescriptors(lightSide), ...Object.getOwnPropertyDescriptors(shaders) });
  return /** @type {typeof api & import('./lightSide.js').LightSide & import('./shaderSide.js').ShaderSide} */ (all);
}
