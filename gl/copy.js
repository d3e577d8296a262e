// GPU-side copies from a buffer into a texture (PIXEL_UNPACK_BUFFER): how transform feedback
// output and GPU-resident lights become textures without a trip through the CPU.

/**
 * Copy width x height texels of a buffer (from byte `offset`) into a texture at (x, y).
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
