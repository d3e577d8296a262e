// Browser-side test helpers: contexts, cameras, rendering to pixels, image comparison.
import { mat4 } from 'gl-matrix';
import * as twgl from 'twgl.js';
import { addWall, emptyMesh } from '../../scenes/geometry.js';
import { plazaLights, plazaMesh } from '../../scenes/plaza.js';
import { SCENE_VERT, createSceneRenderer } from '../../scenes/renderer.js';

/** @type {WebGL2RenderingContext[]} */
const contexts = [];

/** @param {number} w @param {number} h */
export function makeContext(w, h) {
  const canvas = document.createElement('canvas');
  canvas.width = w; canvas.height = h;
  const gl = canvas.getContext('webgl2', { antialias: false, depth: true, preserveDrawingBuffer: true });
  if (!gl) throw new Error('no WebGL2');
  contexts.push(gl);
  return { canvas, gl };
}

/** Lose every context made so far: browsers cap live WebGL contexts (16 in Chromium) and evict the oldest. */
export function freeContexts() {
  for (const gl of contexts.splice(0)) gl.getExtension('WEBGL_lose_context')?.loseContext();
}

/**
 * @param {{eye: number[], target: number[], up?: number[], fovY?: number, near?: number, far?: number, aspect: number}} c
 */
export function camera(c) {
  const view = mat4.lookAt(mat4.create(), c.eye, c.target, c.up || [0, 1, 0]);
  const projection = mat4.perspective(mat4.create(), c.fovY ?? Math.PI / 3, c.aspect, c.near ?? 0.1, c.far ?? 200);
  const viewProj = mat4.multiply(mat4.create(), projection, view);
  return { view, projection, viewProj, eye: c.eye };
}

/**
 * Clear, draw, read back RGBA8 pixels.
 * @param {WebGL2RenderingContext} gl @param {{draw: (f: any) => void}} renderer @param {any} frame
 */
export function renderPixels(gl, renderer, frame) {
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
  gl.clearColor(0, 0, 0, 1);
  gl.enable(gl.DEPTH_TEST);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  renderer.draw(frame);
  gl.disable(gl.DEPTH_TEST);
  const px = new Uint8Array(gl.drawingBufferWidth * gl.drawingBufferHeight * 4);
  gl.readPixels(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight, gl.RGBA, gl.UNSIGNED_BYTE, px);
  return px;
}

/** @param {Uint8Array} a @param {Uint8Array} b */
export function compareImages(a, b) {
  let maxDiff = 0, diffPixels = 0, lit = 0;
  const n = a.length / 4;
  for (let p = 0; p < n; p++) {
    let d = 0;
    for (let c = 0; c < 3; c++) d = Math.max(d, Math.abs(a[4 * p + c] - b[4 * p + c]));
    if (d) diffPixels++;
    if (d > maxDiff) maxDiff = d;
    if (b[4 * p] + b[4 * p + 1] + b[4 * p + 2] > 0) lit++;
  }
  return { maxDiff, diffPixels, pixels: n, identicalFraction: 1 - diffPixels / n, litFraction: lit / n };
}

/**
 * A WebGL2 context wrapped so that every method call is counted by name.
 * @param {WebGL2RenderingContext} gl
 */
export function countingContext(gl) {
  /** @type {Map<string, number>} */ const calls = new Map();
  /** @type {Map<string, any[][]>} */ const args = new Map();
  const proxy = new Proxy(gl, {
    get(target, prop) {
      const v = Reflect.get(target, prop, target);
      if (typeof v !== 'function') return v;
      return (...a) => {
        const n = String(prop);
        calls.set(n, (calls.get(n) || 0) + 1);
        if (!args.has(n)) args.set(n, []);
        /** @type {any[][]} */ (args.get(n)).push(a);
        return v.apply(target, a);
      };
    },
  });
  return {
    gl: /** @type {WebGL2RenderingContext} */ (proxy), calls, args,
    reset: () => { calls.clear(); args.clear(); }, total: () => [...calls.values()].reduce((a, b) => a + b, 0),
  };
}

/**
 * Glass over an opaque scene (two blended panes the depth pre-pass does not see, drawn after the
 * opaque geometry with depth writes off), clustered (mode 0) against brute force (mode 1), with
 * the lists made from the opaque depth: the transparency tests of depth-aware culling.
 * @param {WebGL2RenderingContext} gl @param {any} cl a clustered lighting, lights set and sized
 * @param {any} opaque the opaque mesh @param {{view: any, projection: any, viewProj: any, eye: number[]}} cam
 */
