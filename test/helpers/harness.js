// Offscreen rendering for the stress tests: float colour (to see NaN/Inf and small errors) and
// the cluster every fragment computed (to check it lies inside the grid), with optional
// reversed depth (EXT_clip_control) and a framebuffer smaller than the shaded viewport.
import * as twgl from 'twgl.js';
import { forwardFragment } from '../../scenes/renderer.js';

const VERT = `#version 300 es
in vec3 position;
in vec3 normal;
uniform mat4 uViewProj;
out vec3 vPos;
out vec3 vNormal;
void main() { vPos = position; vNormal = normal; gl_Position = uViewProj * vec4(position, 1.0); }
`;

/** @param {string} chunk */
const idsFragment = (chunk) => `#version 300 es
precision highp float;
${chunk}
in vec3 vPos;
in vec3 vNormal;
out uvec4 outIds;
void main() {
  ClCursor c = clBegin(gl_FragCoord.xy, vPos);
  int cl = c.tile.x + clGrid.x * (c.tile.y + clGrid.y * c.slice);
  // 0 = no fragment; a fragment without a list (mask walk) reads as cluster 0xFFFFFFFE
  outIds = uvec4(uint(c.tile.x), uint(c.tile.y), uint(c.slice), c.slice < 0 ? 0xFFFFFFFFu : uint(cl) + 1u);
}
`;

/**
 * @param {WebGL2RenderingContext} gl @param {any} cl @param {{position: number[], normal: number[]}} mesh
 * @param {number} fw framebuffer width @param {number} fh framebuffer height
 */
export function createHarness(gl, cl, mesh, fw, fh) {
  gl.getExtension('EXT_color_buffer_float');
  const color = twgl.createProgramInfo(gl, [VERT, forwardFragment(cl.glsl)], { errorCallback: (m) => { throw new Error(m); } });
  const ids = twgl.createProgramInfo(gl, [VERT, idsFragment(cl.glsl)], { errorCallback: (m) => { throw new Error(m); } });
  const buffers = twgl.createBufferInfoFromArrays(gl, { position: mesh.position, normal: mesh.normal });
  const vaos = [color, ids].map((p) => twgl.createVertexArrayInfo(gl, p, buffers));
  const fbos = [gl.RGBA32F, gl.RGBA32UI].map((fmt) => {
    const tex = gl.createTexture(), depth = gl.createRenderbuffer(), framebuffer = gl.createFramebuffer();
    gl.bindTexture(gl.TEXTURE_2D, tex);
    gl.texStorage2D(gl.TEXTURE_2D, 1, fmt, fw, fh);
    gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT32F, fw, fh);
    gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
    const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
    if (status !== gl.FRAMEBUFFER_COMPLETE) throw new Error(`harness framebuffer incomplete: 0x${status.toString(16)}`);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.bindTexture(gl.TEXTURE_2D, null);
    return { framebuffer };
  });

  /**
   * @param {number} which 0 colour, 1 ids
   * @param {{viewProj: ArrayLike<number>, eye: number[], mode?: number, reversed?: boolean, viewport?: number[], exposure?: number}} f
   */
  function draw(which, f) {
    const info = which === 0 ? color : ids;
    gl.bindFramebuffer(gl.FRAMEBUFFER, fbos[which].framebuffer);
    const vp = f.viewport || [fw, fh];
    gl.viewport(0, 0, vp[0], vp[1]);
    const cc = f.reversed ? gl.getExtension('EXT_clip_control') : null;
    if (f.reversed && !cc) throw new Error('EXT_clip_control missing');
    if (cc) cc.clipControlEXT(cc.LOWER_LEFT_EXT, cc.ZERO_TO_ONE_EXT);
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(f.reversed ? gl.GREATER : gl.LESS);
    if (which === 0) gl.clearBufferfv(gl.COLOR, 0, [0, 0, 0, 0]); else gl.clearBufferuiv(gl.COLOR, 0, [0, 0, 0, 0]);
    gl.clearBufferfv(gl.DEPTH, 0, [f.reversed ? 0 : 1]);
    gl.useProgram(info.program);
    twgl.setBuffersAndAttributes(gl, info, vaos[which]);
    cl.setUniforms(info);
    twgl.setUniforms(info, { uViewProj: f.viewProj, uEye: f.eye, uMode: f.mode ?? 0, uAlbedo: [0.8, 0.8, 0.8], uRoughness: 0.6, uMetallic: 0, uExposure: f.exposure ?? 1, uAlpha: 1 });
    twgl.drawBufferInfo(gl, vaos[which]);
    gl.bindVertexArray(null);
    if (cc) cc.clipControlEXT(cc.LOWER_LEFT_EXT, cc.NEGATIVE_ONE_TO_ONE_EXT);
    gl.depthFunc(gl.LESS);
    gl.disable(gl.DEPTH_TEST);
    const out = which === 0 ? new Float32Array(fw * fh * 4) : new Uint32Array(fw * fh * 4);
    gl.readPixels(0, 0, fw, fh, which === 0 ? gl.RGBA : gl.RGBA_INTEGER, which === 0 ? gl.FLOAT : gl.UNSIGNED_INT, out);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    return out;
  }

  return {
    /** @param {any} f */ color: (f) => /** @type {Float32Array} */ (draw(0, f)),
    /** @param {any} f */ ids: (f) => /** @type {Uint32Array} */ (draw(1, f)),
  };
}

/**
 * Compare two float images: all finite, max channel difference, and the share of pixels whose
 * 8-bit values (clamped, *255, rounded) are identical.
 * @param {Float32Array} a @param {Float32Array} b
 */
export function compareFloat(a, b) {
  let finite = true, maxDiff = 0, same = 0, lit = 0;
  const n = a.length / 4;
  const q = (v) => Math.round(Math.min(1, Math.max(0, v)) * 255);
  for (let p = 0; p < n; p++) {
    let eq = true;
    for (let c = 0; c < 3; c++) {
      const x = a[4 * p + c], y = b[4 * p + c];
      if (!Number.isFinite(x) || !Number.isFinite(y)) finite = false;
      maxDiff = Math.max(maxDiff, Math.abs(x - y));
      if (q(x) !== q(y)) eq = false;
    }
    if (eq) same++;
    if (b[4 * p] + b[4 * p + 1] + b[4 * p + 2] > 1 / 255) lit++;
  }
  return { finite, maxDiff, identicalFraction: same / n, litFraction: lit / n };
}
