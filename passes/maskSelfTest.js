// The start-up mask self-test that certifies the lightRaster pass on this device: is ONE/ONE
// blending of distinct powers of two an exact bitwise OR, for this mask format, with each
// rectangle drawn as one triangle whose long edge passes its far corner, the rest discarded? It
// draws with the raster pass's own triangle and bit code (glsl/maskQuad.glsl) and fragment
// shader (sliceMask.frag), reads the texels back once, and compares them with the OR computed
// here. A failing format is never used.

import { buildProgram } from '../gl/program.js';
import { targetFor } from '../gl/targets.js';
import { storageTexture } from '../gl/textures.js';
import { maskFormatInfo } from './layout.js';

/** A fixed sequence in [0, 1) for the test rectangles (an LCG): the test is the same on every run. @param {number} seed */
function sequence(seed) {
  let x = seed >>> 0;
  return () => (x = (Math.imul(x, 1664525) + 1013904223) >>> 0) / 4294967296;
}

/**
 * @param {WebGL2RenderingContext} gl @param {import('../gl/tracker.js').Tracker} tracker
 * @param {Record<string, string>} sources @param {import('./layout.js').MaskFormat} format
 * @returns {{ok: boolean, reason: string}}
 */
export function maskSelfTest(gl, tracker, sources, format) {
  if (format === 'float' && !(gl.getExtension('EXT_color_buffer_float') && gl.getExtension('EXT_float_blend'))) {
    return { ok: false, reason: 'EXT_color_buffer_float or EXT_float_blend is missing' };
  }
  const info = maskFormatInfo(gl, format);
  const W = 23, H = 13, n = 4 * info.bits;
  const rnd = sequence(0x5eed + info.bits);
  const rects = new Float32Array(4 * n);
  for (let i = 0; i < n; i++) {
    let x0 = Math.floor(rnd() * W), y0 = Math.floor(rnd() * H);
    let x1 = x0 + 1 + Math.floor(rnd() * (W - x0)), y1 = y0 + 1 + Math.floor(rnd() * (H - y0));
    // One texel wide or high (a slice range's shape): the long edge then passes closest to the
    // rectangle's texel centres (half a texel).
    if (i % 4 === 0) x1 = x0 + 1;
    if (i % 4 === 2) y1 = y0 + 1;
    if (i % 9 === 0) { x0 = 0; y0 = 0; x1 = W; y1 = H; }
    rects.set([x0, y0, x1, y1], 4 * i);
  }
  const made = [];
  try {
    const program = buildProgram(gl, tracker, {
      pass: 'maskSelfTest', vert: 'selfTest.vert', frag: 'sliceMask.frag', sources,
      defines: { CL_BITS: info.bits, CL_MASK_FLOAT: info.float },
    });
    made.push(program);
    const rectTex = storageTexture(gl, tracker, gl.RGBA32F, n, 1);
    made.push(rectTex);
    gl.bindTexture(gl.TEXTURE_2D, rectTex);
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, n, 1, gl.RGBA, gl.FLOAT, rects);
    const target = storageTexture(gl, tracker, info.internalFormat, W, H);
    made.push(target);
    const fb = targetFor(gl, tracker, target);
    made.push(fb);
    const vao = tracker.vertexArray();
    made.push(vao);
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
    if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE) return { ok: false, reason: `${format} mask target is not renderable` };
    gl.viewport(0, 0, W, H);
    gl.clearBufferfv(gl.COLOR, 0, [0, 0, 0, 0]);
    gl.enable(gl.BLEND);
    gl.blendEquation(gl.FUNC_ADD);
    gl.blendFunc(gl.ONE, gl.ONE);
    gl.useProgram(program);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, rectTex);
    gl.uniform1i(gl.getUniformLocation(program, 'clRects'), 0);
    gl.uniform2f(gl.getUniformLocation(program, 'clTarget'), W, H);
    gl.bindVertexArray(vao);
    gl.drawArrays(gl.TRIANGLES, 0, 3 * n);
    gl.bindVertexArray(null);
    gl.disable(gl.BLEND);
    const px = info.float ? new Float32Array(W * H * 4) : new Uint8Array(W * H * 4);
    const packAlignment = gl.getParameter(gl.PACK_ALIGNMENT), packRowLength = gl.getParameter(gl.PACK_ROW_LENGTH);
    gl.pixelStorei(gl.PACK_ALIGNMENT, 4);
    gl.pixelStorei(gl.PACK_ROW_LENGTH, 0);
    gl.readPixels(0, 0, W, H, gl.RGBA, info.type, px);
    gl.pixelStorei(gl.PACK_ALIGNMENT, packAlignment);
    gl.pixelStorei(gl.PACK_ROW_LENGTH, packRowLength);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    const err = gl.getError();
    if (err !== gl.NO_ERROR) return { ok: false, reason: `GL error 0x${err.toString(16)} during the ${format} self-test` };
    let bad = 0, first = '';
    for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) {
      const want = [0, 0, 0, 0];
      for (let i = 0; i < n; i++) {
        const r = rects.subarray(4 * i, 4 * i + 4);
        if (x >= r[0] && x < r[2] && y >= r[1] && y < r[3]) want[Math.floor(i / info.bits)] += 2 ** (i % info.bits);
      }
      for (let c = 0; c < 4; c++) {
        const got = px[4 * (y * W + x) + c];
        if (got !== want[c]) { bad++; if (!first) first = `texel (${x}, ${y}) channel ${c}: got ${got}, want ${want[c]}`; }
      }
    }
    return bad ? { ok: false, reason: `${bad} wrong mask values, first ${first}` } : { ok: true, reason: '' };
  } finally {
    for (const o of made) tracker.release(o);
  }
}
