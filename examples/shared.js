// What the examples beyond minimal.js share, so that each one shows only its topic: a
// full-window WebGL2 canvas, a small city block (a floor and boxes, as position/normal
// triangles), the forward shader pair around the clustered chunk, an orbiting camera, one draw,
// and the frame loop. Plain twgl.js and gl-matrix; nothing here knows the library's internals.

import * as twgl from 'twgl.js';
import { mat4 } from 'gl-matrix';

/** The page's canvas and its WebGL2 context (antialias off: the examples read no samples). */
export function fullWindowCanvas() {
  const canvas = /** @type {HTMLCanvasElement} */ (document.querySelector('canvas'));
  const gl = canvas.getContext('webgl2', { antialias: false });
  if (!gl) throw new Error('This example needs WebGL2.');
  return { canvas, gl };
}

/**
 * A 40 x 40 m floor and a grid of boxes of varying height, as triangles with normals.
 * @param {{boxes?: number, size?: number}} [o] boxes per side, floor edge in metres
 * @returns {{position: number[], normal: number[]}}
 */
export function cityBlock(o = {}) {
  const n = o.boxes ?? 6, size = o.size ?? 40;
  const m = { position: /** @type {number[]} */ ([]), normal: /** @type {number[]} */ ([]) };
  addBox(m, [0, -0.05, 0], [size, 0.1, size]);
  const step = size / n;
  for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) {
    const h = 1 + ((i * 7 + j * 13) % 5); // 1..5 m, the same every run
    addBox(m, [(i + 0.5) * step - size / 2, h / 2, (j + 0.5) * step - size / 2], [step * 0.4, h, step * 0.4]);
  }
  return m;
}

/**
 * An axis-aligned box with outward normals, appended to `m`.
 * @param {{position: number[], normal: number[]}} m @param {number[]} c centre @param {number[]} s full size
 */
export function addBox(m, c, s) {
  for (let axis = 0; axis < 3; axis++) for (const sign of [1, -1]) {
    const u = (axis + 1) % 3, v = (axis + 2) % 3;
    /** @param {number} a @param {number} b */
    const corner = (a, b) => {
      const p = [0, 0, 0];
      p[axis] = c[axis] + sign * s[axis] / 2; p[u] = c[u] + a * s[u] / 2; p[v] = c[v] + b * s[v] / 2;
      return p;
    };
    const quad = [corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1)]; // no face culling here: either winding
    const normal = [0, 0, 0];
    normal[axis] = sign;
    for (const k of [0, 1, 2, 0, 2, 3]) { m.position.push(...quad[k]); m.normal.push(...normal); }
  }
  return m;
}

/** World-space position and normal in, vPos / vNormal out. Invariant: a depth pre-pass with it matches exactly. */
export const SCENE_VS = `#version 300 es
in vec3 position, normal; // world space
uniform mat4 uViewProj;
out vec3 vPos, vNormal;
invariant gl_Position;
void main() { vPos = position; vNormal = normal; gl_Position = uViewProj * vec4(position, 1.0); }`;

/**
 * The forward fragment shader: the chunk (cl.glsl, or `#include "clustered"` for
 * cl.createProgram / cl.createForwardProgram), a material, clShade, a simple tone map.
 * @param {string} chunk
 */
export function sceneFS(chunk) {
  return `#version 300 es
precision highp float;
${chunk}
in vec3 vPos;
in vec3 vNormal;
uniform vec3 uEye;
uniform vec4 uAlbedo; // rgb, and alpha for blended surfaces
uniform float uRoughness;
out vec4 outColor;
void main() {
  ClSurface s = ClSurface(vPos, normalize(vNormal), normalize(uEye - vPos), uAlbedo.rgb, uRoughness, 0.0);
  vec3 c = clShade(s);
  outColor = vec4(c / (1.0 + c), uAlbedo.a);
}`;
}

/** A depth-only fragment shader (for depth pre-passes). */
export const DEPTH_FS = '#version 300 es\nprecision highp float;\nout vec4 o;\nvoid main() { o = vec4(0.0); }';

/**
 * The camera orbiting the block: view, projection, their product and the eye.
 * @param {number} angle radians around the vertical axis @param {number} aspect width / height
 * @param {{radius?: number, height?: number}} [o]
 */
export function orbit(angle, aspect, o = {}) {
  const r = o.radius ?? 30, eye = [Math.sin(angle) * r, o.height ?? 14, Math.cos(angle) * r];
  const view = mat4.lookAt(mat4.create(), eye, [0, 0, 0], [0, 1, 0]);
  const projection = mat4.perspective(mat4.create(), Math.PI / 3, aspect, 0.1, 200);
  return { view, projection, viewProj: mat4.multiply(mat4.create(), projection, view), eye };
}

/**
 * Draw a mesh with a forward program: attributes, the chunk's uniforms (cl.setUniforms), the
 * camera and the material.
 * @param {WebGL2RenderingContext} gl @param {twgl.ProgramInfo} programInfo @param {twgl.BufferInfo} mesh
 * @param {{setUniforms: (p: twgl.ProgramInfo) => void}} cl @param {{viewProj: ArrayLike<number>, eye: number[]}} cam
 * @param {{albedo?: number[], roughness?: number}} [material]
 */
export function drawMesh(gl, programInfo, mesh, cl, cam, material = {}) {
  gl.useProgram(programInfo.program);
  twgl.setBuffersAndAttributes(gl, programInfo, mesh);
  cl.setUniforms(programInfo);
  twgl.setUniforms(programInfo, { uViewProj: cam.viewProj, uEye: cam.eye, uAlbedo: material.albedo ?? [0.8, 0.8, 0.8, 1], uRoughness: material.roughness ?? 0.6 });
  twgl.drawBufferInfo(gl, mesh);
}

/**
 * A depth-only draw of a mesh (for cl.depthPrepass).
 * @param {WebGL2RenderingContext} gl @param {twgl.ProgramInfo} depthOnly SCENE_VS + DEPTH_FS
 * @param {twgl.BufferInfo} mesh @param {ArrayLike<number>} viewProj
 */
export function drawDepth(gl, depthOnly, mesh, viewProj) {
  gl.useProgram(depthOnly.program);
  twgl.setBuffersAndAttributes(gl, depthOnly, mesh);
  twgl.setUniforms(depthOnly, { uViewProj: viewProj });
  twgl.drawBufferInfo(gl, mesh);
}

/**
 * The frame loop: the canvas follows its CSS size, the viewport covers it, colour and depth are
 * cleared with depth testing on, then `frame(width, height, seconds)` draws.
 * @param {HTMLCanvasElement} canvas @param {WebGL2RenderingContext} gl
 * @param {(w: number, h: number, t: number) => void} frame
 */
export function run(canvas, gl, frame) {
  /** @param {number} now */
  const tick = (now) => {
    twgl.resizeCanvasToDisplaySize(canvas);
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    gl.viewport(0, 0, w, h);
    gl.enable(gl.DEPTH_TEST);
    gl.depthMask(true);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    frame(w, h, now / 1000);
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
}
