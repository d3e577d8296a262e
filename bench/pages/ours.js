// Methods of this library: gpu-clustered (ours), cpu-clustered (the JS reference culler builds
// and uploads the lists every frame) and brute-force (every light per fragment), all with the
// same shading (scenes/renderer.js); and the physically based reference image of a group.

import { createClusteredLighting } from 'webgl-clustered-lights';
import { createSceneRenderer } from '../../scenes/renderer.js';
import { createGpuTimer, median } from './gpuTimer.js';
import { imageError } from './imageError.js';
import { makeCanvas, readOnePixel, rendererInfo } from './loop.js';
import { createProbes } from './probes.js';
import { cameraMatrices, sceneDef, spatialOrder } from './scene.js';

/**
 * @typedef {object} OursCase
 * @property {string} scene 'plaza', 'street', 'indoor' or 'boxes-N' (bench/pages/scene.js)
 * @property {'gpu-clustered' | 'cpu-clustered' | 'brute-force'} method
 * @property {number} lights @property {number} width @property {number} height @property {number | null} eps
 * @property {number} tileSize @property {number} slices @property {number | null} [sliceNear] @property {number} capacity
 * @property {'auto' | 'rgba8' | 'float'} maskFormat
 * @property {{name: string, depthCulling?: 'behind' | 'range', occupancy?: boolean, lodPixels?: number, general?: boolean, still?: boolean, prepass?: boolean} | null} [variant]
 *   a "skip what is not needed" item (plan.mjs VARIANTS): library options, the general chunk instead of createForwardProgram, a still camera, no depth
 * @property {number} batch lights per draw in the measurement passes
 * @property {boolean} [checkBuckets] also count reaching lights by a loop over all lights and compare
 * @property {Record<string, any>} [options] library options that override the grid's (bench/profile.mjs experiments)
 * @property {boolean} [earlyDepth] also draw the depth into the canvas and shade with LEQUAL, no depth writes (bench/profile.mjs)
 * @property {'scene' | 'spatial'} [order] the lights' indices: the scene's, or re-indexed in spatial order (scene.js spatialOrder; bench/profile.mjs)
 * @property {boolean | 'only'} [prepass] run the module's depth pre-pass and give update() its depth (default: when the variant or options ask for depth culling)
 * @property {boolean | 'min'} [profile] time every pass and the forward draw between full syncs (any browser; perturbing);
 *   'min': report each pass's fastest frame instead of the median
 */

/** A context, the scene, and a clustered lighting configured by the case. @param {OursCase} cfg */
function build(cfg) {
  const canvas = makeCanvas(cfg.width, cfg.height);
  const gl = /** @type {WebGL2RenderingContext} */ (canvas.getContext('webgl2', { antialias: false, depth: true, stencil: false, alpha: false, preserveDrawingBuffer: false }));
  if (!gl) throw new Error('no WebGL2 context');
  const def = sceneDef(cfg.scene, cfg.lights, cfg.eps);
  const v = cfg.variant || { name: '' };
  const cl = createClusteredLighting(gl, {
    maxLights: Math.max(1, cfg.lights), tileSize: cfg.tileSize, slices: cfg.slices, sliceNear: cfg.sliceNear ?? null, maxLightsPerCluster: cfg.capacity,
    maskFormat: cfg.maskFormat, culling: cfg.method === 'cpu-clustered' ? 'cpu' : 'gpu', gpuTimers: cfg.profile ? 'finish' : true,
    // what the case does not set stays the library's default (undefined options take the defaults)
    depthCulling: v.depthCulling, occupancy: v.occupancy, lodPixels: v.lodPixels, ...(cfg.options || {}),
  });
  cl.setLights(cfg.order === 'spatial' ? spatialOrder(def.lights) : def.lights);
  cl.resize(cfg.width, cfg.height);
  const cam = cameraMatrices(def.camera, cfg.width / cfg.height);
  // The timed frames alternate with a camera 1 mm higher (a sub-pixel move): the library skips
  // every pass when nothing changed, so a still camera would time the forward pass alone.
  const moved = cameraMatrices({ ...def.camera, eye: [def.camera.eye[0], def.camera.eye[1] + JITTER, def.camera.eye[2]] }, cfg.width / cfg.height);
  return { gl, def, cl, cam, moved, mesh: def.mesh(), camera: { view: cam.view, projection: cam.projection } };
}

