// Uniforms by schema: a schema maps uniform names to GL types ('i4', 'f4', 'm4'); a program's
// locations are looked up once (missing names, optimised away by the driver, map to null) and
// the values of one frame are set with one call.

/** @typedef {Record<string, 'i4' | 'f4' | 'm4'>} UniformSchema */

/**
 * Uniform locations by name; names the program lacks map to null.
 * @param {WebGL2RenderingContext} gl @param {WebGLProgram} program @param {string[]} names
 * @returns {Record<string, WebGLUniformLocation | null>}
 */
export function locate(gl, program, names) {
  /** @type {Record<string, WebGLUniformLocation | null>} */ const out = {};
  for (const n of names) out[n] = gl.getUniformLocation(program, n);
  return out;
}

/**
 * Set the uniforms of `schema` that the program has (the program must be in use).
 * @param {WebGL2RenderingContext} gl @param {Record<string, WebGLUniformLocation | null>} locs
 * @param {UniformSchema} schema @param {Record<string, any>} values typed arrays by name
 */
export function applyUniforms(gl, locs, schema, values) {
  for (const [n, t] of Object.entries(schema)) {
    const loc = locs[n];
    if (!loc) continue;
    const v = values[n];
    if (t === 'i4') gl.uniform4iv(loc, v);
    else if (t === 'f4') gl.uniform4fv(loc, v);
    else gl.uniformMatrix4fv(loc, false, v);
  }
}
