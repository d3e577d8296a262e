// Render targets: a texture with a framebuffer around it, and the set of targets a pass
// reallocates together when the viewport changes.

import { storageTexture } from './textures.js';

/**
 * A framebuffer with `tex` as colour attachment 0.
 * @param {WebGL2RenderingContext} gl @param {import('./tracker.js').Tracker} tracker @param {WebGLTexture} tex
 */
export function targetFor(gl, tracker, tex) {
  const fb = tracker.framebuffer();
  gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  return fb;
}

/**
 * @typedef {{tex: WebGLTexture, fb: WebGLFramebuffer | null, w: number, h: number, layout: Int32Array}} Target
 */

/**
 * The render targets of a pass (texture + framebuffer each), reallocated together on resize.
 * @param {WebGL2RenderingContext} gl @param {import('./tracker.js').Tracker} tracker
 */
export function targetSet(gl, tracker) {
  /** @type {Target[]} */ let list = [];
  return {
    get list() { return list; },
    /**
     * @param {number} internalFormat @param {number} width @param {number} height
     * @param {ArrayLike<number>} layout the pass's layout uniform for this target @param {boolean} [renderable]
     */
    add(internalFormat, width, height, layout, renderable = true) {
      const tex = storageTexture(gl, tracker, internalFormat, width, height);
      const t = { tex, fb: renderable ? targetFor(gl, tracker, tex) : null, w: width, h: height, layout: Int32Array.from(layout) };
      list.push(t);
      return t;
    },
    release() {
      for (const t of list) { tracker.release(t.fb); tracker.release(t.tex); }
      list = [];
    },
  };
}