/** Metres the camera moves up on every other timed frame (engineCase.js moves the engines' too). */
export const JITTER = 1e-3;

const lose = (/** @type {WebGL2RenderingContext} */ gl) => gl.getExtension('WEBGL_lose_context')?.loseContext();

/** The physical reference (inverse square, infinite range, every light), RGBA32F. @param {OursCase} cfg */
export async function renderReference(cfg) {
  const { gl, def, cl, cam, mesh, camera } = build(cfg);
  try {
    cl.update(camera); // uploads the light store the reference reads
    const probes = createProbes(gl, cl, mesh, cfg.width, cfg.height);
    const t = performance.now();
    const image = probes.reference({ viewProj: cam.viewProj, eye: cam.eye, material: def.material, batch: cfg.batch });
    const ms = performance.now() - t;
    probes.dispose(); cl.dispose();
    return { image, ms, info: rendererInfo(gl) };
  } finally { lose(gl); }
}

/** One of our methods, set up and past its first frame. @param {OursCase} cfg */
export async function createOurs(cfg) {
  const t0 = performance.now();
  const { gl, def, cl, cam, moved, mesh, camera } = build(cfg);
  const v = cfg.variant || { name: '' };
  const brute = cfg.method === 'brute-force';
  // The timed program holds the timed path alone, as an application's would (scenes/renderer.js),
  // built as the README's first example builds it: createForwardProgram, its leanest variant for
  // each frame (the 'general chunk' item: cl.glsl in a program of one's own; brute force: that too,
  // as every run before measured it).
  const renderer = createSceneRenderer(gl, cl, mesh, { variants: !brute && !v.general, shade: brute ? 'all' : 'clustered' });
  const forward = createGpuTimer(gl, !!cfg.profile);
  const depthOn = v.prepass ?? cfg.prepass ?? (cfg.options?.depthCulling ?? v.depthCulling ?? 'off') !== 'off';
  // Depth-aware culling: the module's depth pre-pass (a depth-only draw of the scene) every frame,
  // timed with the frame, then update() with that depth.
  // (prepass 'only': the pre-pass runs, update() gets no depth: what the pre-pass alone costs)
  const update = (/** @type {{view: any, projection: any}} */ c, /** @type {ArrayLike<number>} */ viewProj) => {
    const depth = depthOn ? cl.depthPrepass(renderer.drawDepth(viewProj)) : null;
    cl.update(depth && cfg.prepass !== 'only' ? { ...c, depth } : c);
  };
  /** @type {Record<string, number[]>} */ const passes = {};
  let lastPassFrame = -1;
  const frame = { viewProj: cam.viewProj, eye: cam.eye, ...def.material }; // (the program holds one path: no mode)
  const frames = [{ camera, frame }, { camera: { view: moved.view, projection: moved.projection }, frame: { ...frame, viewProj: moved.viewProj, eye: moved.eye } }];
  let k = 0;
  const draw = (/** @type {any} */ f) => {
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.viewport(0, 0, cfg.width, cfg.height);
    gl.clearColor(0, 0, 0, 1);
    gl.enable(gl.DEPTH_TEST);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    // earlyDepth: the application draws the depth into its own framebuffer too and shades on top
    // of it (LEQUAL, no depth writes), so a renderer with an early depth test skips what is hidden.
    if (cfg.earlyDepth) { renderer.drawDepth(f.viewProj)(gl); gl.depthFunc(gl.LEQUAL); gl.depthMask(false); }
    forward.time(() => renderer.draw(f));
    if (cfg.earlyDepth) { gl.depthFunc(gl.LESS); gl.depthMask(true); }
  };

  // Brute force builds no lists: one update() uploads the lights, then frames are draws only.
  if (brute) cl.update(camera);
  const submit = () => {
    const f = frames[v.still ? 0 : k++ & 1];
    if (!brute) update(f.camera, f.frame.viewProj);
    draw(f.frame);
  };
  const finish = () => { readOnePixel(gl); };
  const afterFrame = () => {
    forward.poll();
    const g = cl.gpuTimes;
    if (g && g.frame !== lastPassFrame) {
      lastPassFrame = g.frame;
      for (const [k, v] of Object.entries(g)) if (k !== 'frame' && k !== 'total') (passes[k] ||= []).push(v);
    }
  };
  const setupMs = performance.now() - t0;
  const f0 = performance.now();
  submit(); finish();
  const firstFrameMs = performance.now() - f0;
  return {
    name: cfg.method, submit, finish, afterFrame, context: gl,
    facts: { info: rendererInfo(gl), maskFormat: cl.maskFormat, grid: cl.info.grid, memory: cl.info.memory, capacity: cl.capacity, setupMs, firstFrameMs, shaderVariant: renderer.variant },
    /**
     * After the timed frames: GPU times, list statistics, culling counts, image error.
     * @param {Float32Array | null} ref the group's reference @param {{image: boolean, counting: boolean}} want
     */
    async measure(ref, want) {
      await new Promise((r) => setTimeout(r, 50));
      afterFrame();
      // The grid and capacity the timed frames ran with (an automatic grid may have changed since the first frame).
      /** @type {any} */ const res = { gpuMsByPass: null, gpuTimerSamples: forward.samples.length, grid: cl.info.grid, capacity: cl.capacity, memory: cl.info.memory };
      // The profiling mode may ask for the fastest frame: on a shared machine, the least disturbed.
      const stat = cfg.profile === 'min' ? (/** @type {number[]} */ a) => (a.length ? Math.min(...a) : null) : median;
      if (forward.available) {
        res.gpuMsByPass = { forward: stat(forward.samples) };
        if (!brute) for (const [k, v] of Object.entries(passes)) res.gpuMsByPass[k] = stat(v);
        // The frames each pass ran in (the statistics run every 8th frame only: passes/stats.js)
        if (!brute) res.gpuPassFrames = { forward: forward.samples.length, ...Object.fromEntries(Object.entries(passes).map(([k, v]) => [k, v.length])) };
      }
      update(camera, cam.viewProj); // the measurements are of the unmoved camera, as the reference is
      res.clusterStats = brute ? null : (await cl.readClusters()).stats;
      const probes = createProbes(gl, cl, mesh, cfg.width, cfg.height);
      if (want.counting) {
        const t = performance.now();
        res.culling = probes.counts({ viewProj: cam.viewProj, eye: cam.eye, material: def.material, batch: cfg.batch }, cfg.checkBuckets);
        res.countingMs = performance.now() - t;
        res.buckets = probes.buckets;
        if (brute) {
          // Brute force evaluates every light at every fragment and so misses none; the counting
          // pass (which walked the lists of the one update()) only supplies the reaching lights.
          const c = res.culling, n = cfg.lights;
          res.culling = { ...c, evaluatedPerFragment: { mean: n, p99: n, max: n }, falsePositiveRatio: c.reachingPerFragment.mean ? n / c.reachingPerFragment.mean : null, falseNegatives: 0 };
        }
      }
      const own = want.image ? methodImage(gl, renderer, frame, cfg.width, cfg.height) : null;
      if (own && ref) res.error = imageError(own, ref);
      if (own && v.lodPixels) {
        // What LOD alone changes: this image against the same frame with LOD off (the error
        // against the physical reference is dominated by the cut-off and hides it).
        cl.setLodPixels(0);
        update(camera, cam.viewProj);
        res.lodChange = imageError(own, methodImage(gl, renderer, frame, cfg.width, cfg.height));
        res.lodSkipped = res.culling?.falseNegatives ?? null;
        cl.setLodPixels(v.lodPixels);
      }
      probes.dispose();
      res.glError = gl.getError();
      return res;
    },
    dispose() { forward.dispose(); renderer.dispose(); cl.dispose(); lose(gl); },
  };
}

/**
 * The method's own image in float (same draw as the timed frames, into an RGBA32F target).
 * @param {WebGL2RenderingContext} gl @param {ReturnType<typeof createSceneRenderer>} renderer @param {any} frame
 * @param {number} w @param {number} h
 */
function methodImage(gl, renderer, frame, w, h) {
  const tex = gl.createTexture(), rb = gl.createRenderbuffer(), fb = gl.createFramebuffer();
  gl.bindTexture(gl.TEXTURE_2D, tex);
  gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, w, h);
  gl.bindRenderbuffer(gl.RENDERBUFFER, rb);
  gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, w, h);
  gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0);
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, rb);
  gl.viewport(0, 0, w, h);
  gl.clearColor(0, 0, 0, 0);
  gl.enable(gl.DEPTH_TEST);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  renderer.draw(frame);
  const px = new Float32Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.FLOAT, px);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.deleteFramebuffer(fb); gl.deleteTexture(tex); gl.deleteRenderbuffer(rb);
  return px;
}
