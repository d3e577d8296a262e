// The depth pre-pass the module can run for depth-aware culling: a depth texture of the shaded
// viewport's size, cleared and filled by the application's draw callback.
// It asks the GPU process nothing: depth func, depth clear value and depth mask are synchronous
// round trips to read in Chromium and Firefox (0.13-0.32 ms each on an idle context, 1.4 ms for
// the first of a frame in the benchmark), so by default they are not read but left at the values
// the pre-pass drew with (depthMask true; depthFunc LESS and clearDepth 1, or GREATER and 0 when
// reversed), as the colour mask is left all true (gl/state.js). preserveAll reads and restores them.

import { restoreState, saveState } from '../gl/state.js';

/**
 * @param {WebGL2RenderingContext} gl @param {import('../gl/tracker.js').Tracker} tracker
 * @param {() => WebGLTexture | null} probe the texture that finds the active unit (gl/state.js saveState)
 */
export function createDepthPrepass(gl, tracker, probe) {
  /** @type {{tex: WebGLTexture, fb: WebGLFramebuffer, w: number, h: number} | null} */ let target = null;

  /** @param {number} w @param {number} h */
  function ensure(w, h) {
    // (the tracker, not gl.isTexture: a lost context's texture is no longer ours)
    if (target && target.w === w && target.h === h && tracker.owns(target.tex)) return target;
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
     * @param {boolean} preserveAll also read and restore the depth func, clear value and mask (and the colour mask)
     * @returns {Omit<import('../passes/depthBounds.js').DepthInput, 'skipHidden'>}
     */
    run(w, h, draw, reversed, preserveAll) {
      const snap = saveState(gl, preserveAll, probe());
      const depthState = preserveAll ? [gl.getParameter(gl.DEPTH_FUNC), gl.getParameter(gl.DEPTH_CLEAR_VALUE), gl.getParameter(gl.DEPTH_WRITEMASK)] : null;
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
        if (depthState) {
          gl.depthFunc(depthState[0]);
          gl.clearDepth(depthState[1]);
          gl.depthMask(depthState[2]);
        }
      }
    },
  };
}
