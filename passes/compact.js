// Pass compact: one vertex per cluster, transform feedback. Each vertex ANDs its tile and slice
// masks, walks the set bits in ascending order, keeps the lights whose sphere (and cone) meet
// the cluster's box, and writes a fixed-size record {count, 16-bit indices}. The buffer is then
// copied GPU-side into an RGBA32UI texture that the forward shader reads.

import { buildProgram } from '../src/gl/program.js';
import { applyFrame, copyBufferToTexture, feedbackTarget, locate, storageTexture, withFeedback } from '../src/gl/uniforms.js';
import { bindTextures } from '../src/gl/state.js';

/**
 * @param {WebGL2RenderingContext} gl
 * @param {import('./lightBounds.js').PassContext & {recordTexels: number}} ctx
 */
export function createCompactPass(gl, ctx) {
  const { res } = ctx;
  const R = ctx.recordTexels;
  const names = Array.from({ length: R }, (_, k) => `cr${k}`);
  const program = buildProgram(gl, res, {
    pass: 'compact', vert: 'compact.vert', frag: 'discard.frag', sources: ctx.sources, varyings: names,
    defines: {
      ...ctx.defines,
      // One flat uvec4 output per record texel, and their assignment from the local array.
      CL_RECORD_OUTPUTS: names.map((n) => `flat out uvec4 ${n};`).join(' '),
      CL_RECORD_WRITE: names.map((n, k) => `${n} = rec[${k}];`).join(' '),
    },
  });
  const locs = locate(gl, program, ['clTileMask', 'clSliceMask', 'clTileOcc', 'clSliceOcc', 'clBounds', 'clTileDepth', 'clSlicingTex']);
  const vao = res.vertexArray();
  /** @type {{buffer: WebGLBuffer, tf: WebGLTransformFeedback} | null} */ let target = null;
  /** @type {WebGLTexture | null} */ let texture = null;
  let width = 0, height = 0;

  function release() {
    if (target) { res.release(target.buffer); res.release(target.tf); }
    res.release(texture);
    target = null; texture = null;
  }

  return {
    get texture() { return texture; },
    get buffer() { return target && target.buffer; },
    /** @param {import('../src/layout.js').Layout} L */
    resize(L) {
      release();
      width = L.recordWidth; height = L.recordHeight;
      // Padded to whole rows: the texture copy reads width x height texels.
      target = feedbackTarget(gl, res, width * height * 16);
      texture = storageTexture(gl, res, gl.RGBA32UI, width, height);
    },
    /**
     * @param {import('../src/gl/uniforms.js').FrameUniforms} u @param {number} clusters
     * @param {{tileMask: WebGLTexture, sliceMask: WebGLTexture, tileOcc: WebGLTexture, sliceOcc: WebGLTexture, bounds: WebGLTexture,
     *          tileDepth: WebGLTexture, slicing: WebGLTexture}} t
     */
    run(u, clusters, t) {
      gl.useProgram(program);
      applyFrame(gl, locs, u);
      bindTextures(gl, [[locs.clTileMask, t.tileMask], [locs.clSliceMask, t.sliceMask],
        [locs.clTileOcc, t.tileOcc], [locs.clSliceOcc, t.sliceOcc], [locs.clBounds, t.bounds], [locs.clTileDepth, t.tileDepth], [locs.clSlicingTex, t.slicing]]);
      gl.bindVertexArray(vao);
      withFeedback(gl, /** @type {any} */ (target), () => gl.drawArrays(gl.POINTS, 0, clusters));
      gl.bindVertexArray(null);
      const rows = Math.ceil(clusters / u.clRecordLayout[0]);
      copyBufferToTexture(gl, /** @type {any} */ (target).buffer, /** @type {any} */ (texture), width, rows, gl.RGBA_INTEGER, gl.UNSIGNED_INT);
    },
    dispose() {
      release();
      res.release(program);
      res.release(vao);
    },
  };
}
