// Pass lightBounds: one vertex per light, transform feedback with the rasterizer off. Writes each
// light's bounds record (view-space sphere, tile rectangle, slice range, cone) into a buffer, then
// copies the buffer GPU-side into an RGBA32F texture that the later passes fetch from.

import { copyBufferToTexture } from '../gl/copy.js';
import { feedbackTarget, withFeedback } from '../gl/feedback.js';
import { buildProgram } from '../gl/program.js';
import { bindTextures, storageTexture } from '../gl/textures.js';
import { applyFrame, frameLocations } from './frame.js';
import { BOUNDS_FLOATS, BOUNDS_PER_ROW, BOUNDS_RECORD, BOUNDS_TEXELS } from './layout.js';

/** The vertex shader's outputs, one per record texel in BOUNDS_RECORD order: bSphere, bRect, ... */
const VARYINGS = BOUNDS_RECORD.map((n) => `b${n[0].toUpperCase()}${n.slice(1)}`);

/**
 * @param {WebGL2RenderingContext} gl @param {import('./frame.js').PassContext & {maxLights: number}} ctx
 */
export function createLightBoundsPass(gl, ctx) {
  const { tracker } = ctx;
  const rows = Math.ceil(ctx.maxLights / BOUNDS_PER_ROW);
  const program = buildProgram(gl, tracker, {
    pass: 'lightBounds', vert: 'lightBounds.vert', frag: 'discard.frag', sources: ctx.sources, defines: ctx.defines, varyings: VARYINGS,
  });
  const locs = frameLocations(gl, program, ['clLights']);
  const vao = tracker.vertexArray();
  const target = feedbackTarget(gl, tracker, rows * BOUNDS_PER_ROW * BOUNDS_FLOATS * 4);
  const texture = storageTexture(gl, tracker, gl.RGBA32F, BOUNDS_TEXELS * BOUNDS_PER_ROW, rows);

  return {
    /** bounds records (glsl/boundsRecord.glsl) */
    texture,
    /** the transform feedback buffer behind `texture` */
    buffer: target.buffer,
    /** Nothing here depends on the viewport. */
    resize() {},
    /**
     * @param {import('../glsl/frameUniforms.js').FrameUniforms} u
     * @param {WebGLTexture} lights the light store this frame @param {number} count
     */
    run(u, lights, count) {
      gl.useProgram(program);
      applyFrame(gl, locs, u);
      bindTextures(gl, [[locs.clLights, lights]]);
      gl.bindVertexArray(vao);
      withFeedback(gl, target, () => gl.drawArrays(gl.POINTS, 0, count));
      gl.bindVertexArray(null);
      copyBufferToTexture(gl, target.buffer, texture, BOUNDS_TEXELS * BOUNDS_PER_ROW, Math.ceil(count / BOUNDS_PER_ROW), gl.RGBA, gl.FLOAT);
    },
    dispose() {
      for (const o of [program, vao, target.buffer, target.tf, texture]) tracker.release(o);
    },
  };
}
