// The depth pre-pass the module can run for depth-aware culling: a depth texture of the shaded
// viewport's size, cleared and filled by the application's draw callback.

import { restoreState, saveState } from '../gl/state.js';

/**
 * @param {WebGL2RenderingContext} gl @param {import('../gl/tracker.js').Tracker} tracker
 */
export function createDepthPrepass(gl, tracker) {
  /** @type {{tex: WebGLTexture, fb: WebGLFramebuffer, w: number, h: number} | null} */ let target = null;

  /** @param {number} w @param {number} h */
  function ensure(w, h) {
    if (target && target.w === w && target.h === h && gl.isTexture(target.tex)) return target;
    if (target) { tracker.release(target.fb); tracker.release(target.tex); }
    const tex = tracker.texture();
    gl.bindTexture(gl.TEXTURE_2D, tex);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.DEPTH_COMPONENT24, w, h);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    const fb = tracker.framebuffer();
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.TEXTURE_2D, tex, 0);
    gl.drawBuffers([gl.NONE]);
    gl.readBuffer(gl.NONE);
    target = { tex, fb, w, h };
    return target;
  }

  return {
    /**
     * @param {number} w @param {number} h @param {(gl: WebGL2RenderingContext) => void} draw @param {boolean} reversed
     * @returns {Omit<import('../passes/depthBounds.js').DepthInput, 'skipHidden'>}
     */
    run(w, h, draw, reversed) {
      const snap = saveState(gl);
      const depthFunc = gl.getParameter(gl.DEPTH_FUNC), clear = gl.getParameter(gl.DEPTH_CLEAR_VALUE), mask = gl.getParameter(gl.DEPTH_WRITEMASK);
      try {
        const t = ensure(w, h);
        gl.bindFramebuffer(gl.FRAMEBUFFER, t.fb);
        gl.viewport(0, 0, w, h);
        gl.disable(gl.SCISSOR_TEST);
        gl.depthMask(true);
        gl.clearDepth(reversed ? 0 : 1);
        gl.clear(gl.DEPTH_BUFFER_BIT);
        gl.enable(gl.DEPTH_TEST);
        gl.depthFunc(reversed ? gl.GREATER : gl.LESS);
        gl.colorMask(false, false, false, false);
        draw(gl);
        return { texture: t.tex, clearDepth: reversed ? 0 : 1, zeroToOne: false, bits: 24 }; // DEPTH_COMPONENT24
      } finally {
        restoreState(gl, snap, tracker.released);
        gl.depthFunc(depthFunc);
        gl.clearDepth(clear);
        gl.depthMask(mask);
      }
    },
  };
}
