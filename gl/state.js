// No hidden GL state. update() snapshots the state its passes touch and puts it back, so the
// module drops into an application's frame; the passes themselves start from baseState().
//
// Only state the browser answers without asking the GPU process is read (measured in Chromium:
// bindings, enables, active texture (Firefox asks its GPU process for that one: with a probe
// texture saveState finds the unit instead), UNPACK_ALIGNMENT / SKIP / FLIP_Y / PREMULTIPLY, program
// DELETE_STATUS: 0.00 ms). Blend functions and equations, colour mask and UNPACK_ROW_LENGTH are
// synchronous round trips there (0.3-1.8 ms each, more while the GPU process is busy), so by
// default they are not read: update() leaves them at their GL defaults (blendFunc ONE/ZERO,
// blendEquation FUNC_ADD, colorMask all true, UNPACK_ROW_LENGTH 0). `full` reads and restores
// them too, for applications that rely on them across frames and accept the cost.

const CAPS = ['BLEND', 'DEPTH_TEST', 'CULL_FACE', 'SCISSOR_TEST', 'STENCIL_TEST', 'RASTERIZER_DISCARD',
  'DITHER', 'POLYGON_OFFSET_FILL', 'SAMPLE_ALPHA_TO_COVERAGE', 'SAMPLE_COVERAGE'];
/** Read without a GPU round trip (ACTIVE_TEXTURE in Chromium only: skipped where saveState has a probe). */
const CHEAP = ['FRAMEBUFFER_BINDING', 'READ_FRAMEBUFFER_BINDING', 'VIEWPORT', 'CURRENT_PROGRAM',
  'VERTEX_ARRAY_BINDING', 'TRANSFORM_FEEDBACK_BINDING', 'ARRAY_BUFFER_BINDING', 'PIXEL_UNPACK_BUFFER_BINDING',
  'PIXEL_PACK_BUFFER_BINDING', 'COPY_READ_BUFFER_BINDING', 'COPY_WRITE_BUFFER_BINDING', 'TRANSFORM_FEEDBACK_BUFFER_BINDING',
  'ACTIVE_TEXTURE', 'UNPACK_ALIGNMENT', 'UNPACK_SKIP_ROWS', 'UNPACK_SKIP_PIXELS', 'UNPACK_FLIP_Y_WEBGL', 'UNPACK_PREMULTIPLY_ALPHA_WEBGL'];
/** Synchronous in Chromium: read only with `full`. */
const COSTLY = ['BLEND_SRC_RGB', 'BLEND_DST_RGB', 'BLEND_SRC_ALPHA', 'BLEND_DST_ALPHA', 'BLEND_EQUATION_RGB',
  'BLEND_EQUATION_ALPHA', 'COLOR_WRITEMASK', 'UNPACK_ROW_LENGTH'];
const PIXEL_STORE = ['UNPACK_ALIGNMENT', 'UNPACK_SKIP_ROWS', 'UNPACK_SKIP_PIXELS', 'UNPACK_FLIP_Y_WEBGL', 'UNPACK_PREMULTIPLY_ALPHA_WEBGL'];

/** Number of texture units the passes use (0 .. UNITS-1). */
export const UNITS = 10;

/**
 * @typedef {object} Snapshot
 * @property {Record<string, boolean>} caps
 * @property {Record<string, any>} p
 * @property {{tex: WebGLTexture | null, array: WebGLTexture | null, sampler: WebGLSampler | null}[]} units
 * @property {boolean} full
 */

/**
 * @param {WebGL2RenderingContext} gl @param {boolean} [full] also read the costly state
 * @param {WebGLTexture | null} [probe] a texture of ours, bound nowhere, that finds the active
 *   texture unit instead of the ACTIVE_TEXTURE query: Firefox answers that one query in the GPU
 *   process, a synchronous round trip (0.5-0.6 ms each, 1.1 ms of a 1.8 ms CPU frame at 256 plaza
 *   lights: `npm run profile -- --browser firefox --cpu --calls`), while it answers texture
 *   bindings in-process, as Chromium answers both
 * @returns {Snapshot}
 */
