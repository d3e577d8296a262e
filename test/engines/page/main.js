// The engine page: the same code in Chromium, Firefox and WebKit. It imports the library by its
// package name, which the page build (../build.mjs) resolves to the published dist/, renders a
// scene clustered and brute force, reads the GPU lists back and culls them again on the CPU.
// It returns measurements only; the checks and goldens live in Node (../checks.js), so no
// engine can pass by a different rule.

import { createClusteredLighting } from 'webgl-clustered-lights';
import { compareLists, makeGrid, referenceCull, viewLights } from 'webgl-clustered-lights/reference';
import { createSceneRenderer } from '../../../scenes/renderer.js';
import { camera } from '../../helpers/gpu.js';
import { SCENES } from '../scenes.js';
import { nonFiniteMask } from './finite.js';
import { threeScene } from './three.js';

/** @param {Uint8Array} u8 */
function base64(u8) {
  let s = '';
  for (let i = 0; i < u8.length; i += 0x8000) s += String.fromCharCode.apply(null, /** @type {any} */ (u8.subarray(i, i + 0x8000)));
  return btoa(s);
}

/**
 * A context whose getExtension calls are recorded, so "extensions used" is measured, not assumed.
 * @param {number} w @param {number} h
 */
function context(w, h) {
  const canvas = document.createElement('canvas');
  canvas.width = w; canvas.height = h;
  const gl = canvas.getContext('webgl2', { antialias: false, depth: true, alpha: false, preserveDrawingBuffer: true });
  if (!gl) throw new Error('no WebGL2 context');
  /** @type {Record<string, boolean>} */ const requested = {};
  const own = gl.getExtension.bind(gl);
  gl.getExtension = /** @type {any} */ ((/** @type {string} */ name) => { const e = own(name); requested[name] = !!e; return e; });
  return { gl, requested, own, lose: () => own('WEBGL_lose_context')?.loseContext() };
}

/**
 * Draw every layer in order with one shading mode into `fb` (default: the canvas); returns the
 * read-back rows, bottom row first (RGBA8 unless `px`/`type` say otherwise).
 */
function render(gl, renderers, layers, frame, fb = null, px = new Uint8Array(gl.drawingBufferWidth * gl.drawingBufferHeight * 4), type = gl.UNSIGNED_BYTE) {
  gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
  gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
  gl.clearColor(0, 0, 0, 1);
  gl.enable(gl.DEPTH_TEST);
  gl.depthMask(true);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  layers.forEach((layer, i) => {
    const alpha = layer.alpha ?? 1;
    if (alpha < 1) {
      gl.enable(gl.BLEND);
      // destination alpha stays 1, so the read-back image is what a page would show
      gl.blendFuncSeparate(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA, gl.ZERO, gl.ONE);
      gl.depthMask(false);
    }
    renderers[i].draw({ ...frame, alpha, albedo: layer.albedo, roughness: layer.roughness, metallic: layer.metallic });
    gl.disable(gl.BLEND);
    gl.depthMask(true);
  });
  gl.disable(gl.DEPTH_TEST);
  gl.readPixels(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight, gl.RGBA, type, px);
  return px;
}

/**
 * The clustered image once more, into an RGBA32F target: which pixels are NaN or infinite?
 * RGBA8 output turns NaN into an engine-specific value (0 on Mesa llvmpipe), so only a float
 * target shows it. Returns a mask (1 byte per pixel, top row first) and the count, or null when
 * float targets are not renderable. Uses the page's own getExtension: not a library extension.
 */
function nonFinite(gl, own, renderers, layers, frame) {
  if (!own('EXT_color_buffer_float') || !own('EXT_float_blend')) return null;
  const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
  const fb = gl.createFramebuffer(), color = gl.createTexture(), depth = gl.createRenderbuffer();
  gl.bindTexture(gl.TEXTURE_2D, color);
  gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, w, h);
  gl.bindTexture(gl.TEXTURE_2D, null);
  gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
  gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, w, h);
  gl.bindRenderbuffer(gl.RENDERBUFFER, null);
  gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, color, 0);
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
  const px = new Float32Array(w * h * 4);
  render(gl, renderers, layers, frame, fb, px, gl.FLOAT);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.deleteFramebuffer(fb); gl.deleteTexture(color); gl.deleteRenderbuffer(depth);
  const { count, mask } = nonFiniteMask(px, w, h);
  return { count, mask: base64(mask) };
}

