// No hidden GL state: update() snapshots every piece of state its passes touch and puts it back,
// so the module drops into an app's frame without changing what the app set. The passes
// themselves start from baseState(), never from whatever the app left bound.
// (getParameter/isEnabled read the context's own state; none of them waits for the GPU.)

const CAPS = ['BLEND', 'DEPTH_TEST', 'CULL_FACE', 'SCISSOR_TEST', 'STENCIL_TEST', 'RASTERIZER_DISCARD',
  'DITHER', 'POLYGON_OFFSET_FILL', 'SAMPLE_ALPHA_TO_COVERAGE', 'SAMPLE_COVERAGE'];
const PARAMS = ['FRAMEBUFFER_BINDING', 'READ_FRAMEBUFFER_BINDING', 'VIEWPORT', 'CURRENT_PROGRAM',
  'VERTEX_ARRAY_BINDING', 'TRANSFORM_FEEDBACK_BINDING', 'ARRAY_BUFFER_BINDING', 'PIXEL_UNPACK_BUFFER_BINDING',
  'PIXEL_PACK_BUFFER_BINDING', 'COPY_READ_BUFFER_BINDING', 'COPY_WRITE_BUFFER_BINDING',
  'TRANSFORM_FEEDBACK_BUFFER_BINDING', 'BLEND_SRC_RGB', 'BLEND_DST_RGB', 'BLEND_SRC_ALPHA', 'BLEND_DST_ALPHA',
  'BLEND_EQUATION_RGB', 'BLEND_EQUATION_ALPHA', 'COLOR_WRITEMASK', 'ACTIVE_TEXTURE', 'UNPACK_ALIGNMENT',
  'UNPACK_ROW_LENGTH', 'UNPACK_SKIP_ROWS', 'UNPACK_SKIP_PIXELS', 'UNPACK_IMAGE_HEIGHT', 'UNPACK_SKIP_IMAGES',
  'UNPACK_FLIP_Y_WEBGL', 'UNPACK_PREMULTIPLY_ALPHA_WEBGL', 'PACK_ALIGNMENT', 'PACK_ROW_LENGTH',
  'PACK_SKIP_ROWS', 'PACK_SKIP_PIXELS'];

/** Number of texture units the passes use (0 .. UNITS-1). */
export const UNITS = 6;

/**
 * @typedef {object} Snapshot
 * @property {Record<string, boolean>} caps
 * @property {Record<string, any>} p
 * @property {{tex: WebGLTexture | null, sampler: WebGLSampler | null}[]} units
 */

/** @param {WebGL2RenderingContext} gl @returns {Snapshot} */
export function saveState(gl) {
  const g = /** @type {any} */ (gl);
  /** @type {Snapshot} */ const s = { caps: {}, p: {}, units: [] };
  for (const c of CAPS) s.caps[c] = gl.isEnabled(g[c]);
  for (const n of PARAMS) s.p[n] = gl.getParameter(g[n]);
  // A program deleted while current stays current only until another is used (ours will be),
  // then it is gone: remember it as null. (DELETE_STATUS is WebGL's own flag, no GPU wait.)
  if (s.p.CURRENT_PROGRAM && gl.getProgramParameter(s.p.CURRENT_PROGRAM, gl.DELETE_STATUS)) s.p.CURRENT_PROGRAM = null;
  for (let u = 0; u < UNITS; u++) {
    gl.activeTexture(gl.TEXTURE0 + u);
    s.units.push({ tex: gl.getParameter(gl.TEXTURE_BINDING_2D), sampler: gl.getParameter(gl.SAMPLER_BINDING) });
  }
  gl.activeTexture(s.p.ACTIVE_TEXTURE);
  return s;
}

