// What the passes that draw one full-screen triangle into each of their render targets share
// (depthBounds, sliceLevels, occupancy, stats; lightRaster uses the shell): the empty vertex
// array (glsl/fullscreen.vert makes the triangle from gl_VertexID), the target set, a draw into
// one target with the frame uniforms, the hand-back of what a draw bound, and the release.

import { targetSet } from '../gl/targets.js';
import { applyFrame } from './frame.js';

/**
 * @param {WebGL2RenderingContext} gl @param {import('../gl/tracker.js').Tracker} tracker
 */
export function passShell(gl, tracker) {
  const vao = tracker.vertexArray();
  const targets = targetSet(gl, tracker);
  return {
    vao,
    targets,
    /**
     * Draw `program` into target k: its framebuffer and viewport, the frame uniforms, then the
     * pass's own inputs (`bind`), then one full-screen triangle.
     * @param {number} k @param {WebGLProgram} program @param {Record<string, WebGLUniformLocation | null>} locs
     * @param {import('../glsl/frameUniforms.js').FrameUniforms} u @param {(t: import('../gl/targets.js').Target) => void} bind
     */
    draw(k, program, locs, u, bind) {
      const t = targets.list[k];
      gl.bindVertexArray(vao);
      gl.bindFramebuffer(gl.FRAMEBUFFER, t.fb);
      gl.viewport(0, 0, t.w, t.h);
      gl.useProgram(program);
      applyFrame(gl, locs, u);
      bind(t);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
    },
    /** Unbind the framebuffer and vertex array a draw bound. */
    end() {
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      gl.bindVertexArray(null);
    },
    /** Release the targets, the vertex array and `objects` (nulls skipped). @param {(object | null)[]} objects */
    dispose(...objects) {
      targets.release();
      for (const o of [vao, ...objects]) if (o) tracker.release(o);
    },
  };
}
