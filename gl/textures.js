// Textures the passes read with texelFetch, and their binding to texture units.

import { UNITS } from './state.js';

/**
 * An RGBA/R texture with immutable storage, NEAREST filtering and clamp, for texelFetch.
 * @param {WebGL2RenderingContext} gl @param {import('./tracker.js').Tracker} tracker
 * @param {number} internalFormat @param {number} width @param {number} height
 */
export function storageTexture(gl, tracker, internalFormat, width, height) {
  const t = tracker.texture();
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
 * Bind textures to units 0.. in order and point sampler uniforms at them. Only units
 * 0..UNITS-1 are saved and restored around update() (state.js), so more is an error.
 * @param {WebGL2RenderingContext} gl
 * @param {[WebGLUniformLocation | null, WebGLTexture | null][]} pairs
 */
export function bindTextures(gl, pairs) {
  if (pairs.length > UNITS) throw new RangeError(`bindTextures: ${pairs.length} textures, must be at most ${UNITS} (the units update() saves and restores)`);
  pairs.forEach(([loc, tex], u) => {
    gl.activeTexture(gl.TEXTURE0 + u);
    gl.bindTexture(gl.TEXTURE_2D, tex);
    gl.uniform1i(loc, u);
  });
}
