// Pass depthBounds (depth-aware culling): reduce the application's depth texture to per-tile
// view-depth ranges (one fragment per tile), then those to the scene's visible range and the
// slicing for it (one fragment). Both land in RGBA32UI targets as float bits, since integer
// render targets need no extension; nothing is read back. Disabled, it keeps 1x1 placeholders.

import { buildProgram } from '../src/gl/program.js';
import { applyFrame, locate, targetSet } from '../src/gl/uniforms.js';

/**
 * The depth input of one frame, checked by src/frame.js.
 * @typedef {{texture: WebGLTexture, clearDepth: number, zeroToOne: boolean}} DepthInput
 */

/**
 * @param {WebGL2RenderingContext} gl
 * @param {import('./lightBounds.js').PassContext & {enabled: boolean}} ctx
 */
export function createDepthBoundsPass(gl, ctx) {
  const { res } = ctx;
  /** @param {string} frag */
  const build = (frag) => buildProgram(gl, res, { pass: 'depthBounds', vert: 'fullscreen.vert', frag, sources: ctx.sources, defines: ctx.defines });
  const programs = ctx.enabled ? [build('depthTiles.frag'), build('depthSlicing.frag')] : [];
  const locs = programs.map((p) => locate(gl, p, ['clDepth', 'clDepthParams', 'clDepthValid', 'clTileDepthIn']));
  const vao = res.vertexArray();
  const targets = targetSet(gl, res);

  return {
    get tileDepth() { return targets.list[0].tex; },
    get slicing() { return targets.list[1].tex; },
    /** framebuffers of the two targets, for debug readback */
    get framebuffers() { return targets.list.map((t) => t.fb); },
    /** @param {import('../src/layout.js').Layout} L */
    resize(L) {
      targets.release();
      targets.add(gl.RGBA32UI, ctx.enabled ? L.tilesX : 1, ctx.enabled ? L.tilesY : 1, [0, 0, 0, 0], ctx.enabled);
      targets.add(gl.RGBA32UI, 1, 1, [0, 0, 0, 0], ctx.enabled);
    },
    /**
     * @param {import('../src/gl/uniforms.js').FrameUniforms} u @param {DepthInput | null} depth
     * @param {ArrayLike<number>} projection the frame's projection (P22, P23 turn depth into view depth)
     */
    run(u, depth, projection) {
      if (!ctx.enabled) return;
      gl.bindVertexArray(vao);
      targets.list.forEach((t, k) => {
        gl.bindFramebuffer(gl.FRAMEBUFFER, t.fb);
        gl.viewport(0, 0, t.w, t.h);
        gl.useProgram(programs[k]);
        applyFrame(gl, locs[k], u);
        gl.uniform1i(locs[k].clDepthValid, depth ? 1 : 0);
        gl.activeTexture(gl.TEXTURE0);
        if (k === 0) {
          gl.bindTexture(gl.TEXTURE_2D, depth ? depth.texture : null);
          gl.uniform1i(locs[k].clDepth, 0);
          const w = -projection[11]; // clip w = -w*z: normalise like projectionParams() does
          gl.uniform4f(locs[k].clDepthParams, projection[10] / w, projection[14] / w, depth ? depth.clearDepth : 1, depth && depth.zeroToOne ? 1 : 0);
        } else {
          gl.bindTexture(gl.TEXTURE_2D, targets.list[0].tex);
          gl.uniform1i(locs[k].clTileDepthIn, 0);
        }
        gl.drawArrays(gl.TRIANGLES, 0, 3);
      });
      gl.bindTexture(gl.TEXTURE_2D, null);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      gl.bindVertexArray(null);
    },
    dispose() {
      targets.release();
      for (const o of [...programs, vao]) res.release(o);
    },
  };
}