export function glassOverOpaque(gl, cl, opaque, cam) {
  const glass = addWall(addWall(emptyMesh(), [0, 2, 24], 10, 4, [0, 0, 1]), [3, 1.5, 18], 6, 3, [0, 0, 1]);
  const ro = createSceneRenderer(gl, cl, opaque), rg = createSceneRenderer(gl, cl, glass);
  cl.update({ view: cam.view, projection: cam.projection, depth: cl.depthPrepass(ro.drawDepth(cam.viewProj)) });
  const draw = (/** @type {number} */ mode) => ({ draw: () => {
    ro.draw({ viewProj: cam.viewProj, eye: cam.eye, mode });
    gl.enable(gl.BLEND); gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA); gl.depthMask(false);
    rg.draw({ viewProj: cam.viewProj, eye: cam.eye, mode, alpha: 0.4, roughness: 0.1 });
    gl.disable(gl.BLEND); gl.depthMask(true);
  } });
  const cmp = compareImages(renderPixels(gl, draw(0), {}), renderPixels(gl, draw(1), {}));
  ro.dispose(); rg.dispose();
  return cmp;
}

/**
 * The plaza's 1,024 lights set, sized and updated, and one frame of them rendered: the "frame
 * before" of the tests that do something to the module and then expect that frame again.
 * @param {WebGL2RenderingContext} gl @param {any} cl @param {{view: any, projection: any, viewProj: any, eye: number[]}} cam
 * @param {number} w @param {number} h
 */
export function plazaFrame(gl, cl, cam, w, h) {
  cl.setLights(plazaLights(1024));
  cl.resize(w, h);
  cl.update({ view: cam.view, projection: cam.projection });
  const renderer = createSceneRenderer(gl, cl, plazaMesh());
  return { renderer, before: renderPixels(gl, renderer, { viewProj: cam.viewProj, eye: cam.eye }) };
}

/** A fragment shader: the lights each fragment walks (clBegin/clNext: the entries it fetches), in red. @param {string} chunk */
export const countFragment = (chunk) => `#version 300 es
precision highp float;
${chunk}
in vec3 vPos;
in vec3 vNormal;
out vec4 outCount;
void main() {
  float n = 0.0;
  for (ClCursor c = clBegin(gl_FragCoord.xy, vPos); clNext(c);) n += 1.0;
  outCount = vec4(n, 0.0, 0.0, 1.0);
}`;

/**
 * Lights walked per pixel (countFragment) by the fragments of `mesh`, into a w x h RGBA32F target:
 * red the count, alpha 1 where a fragment landed (pixels without one: red `empty`, alpha 0).
 * depthTest: the nearest fragment's count; false: the last drawn one's, hidden or not.
 * @param {WebGL2RenderingContext} gl @param {any} cl @param {{position: number[], normal: number[]}} mesh
 * @param {ArrayLike<number>} viewProj @param {number} w @param {number} h @param {{depthTest?: boolean, empty?: number}} [o]
 */
export function walkedImage(gl, cl, mesh, viewProj, w, h, o = {}) {
  const depthTest = o.depthTest ?? true;
  gl.getExtension('EXT_color_buffer_float');
  const p = twgl.createProgramInfo(gl, [SCENE_VERT, countFragment(cl.glsl)]);
  const attachments = [{ internalFormat: gl.RGBA32F, format: gl.RGBA, type: gl.FLOAT, minMag: gl.NEAREST }];
  if (depthTest) attachments.push(/** @type {any} */ ({ format: gl.DEPTH_STENCIL, attachmentPoint: gl.DEPTH_STENCIL_ATTACHMENT }));
  const fbi = twgl.createFramebufferInfo(gl, attachments, w, h);
  const buffers = twgl.createBufferInfoFromArrays(gl, { position: mesh.position, normal: mesh.normal });
  gl.viewport(0, 0, w, h);
  gl.clearColor(o.empty ?? 0, 0, 0, 0);
  if (depthTest) gl.enable(gl.DEPTH_TEST); else gl.disable(gl.DEPTH_TEST);
  gl.clear(gl.COLOR_BUFFER_BIT | (depthTest ? gl.DEPTH_BUFFER_BIT : 0));
  gl.useProgram(p.program);
  twgl.setBuffersAndAttributes(gl, p, buffers);
  cl.setUniforms(p);
  twgl.setUniforms(p, { uViewProj: viewProj });
  twgl.drawBufferInfo(gl, buffers);
  const out = new Float32Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.FLOAT, out);
  disposeTarget(gl, fbi, buffers);
  gl.deleteProgram(p.program);
  return out;
}

/**
 * Unbind and delete an offscreen target and a mesh's buffers (default framebuffer bound, depth test off after).
 * @param {WebGL2RenderingContext} gl @param {twgl.FramebufferInfo} fbi @param {twgl.BufferInfo} buffers
 */
export function disposeTarget(gl, fbi, buffers) {
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.disable(gl.DEPTH_TEST);
  gl.deleteFramebuffer(fbi.framebuffer);
  for (const a of fbi.attachments) {
    if (a instanceof WebGLTexture) gl.deleteTexture(a); else gl.deleteRenderbuffer(/** @type {WebGLRenderbuffer} */ (a));
  }
  for (const b of Object.values(buffers.attribs || {})) gl.deleteBuffer(b.buffer);
}