export function saveState(gl, full = false, probe = null) {
  const g = /** @type {any} */ (gl);
  /** @type {Snapshot} */ const s = { caps: {}, p: {}, units: [], full };
  for (const c of CAPS) s.caps[c] = gl.isEnabled(g[c]);
  for (const n of full ? [...CHEAP, ...COSTLY] : CHEAP) if (!probe || n !== 'ACTIVE_TEXTURE') s.p[n] = gl.getParameter(g[n]);
  // A program deleted while current stays current only until another is used (ours will be),
  // then it is gone: remember it as null. (DELETE_STATUS is WebGL's own flag, no GPU wait.)
  if (s.p.CURRENT_PROGRAM && gl.getProgramParameter(s.p.CURRENT_PROGRAM, gl.DELETE_STATUS)) s.p.CURRENT_PROGRAM = null;
  // With a probe: bound on the active unit, it shows which unit that is as the units are read;
  // that unit's own binding goes straight back.
  let active = -1, was = null, last = UNITS;
  if (probe) {
    was = gl.getParameter(gl.TEXTURE_BINDING_2D);
    gl.bindTexture(gl.TEXTURE_2D, probe);
  }
  for (let u = 0; u < last; u++) {
    gl.activeTexture(gl.TEXTURE0 + u);
    let tex = gl.getParameter(gl.TEXTURE_BINDING_2D);
    if (probe && active < 0 && tex === probe) {
      active = u;
      tex = was;
      gl.bindTexture(gl.TEXTURE_2D, was);
    }
    if (u < UNITS) s.units.push({ tex, array: gl.getParameter(gl.TEXTURE_BINDING_2D_ARRAY), sampler: gl.getParameter(gl.SAMPLER_BINDING) });
    // an application's active unit past ours: read on until the probe shows (a limit, answered in-process)
    if (probe && active < 0 && u === UNITS - 1) last = gl.getParameter(gl.MAX_COMBINED_TEXTURE_IMAGE_UNITS) || 0;
  }
  if (probe) s.p.ACTIVE_TEXTURE = active >= 0 ? gl.TEXTURE0 + active : gl.getParameter(gl.ACTIVE_TEXTURE); // (not found: a lost context)
  gl.activeTexture(s.p.ACTIVE_TEXTURE);
  return s;
}

/**
 * @param {WebGL2RenderingContext} gl @param {Snapshot} s
 * @param {(o: unknown) => boolean} [released] objects deleted since the snapshot (only ours can
 *   be: resize() reallocates textures the application's last draw may have left bound); their
 *   bindings are restored as null, since binding a deleted object is an error.
 */
export function restoreState(gl, s, released = () => false) {
  const g = /** @type {any} */ (gl);
  /** @template T @param {T} o @returns {T | null} */
  const live = (o) => (released(o) ? null : o);
  for (const c of CAPS) (s.caps[c] ? gl.enable(g[c]) : gl.disable(g[c]));
  const p = s.p;
  for (let u = 0; u < UNITS; u++) {
    gl.activeTexture(gl.TEXTURE0 + u);
    gl.bindTexture(gl.TEXTURE_2D, live(s.units[u].tex));
    gl.bindTexture(gl.TEXTURE_2D_ARRAY, live(s.units[u].array));
    gl.bindSampler(u, s.units[u].sampler);
  }
  gl.activeTexture(p.ACTIVE_TEXTURE);
  gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, live(p.FRAMEBUFFER_BINDING));
  gl.bindFramebuffer(gl.READ_FRAMEBUFFER, live(p.READ_FRAMEBUFFER_BINDING));
  gl.viewport(p.VIEWPORT[0], p.VIEWPORT[1], p.VIEWPORT[2], p.VIEWPORT[3]);
  gl.useProgram(live(p.CURRENT_PROGRAM));
  gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, live(p.TRANSFORM_FEEDBACK_BINDING));
  gl.bindVertexArray(live(p.VERTEX_ARRAY_BINDING));
  for (const [target, name] of [[gl.ARRAY_BUFFER, 'ARRAY_BUFFER_BINDING'], [gl.PIXEL_UNPACK_BUFFER, 'PIXEL_UNPACK_BUFFER_BINDING'],
    [gl.PIXEL_PACK_BUFFER, 'PIXEL_PACK_BUFFER_BINDING'], [gl.COPY_READ_BUFFER, 'COPY_READ_BUFFER_BINDING'],
    [gl.COPY_WRITE_BUFFER, 'COPY_WRITE_BUFFER_BINDING'], [gl.TRANSFORM_FEEDBACK_BUFFER, 'TRANSFORM_FEEDBACK_BUFFER_BINDING']]) {
    gl.bindBuffer(/** @type {number} */ (target), live(p[name]));
  }
  for (const n of PIXEL_STORE) gl.pixelStorei(g[n], p[n]);
  if (s.full) {
    gl.blendFuncSeparate(p.BLEND_SRC_RGB, p.BLEND_DST_RGB, p.BLEND_SRC_ALPHA, p.BLEND_DST_ALPHA);
    gl.blendEquationSeparate(p.BLEND_EQUATION_RGB, p.BLEND_EQUATION_ALPHA);
    const m = p.COLOR_WRITEMASK;
    gl.colorMask(m[0], m[1], m[2], m[3]);
    gl.pixelStorei(gl.UNPACK_ROW_LENGTH, p.UNPACK_ROW_LENGTH);
  } else {
    gl.blendFunc(gl.ONE, gl.ZERO); // the GL defaults (see the top of this file)
    gl.blendEquation(gl.FUNC_ADD);
    gl.colorMask(true, true, true, true);
    gl.pixelStorei(gl.UNPACK_ROW_LENGTH, 0);
  }
}

/**
 * The state every pass starts from: nothing enabled that could change a written value, plain
 * unpack settings, our texture units free of sampler objects, no framebuffer or TF bound.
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
  gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
  gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
  for (let u = 0; u < UNITS; u++) gl.bindSampler(u, null);
  // An application framebuffer left bound (even incomplete) must not see our draws.
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, null);
  gl.bindBuffer(gl.PIXEL_UNPACK_BUFFER, null);
  gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
}
