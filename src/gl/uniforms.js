// The per-frame uniforms shared by every pass and by the forward chunk, with their GL types.
// src/frame.js fills them once per update(); each program sets the ones it declares.

/** @type {Record<string, 'i4' | 'f4' | 'm4'>} */
export const FRAME_UNIFORMS = {
  clGrid: 'i4', clScreen: 'f4', clSlicing: 'f4', clProj: 'f4', clView: 'm4',
  clCounts: 'i4', clMaskLayout: 'i4', clRecordLayout: 'i4',
};

/**
 * @typedef {{clGrid: Int32Array, clScreen: Float32Array, clSlicing: Float32Array, clProj: Float32Array,
 *            clView: Float32Array, clCounts: Int32Array, clMaskLayout: Int32Array, clRecordLayout: Int32Array}} FrameUniforms
 */

/** @returns {FrameUniforms} */
export function emptyFrameUniforms() {
  return {
    clGrid: new Int32Array(4), clScreen: new Float32Array(4), clSlicing: new Float32Array(4),
    clProj: new Float32Array(4), clView: new Float32Array(16), clCounts: new Int32Array(4),
    clMaskLayout: new Int32Array(4), clRecordLayout: new Int32Array(4),
  };
}

/**
 * Locations of the frame uniforms (and of `extra` names) in a program.
 * @param {WebGL2RenderingContext} gl @param {WebGLProgram} prog @param {string[]} [extra]
 * @returns {Record<string, WebGLUniformLocation | null>}
 */
export function locate(gl, prog, extra = []) {
  /** @type {Record<string, WebGLUniformLocation | null>} */ const out = {};
  for (const n of [...Object.keys(FRAME_UNIFORMS), ...extra]) out[n] = gl.getUniformLocation(prog, n);
  return out;
}

/**
 * Set the frame uniforms a program has (the program must be in use).
 * @param {WebGL2RenderingContext} gl @param {Record<string, WebGLUniformLocation | null>} locs @param {FrameUniforms} u
 */
export function applyFrame(gl, locs, u) {
  for (const [n, t] of Object.entries(FRAME_UNIFORMS)) {
    const loc = locs[n];
    if (!loc) continue;
    const v = /** @type {any} */ (u)[n];
    if (t === 'i4') gl.uniform4iv(loc, v);
    else if (t === 'f4') gl.uniform4fv(loc, v);
    else gl.uniformMatrix4fv(loc, false, v);
  }
}

/**
 * An RGBA/R texture with storage, NEAREST filtering and clamp, for texelFetch.
 * @param {WebGL2RenderingContext} gl @param {import('./tracker.js').Tracker} res
 * @param {number} internalFormat @param {number} width @param {number} height
 */
export function storageTexture(gl, res, internalFormat, width, height) {
  const t = res.texture();
  gl.bindTexture(gl.TEXTURE_2D, t);
  gl.texStorage2D(gl.TEXTURE_2D, 1, internalFormat, width, height);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
  gl.bindTexture(gl.TEXTURE_2D, null);
  return t;
}

/**
 * A framebuffer with `tex` as colour attachment 0.
 * @param {WebGL2RenderingContext} gl @param {import('./tracker.js').Tracker} res @param {WebGLTexture} tex
 */
export function targetFor(gl, res, tex) {
  const fb = res.framebuffer();
  gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  return fb;
}

/**
 * @typedef {{tex: WebGLTexture, fb: WebGLFramebuffer | null, w: number, h: number, layout: Int32Array}} Target
 */

/**
 * The render targets of a pass (texture + framebuffer each), reallocated together on resize.
 * @param {WebGL2RenderingContext} gl @param {import('./tracker.js').Tracker} res
 */
export function targetSet(gl, res) {
  /** @type {Target[]} */ let list = [];
  return {
    get list() { return list; },
    /**
     * @param {number} internalFormat @param {number} width @param {number} height
     * @param {ArrayLike<number>} layout the pass's layout uniform for this target @param {boolean} [renderable]
     */
    add(internalFormat, width, height, layout, renderable = true) {
      const tex = storageTexture(gl, res, internalFormat, width, height);
      const t = { tex, fb: renderable ? targetFor(gl, res, tex) : null, w: width, h: height, layout: Int32Array.from(layout) };
      list.push(t);
      return t;
    },
    release() {
      for (const t of list) { res.release(t.fb); res.release(t.tex); }
      list = [];
    },
  };
}

/**
 * A transform feedback object writing into one buffer of `bytes`.
 * @param {WebGL2RenderingContext} gl @param {import('./tracker.js').Tracker} res @param {number} bytes
 */
export function feedbackTarget(gl, res, bytes) {
  const buffer = res.buffer();
  gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, buffer);
  gl.bufferData(gl.TRANSFORM_FEEDBACK_BUFFER, bytes, gl.DYNAMIC_COPY);
  gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, null);
  return { buffer, tf: res.transformFeedback() };
}

/**
 * Run `draw` with transform feedback into `target.buffer`, rasterizer off. The buffer is
 * detached again afterwards: WebGL forbids a buffer on a TF binding and another binding at once.
 * @param {WebGL2RenderingContext} gl @param {{buffer: WebGLBuffer, tf: WebGLTransformFeedback}} target @param {() => void} draw
 */
export function withFeedback(gl, target, draw) {
  gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, target.tf);
  gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, target.buffer);
  gl.enable(gl.RASTERIZER_DISCARD);
  gl.beginTransformFeedback(gl.POINTS);
  draw();
  gl.endTransformFeedback();
  gl.disable(gl.RASTERIZER_DISCARD);
  gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, null);
  gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, null);
}

/**
 * GPU-side copy of width x height texels of a buffer (from byte `offset`) into a texture at (x, y).
 * @param {WebGL2RenderingContext} gl @param {WebGLBuffer} buffer @param {WebGLTexture} tex
 * @param {number} width @param {number} height @param {number} format @param {number} type
 * @param {number} [x] @param {number} [y] @param {number} [offset]
 */
export function copyBufferToTexture(gl, buffer, tex, width, height, format, type, x = 0, y = 0, offset = 0) {
  gl.bindBuffer(gl.PIXEL_UNPACK_BUFFER, buffer);
  gl.bindTexture(gl.TEXTURE_2D, tex);
  gl.texSubImage2D(gl.TEXTURE_2D, 0, x, y, width, height, format, type, offset);
  gl.bindTexture(gl.TEXTURE_2D, null);
  gl.bindBuffer(gl.PIXEL_UNPACK_BUFFER, null);
}
