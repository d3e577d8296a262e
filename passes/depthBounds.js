// Pass depthBounds (depth-aware culling): reduce the application's depth texture to per-tile
// view-depth ranges (one fragment per tile), then those to the scene's visible range and the
// slicing for it (one fragment). Both land in RGBA32UI targets as float bits, since integer
// render targets need no extension; nothing is read back. Disabled, it keeps 1x1 placeholders.

import { buildProgram } from '../gl/program.js';
import { targetSet } from '../gl/targets.js';
import { applyFrame, frameLocations } from './frame.js';

/**
 * The depth input of one frame, checked by src/frame.js.
 * @typedef {{texture: WebGLTexture, clearDepth: number, zeroToOne: boolean}} DepthInput
 */

/**
 * @param {WebGL2RenderingContext} gl
 * @param {import('./frame.js').PassContext & {enabled: boolean}} ctx
 */
export function createDepthBoundsPass(gl, ctx) {
  const { tracker } = ctx;
  /** @param {string} frag */
  const build = (frag) => buildProgram(gl, tracker, { pass: 'depthBounds', vert: 'fullscreen.vert', frag, sources: ctx.sources, defines: ctx.defines });
  const programs = ctx.enabled ? [build('depthTiles.frag'), build('depthSlicing.frag')] : [];
  const locs = programs.map((p) => frameLocations(gl, p, ['clDepth', 'clDepthParams', 'clDepthValid', 'clTileDepthIn']));
  const vao = tracker.vertexArray();
  const targets = targetSet(gl, tracker);

  return {
    /** per-tile depth ranges (glsl/depth.glsl) */
    get tileDepth() { return targets.list[0].tex; },
    /** the slicing the GPU chose, a 1x1 texture (read by clSlicingNow() in glsl/grid.glsl) */
    get slicingTexture() { return targets.list[1].tex; },
    /** framebuffers of the two targets, for debug readback */
    get framebuffers() { return targets.list.map((t) => t.fb); },
    /** @param {import('./layout.js').Layout} layout */
    resize(layout) {
      targets.release();
      targets.add(gl.RGBA32UI, ctx.enabled ? layout.tilesX : 1, ctx.enabled ? layout.tilesY : 1, [0, 0, 0, 0], ctx.enabled);
      targets.add(gl.RGBA32UI, 1, 1, [0, 0, 0, 0], ctx.enabled);
    },
    /**
     * @param {import('../glsl/frameUniforms.js').FrameUniforms} u the frame (its clProjZ turns depth into view depth)
     * @param {DepthInput | null} depth
     */
    run(u, depth) {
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
          gl.uniform4f(locs[k].clDepthParams, depth ? depth.clearDepth : 1, depth && depth.zeroToOne ? 1 : 0, 0, 0);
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
      for (const o of [...programs, vao]) tracker.release(o);
    },
  };
}