/** Facts of this engine: renderer strings, limits, and which mask format 'auto' picks and why. */
function info() {
  const { gl, requested, own, lose } = context(16, 16);
  const dbg = own('WEBGL_debug_renderer_info');
  const facts = {
    userAgent: navigator.userAgent,
    VERSION: gl.getParameter(gl.VERSION), SHADING_LANGUAGE_VERSION: gl.getParameter(gl.SHADING_LANGUAGE_VERSION),
    VENDOR: gl.getParameter(gl.VENDOR), RENDERER: gl.getParameter(gl.RENDERER),
    UNMASKED_VENDOR_WEBGL: dbg ? gl.getParameter(dbg.UNMASKED_VENDOR_WEBGL) : null,
    UNMASKED_RENDERER_WEBGL: dbg ? gl.getParameter(dbg.UNMASKED_RENDERER_WEBGL) : null,
    supportedExtensions: gl.getSupportedExtensions(),
  };
  const auto = createClusteredLighting(gl, { checkErrors: true });
  const autoFacts = { maskFormat: auto.maskFormat, selfTest: auto.info.selfTest, limits: auto.info.limits, extensionsRequested: { ...requested } };
  auto.dispose();
  // 'auto' stops at the first format that passes; test RGBA8 on its own so both results are known.
  const rgba8 = createClusteredLighting(gl, { maskFormat: 'rgba8', checkErrors: true });
  const rgba8SelfTest = rgba8.info.selfTest.rgba8;
  rgba8.dispose();
  const glError = gl.getError();
  lose();
  return { ...facts, auto: autoFacts, rgba8SelfTest, glError };
}

/** @param {string} name */
async function scene(name) {
  const def = SCENES.find((s) => s.name === name);
  if (!def) throw new Error(`unknown scene ${name}`);
  if (def.three) return threeScene(/** @type {any} */ (def), base64);
  const s = /** @type {() => import('../scenes.js').SceneSpec} */ (def.build)();
  const { gl, requested, own, lose } = context(s.width, s.height);
  try {
    const cl = createClusteredLighting(gl, { ...s.options, checkErrors: true });
    cl.setLights(s.lights);
    cl.resize(s.width, s.height);
    const cam = camera({ ...s.camera, aspect: s.width / s.height });
    const renderers = s.layers.map((l) => createSceneRenderer(gl, cl, l.mesh()));
    // The README's fast path where the scene asks for it: the opaque layers' depth, then update().
    const depth = s.depthPrepass
      ? cl.depthPrepass((g) => s.layers.forEach((l, i) => { if ((l.alpha ?? 1) >= 1) renderers[i].drawDepth(cam.viewProj)(g); }))
      : null;
    cl.update({ view: cam.view, projection: cam.projection, ...(depth ? { depth } : {}) });
    const frame = { viewProj: cam.viewProj, eye: cam.eye, exposure: s.exposure ?? 1 };
    const clustered = render(gl, renderers, s.layers, { ...frame, mode: 0 });
    const brute = render(gl, renderers, s.layers, { ...frame, mode: 1 });
    const notFinite = nonFinite(gl, own, renderers, s.layers, { ...frame, mode: 0 });
    const got = await cl.readClusters();
    const g = makeGrid({ width: s.width, height: s.height, tileSize: cl.info.grid?.tileSize ?? 32, slices: cl.info.grid?.slices ?? 24,
      near: s.camera.near ?? 0.1, far: s.camera.far ?? 200, sliceNear: s.options.sliceNear ?? null, projection: cam.projection });
    // With a depth, the reference culls with the same per-tile depths the GPU reduced.
    const tiles = depth ? (await cl.readDepthBounds()).tiles : undefined;
    const ref = referenceCull(g, viewLights(cam.view, cl.packedLights, s.lights.length), tiles);
    const lists = compareLists(ref, { ...got, capacity: cl.capacity });
    const out = {
      name, width: s.width, height: s.height, lights: s.lights.length, maskFormat: cl.maskFormat, capacity: cl.capacity,
      grid: cl.info.grid, expectOverflow: !!s.expectOverflow, stats: got.stats, lists,
      clustered: base64(clustered), brute: base64(brute), nonFinite: notFinite, extensionsRequested: { ...requested },
    };
    for (const r of renderers) r.dispose();
    cl.dispose();
    return { ...out, glError: gl.getError() };
  } finally {
    lose();
  }
}

/** Errors become data: every driver returns JSON the same way. @param {() => any} f */
async function guarded(f) {
  try { return await f(); } catch (e) { return { error: `${/** @type {Error} */ (e).name}: ${/** @type {Error} */ (e).message}`, stack: String(/** @type {Error} */ (e).stack) }; }
}

/** The one entry point every driver calls. */
window.__engineSuite = {
  scenes: SCENES.map((s) => s.name),
  info: () => guarded(info),
  /** @param {string} name */
  scene: (name) => guarded(() => scene(name)),
};
window.__engineSuiteReady = true;
