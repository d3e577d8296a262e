// Pass compact: one vertex per cluster, transform feedback. Each vertex ANDs its tile and slice
// masks, walks the set bits in ascending order, keeps the lights whose sphere (and cone) meet
// the cluster's box, and writes a fixed-size record {count, 16-bit indices} (glsl/records.glsl).
// The buffer is then copied GPU-side into an RGBA32UI texture that the forward shader reads.

import { copyBufferToTexture } from '../gl/copy.js';
import { feedbackTarget, withFeedback } from '../gl/feedback.js';
import { buildProgram } from '../gl/program.js';
import { bindTextures, storageTexture } from '../gl/textures.js';
import { applyFrame, frameLocations } from './frame.js';

/**
 * @param {WebGL2RenderingContext} gl
 * @param {import('./frame.js').PassContext & {recordTexels: number}} ctx
 */
export function createCompactPass(gl, ctx) {
  const { tracker } = ctx;
  const names = Array.from({ length: ctx.recordTexels }, (_, k) => `cr${k}`);
  const program = buildProgram(gl, tracker, {
    pass: 'compact', vert: 'compact.vert', frag: 'discard.frag', sources: ctx.sources, varyings: names,
    defines: {
      ...ctx.defines,
      // One flat uvec4 output per record texel, and their assignment from the local array.
      CL_RECORD_OUTPUTS: names.map((n) => `flat out uvec4 ${n};`).join(' '),
      CL_RECORD_WRITE: names.map((n, k) => `${n} = rec[${k}];`).join(' '),
    },
  });
  const locs = frameLocations(gl, program, ['clTileMask', 'clSliceMask', 'clTileOcc', 'clSliceOcc', 'clBounds', 'clTileDepth', 'clSlicingTex']);
  const vao = tracker.vertexArray();
  /** @type {{buffer: WebGLBuffer, tf: WebGLTransformFeedback} | null} */ let target = null;
  /** @type {WebGLTexture | null} */ let texture = null;
  let width = 0, height = 0;

  function release() {
    if (target) { tracker.release(target.buffer); tracker.release(target.tf); }
    tracker.release(texture);
    target = null; texture = null;
  }

  return {
    get texture() { return texture; },
    get buffer() { return target && target.buffer; },
    /** @param {import('./layout.js').Layout} layout */
    resize(layout) {
      release();
      width = layout.recordWidth; height = layout.recordHeight;
      // Padded to whole rows: the texture copy reads width x height texels.
      target = feedbackTarget(gl, tracker, width * height * 16);
      texture = storageTexture(gl, tracker, gl.RGBA32UI, width, height);
    },
    /**
     * @param {import('../glsl/frameUniforms.js').FrameUniforms} u @param {number} clusters
     * @param {{tileMask: WebGLTexture, sliceMask: WebGLTexture, tileOcc: WebGLTexture, sliceOcc: WebGLTexture, bounds: WebGLTexture,
     *          tileDepth: WebGLTexture, slicingTexture: WebGLTexture}} t
     */
    run(u, clusters, t) {
      gl.useProgram(program);
      applyFrame(gl, locs, u);
      bindTextures(gl, [[locs.clTileMask, t.tileMask], [locs.clSliceMask, t.sliceMask], [locs.clTileOcc, t.tileOcc], [locs.clSliceOcc, t.sliceOcc],
        [locs.clBounds, t.bounds], [locs.clTileDepth, t.tileDepth], [locs.clSlicingTex, t.slicingTexture]]);
      gl.bindVertexArray(vao);
      withFeedback(gl, /** @type {any} */ (target), () => gl.drawArrays(gl.POINTS, 0, clusters));
      gl.bindVertexArray(null);
      const rows = Math.ceil(clusters / u.clRecordLayout[0]);
      copyBufferToTexture(gl, /** @type {any} */ (target).buffer, /** @type {any} */ (texture), width, rows, gl.RGBA_INTEGER, gl.UNSIGNED_INT);
    },
    dispose() {
      release();
      tracker.release(program);
      tracker.release(vao);
    },
  };
}
