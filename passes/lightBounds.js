// Pass lightBounds: one vertex per light, transform feedback with the rasterizer off. Writes each
// light's bounds record (view-space sphere, tile rectangle, slice range, cone) into a buffer, then
// copies the buffer GPU-side into an RGBA32F texture that the later passes fetch from.

import { BOUNDS_FLOATS, BOUNDS_PER_ROW } from '../src/layout.js';
import { buildProgram } from '../src/gl/program.js';
import { bindTextures } from '../src/gl/state.js';
import { applyFrame, copyBufferToTexture, feedbackTarget, locate, storageTexture, withFeedback } from '../src/gl/uniforms.js';

/**
 * @typedef {object} PassContext
 * @property {import('../src/gl/tracker.js').Tracker} res
 * @property {Record<string, string>} sources
 * @property {Record<string, string | number | boolean>} defines
 */

/**
 * @param {WebGL2RenderingContext} gl @param {PassContext & {maxLights: number}} ctx
 */
export function createLightBoundsPass(gl, ctx) {
  const { res } = ctx;
  const rows = Math.ceil(ctx.maxLights / BOUNDS_PER_ROW);
  const program = buildProgram(gl, res, {
    pass: 'lightBounds', vert: 'lightBounds.vert', frag: 'discard.frag', sources: ctx.sources, defines: ctx.defines,
    varyings: ['bSphere', 'bRect', 'bSlices', 'bApex', 'bAxis'],
  });
  const locs = locate(gl, program, ['clLights', 'clSlicingTex']);
  const vao = res.vertexArray();
  const target = feedbackTarget(gl, res, rows * BOUNDS_PER_ROW * BOUNDS_FLOATS * 4);
  const texture = storageTexture(gl, res, gl.RGBA32F, 5 * BOUNDS_PER_ROW, rows);

  return {
    /** bounds records, 5 texels per light (glsl/boundsRecord.glsl) */
    texture,
    /** the transform feedback buffer behind `texture` */
    buffer: target.buffer,
    /** Nothing here depends on the viewport. */
    resize() {},
    /**
     * @param {import('../src/gl/uniforms.js').FrameUniforms} u
     * @param {WebGLTexture} lightTexture @param {number} count @param {WebGLTexture} slicing (depth culling)
     */
    run(u, lightTexture, count, slicing) {
      gl.useProgram(program);
      applyFrame(gl, locs, u);
      bindTextures(gl, [[locs.clLights, lightTexture], [locs.clSlicingTex, slicing]]);
      gl.bindVertexArray(vao);
      withFeedback(gl, target, () => gl.drawArrays(gl.POINTS, 0, count));
      gl.bindVertexArray(null);
      copyBufferToTexture(gl, target.buffer, texture, 5 * BOUNDS_PER_ROW, Math.ceil(count / BOUNDS_PER_ROW), gl.RGBA, gl.FLOAT);
    },
    dispose() {
      for (const o of [program, vao, target.buffer, target.tf, texture]) res.release(o);
    },
  };
}