/** @param {WebGL2RenderingContext} gl @param {Snapshot} s */
export function restoreState(gl, s) {
  const g = /** @type {any} */ (gl);
  // An object the application deleted while it was bound (a current program, say) stays alive
  // only until something else is bound: ours did that, so it is gone now and binding it again
  // would be an error. Restore such a binding as null.
  /** @template T @param {T} o @param {(o: any) => boolean} exists @returns {T | null} */
  const still = (o, exists) => (o && exists.call(gl, o) ? o : null);
  for (const c of CAPS) (s.caps[c] ? gl.enable(g[c]) : gl.disable(g[c]));
  const p = s.p;
  for (let u = 0; u < UNITS; u++) {
    gl.activeTexture(gl.TEXTURE0 + u);
    gl.bindTexture(gl.TEXTURE_2D, still(s.units[u].tex, gl.isTexture));
    gl.bindSampler(u, still(s.units[u].sampler, gl.isSampler));
  }
  gl.activeTexture(p.ACTIVE_TEXTURE);
  gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, still(p.FRAMEBUFFER_BINDING, gl.isFramebuffer));
  gl.bindFramebuffer(gl.READ_FRAMEBUFFER, still(p.READ_FRAMEBUFFER_BINDING, gl.isFramebuffer));
  gl.viewport(p.VIEWPORT[0], p.VIEWPORT[1], p.VIEWPORT[2], p.VIEWPORT[3]);
  gl.useProgram(still(p.CURRENT_PROGRAM, gl.isProgram));
  gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, still(p.TRANSFORM_FEEDBACK_BINDING, gl.isTransformFeedback));
  gl.bindVertexArray(still(p.VERTEX_ARRAY_BINDING, gl.isVertexArray));
  for (const [target, name] of [[gl.ARRAY_BUFFER, 'ARRAY_BUFFER_BINDING'], [gl.PIXEL_UNPACK_BUFFER, 'PIXEL_UNPACK_BUFFER_BINDING'],
    [gl.PIXEL_PACK_BUFFER, 'PIXEL_PACK_BUFFER_BINDING'], [gl.COPY_READ_BUFFER, 'COPY_READ_BUFFER_BINDING'],
    [gl.COPY_WRITE_BUFFER, 'COPY_WRITE_BUFFER_BINDING'], [gl.TRANSFORM_FEEDBACK_BUFFER, 'TRANSFORM_FEEDBACK_BUFFER_BINDING']]) {
    gl.bindBuffer(/** @type {number} */ (target), still(p[name], gl.isBuffer));
  }
  gl.blendFuncSeparate(p.BLEND_SRC_RGB, p.BLEND_DST_RGB, p.BLEND_SRC_ALPHA, p.BLEND_DST_ALPHA);
  gl.blendEquationSeparate(p.BLEND_EQUATION_RGB, p.BLEND_EQUATION_ALPHA);
  const m = p.COLOR_WRITEMASK;
  gl.colorMask(m[0], m[1], m[2], m[3]);
  for (const n of ['UNPACK_ALIGNMENT', 'UNPACK_ROW_LENGTH', 'UNPACK_SKIP_ROWS', 'UNPACK_SKIP_PIXELS',
    'UNPACK_IMAGE_HEIGHT', 'UNPACK_SKIP_IMAGES', 'UNPACK_FLIP_Y_WEBGL', 'UNPACK_PREMULTIPLY_ALPHA_WEBGL',
    'PACK_ALIGNMENT', 'PACK_ROW_LENGTH', 'PACK_SKIP_ROWS', 'PACK_SKIP_PIXELS']) gl.pixelStorei(g[n], p[n]);
}

/**
 * The state every pass starts from: nothing enabled that could change a written value, plain
 * pixel-store settings, our texture units free of sampler objects.
 * @param {WebGL2RenderingContext} gl
 */
export function baseState(gl) {
  for (const c of CAPS) gl.disable(/** @type {any} */ (gl)[c]);
  gl.colorMask(true, true, true, true);
  gl.blendEquation(gl.FUNC_ADD);
  gl.blendFunc(gl.ONE, gl.ONE);
  gl.pixelStorei(gl.UNPACK_ALIGNMENT, 4);
  gl.pixelStorei(gl.UNPACK_ROW_LENGTH, 0);
  gl.pixelStorei(gl.UNPACK_SKIP_ROWS, 0);
  gl.pixelStorei(gl.UNPACK_SKIP_PIXELS, 0);
  gl.pixelStorei(gl.UNPACK_IMAGE_HEIGHT, 0);
  gl.pixelStorei(gl.UNPACK_SKIP_IMAGES, 0);
  gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
  gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
  gl.pixelStorei(gl.PACK_ALIGNMENT, 4);
  gl.pixelStorei(gl.PACK_ROW_LENGTH, 0);
  gl.pixelStorei(gl.PACK_SKIP_ROWS, 0);
  gl.pixelStorei(gl.PACK_SKIP_PIXELS, 0);
  for (let u = 0; u < UNITS; u++) gl.bindSampler(u, null);
  // An application framebuffer left bound (even incomplete) must not see our draws.
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, null);
  gl.bindBuffer(gl.PIXEL_UNPACK_BUFFER, null);
  gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
}

/**
 * Bind textures to units 0.. in order and point sampler uniforms at them.
 * @param {WebGL2RenderingContext} gl
 * @param {[WebGLUniformLocation | null, WebGLTexture | null][]} pairs
 */
export function bindTextures(gl, pairs) {
  pairs.forEach(([loc, tex], u) => {
    gl.activeTexture(gl.TEXTURE0 + u);
    gl.bindTexture(gl.TEXTURE_2D, tex);
    gl.uniform1i(loc, u);
  });
}
