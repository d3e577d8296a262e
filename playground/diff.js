// The difference view: the selected mode and its reference are drawn into two RGBA8 targets
// (the same frame, the same lists) and composited; the differing pixels are also counted on the
// CPU from an asynchronous readback (pixel pack buffers + fence, polled, never waited for).

import * as twgl from 'twgl.js';
import { program } from './render.js';
import DIFF_FS from './glsl/diff.frag?raw';
import FULLSCREEN_VS from './glsl/fullscreen.vert?raw';

/** @param {WebGL2RenderingContext} gl */
export function createDiff(gl) {
  const composite = program(gl, 'difference (playground/glsl/diff.frag)', [FULLSCREEN_VS, DIFF_FS]);
  const empty = gl.createVertexArray();
  /** @type {twgl.FramebufferInfo[]} */ let targets = [];
  let size = [0, 0];
  /** @type {{sync: WebGLSync, buffers: WebGLBuffer[], w: number, h: number, key: string} | null} */ let pending = null;
  /** @type {{differing: number, pixels: number, maxDiff: number, key: string} | null} */ let result = null;
  let lastKey = '';
  function drop() {
    if (!pending) return;
    pending.buffers.forEach((b) => gl.deleteBuffer(b));
    gl.deleteSync(pending.sync);
    pending = null;
  }
  const ATTACHMENTS = [{ internalFormat: gl.RGBA8, format: gl.RGBA, type: gl.UNSIGNED_BYTE, min: gl.NEAREST, mag: gl.NEAREST }, { format: gl.DEPTH_STENCIL }];

  /** @param {number} w @param {number} h */
  function ensure(w, h) {
    if (size[0] === w && size[1] === h && targets.length) return;
    for (const t of targets) twgl.resizeFramebufferInfo(gl, t, ATTACHMENTS, w, h);
    if (!targets.length) targets = [twgl.createFramebufferInfo(gl, ATTACHMENTS, w, h), twgl.createFramebufferInfo(gl, ATTACHMENTS, w, h)];
    size = [w, h];
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  }

  function poll() {
    if (!pending) return;
    const r = gl.clientWaitSync(pending.sync, 0, 0);
    if (r !== gl.ALREADY_SIGNALED && r !== gl.CONDITION_SATISFIED) return;
    const { w, h, buffers } = pending;
    const px = buffers.map((b) => {
      const out = new Uint8Array(w * h * 4);
      gl.bindBuffer(gl.PIXEL_PACK_BUFFER, b);
      gl.getBufferSubData(gl.PIXEL_PACK_BUFFER, 0, out);
      gl.deleteBuffer(b);
      return out;
    });
    gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
    gl.deleteSync(pending.sync);
    let differing = 0, maxDiff = 0;
    for (let p = 0; p < w * h; p++) {
      let d = 0;
      for (let c = 0; c < 3; c++) d = Math.max(d, Math.abs(px[0][4 * p + c] - px[1][4 * p + c]));
      if (d) differing++;
      if (d > maxDiff) maxDiff = d;
    }
    result = { differing, pixels: w * h, maxDiff, key: pending.key };
    pending = null;
  }

  return {
    /** Latest count of differing pixels (current: of the image now on screen), or null before the first. */
    get result() { return result && { differing: result.differing, pixels: result.pixels, maxDiff: result.maxDiff, current: result.key === lastKey }; },

    /**
     * Draw `drawA` into target A and `drawB` into target B (each gets a bound, cleared target),
     * composite into the canvas, and start a readback unless one is in flight (or `count` is false).
     * A new `key` (what the image depends on) drops the count of the previous image.
     * @param {number} w @param {number} h @param {(i: number) => void} drawInto @param {boolean} count @param {string} key
     */
    render(w, h, drawInto, count, key) {
      ensure(w, h);
      poll();
      lastKey = key;
      targets.forEach((t, i) => { twgl.bindFramebufferInfo(gl, t); drawInto(i); });
      if (count && !pending) {
        const buffers = targets.map((t) => {
          const b = /** @type {WebGLBuffer} */ (gl.createBuffer());
          gl.bindBuffer(gl.PIXEL_PACK_BUFFER, b);
          gl.bufferData(gl.PIXEL_PACK_BUFFER, w * h * 4, gl.STREAM_READ);
          gl.bindFramebuffer(gl.READ_FRAMEBUFFER, t.framebuffer);
          gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, 0);
          return b;
        });
        gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
        pending = { sync: /** @type {WebGLSync} */ (gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0)), buffers, w, h, key };
      }
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      gl.viewport(0, 0, w, h);
      gl.useProgram(composite.program);
      twgl.setUniforms(composite, { uA: targets[0].attachments[0], uB: targets[1].attachments[0], uGain: 8 });
      gl.bindVertexArray(empty);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
      gl.bindVertexArray(null);
    },

    /** Poll the readback without drawing (the frame loop calls this every frame). */
    poll,

    dispose() {
      for (const t of targets) {
        gl.deleteFramebuffer(t.framebuffer);
        for (const a of t.attachments) (a instanceof WebGLTexture ? gl.deleteTexture(a) : gl.deleteRenderbuffer(a));
      }
      targets = [];
      drop();
      gl.deleteProgram(composite.program);
      gl.deleteVertexArray(empty);
    },
  };
}
