// The frame uniforms (glsl/frameUniforms.js) on a pass's program: look them up once, set them
// every run. Shared by every pass and by the forward chunk's binder (src/chunk.js).

import { applyUniforms, locate } from '../gl/uniforms.js';
import { FRAME_UNIFORMS } from '../glsl/frameUniforms.js';

/**
 * What every pass is made with.
 * @typedef {object} PassContext
 * @property {import('../gl/tracker.js').Tracker} tracker every GL object goes through it
 * @property {Record<string, string>} sources all GLSL by name (glsl/manifest.js)
 * @property {Record<string, string | number | boolean>} defines the layout facts and switches (passes/layout.js)
 */

/**
 * Locations of the frame uniforms and of `extra` names in a program.
 * @param {WebGL2RenderingContext} gl @param {WebGLProgram} program @param {string[]} [extra]
 */
export function frameLocations(gl, program, extra = []) {
  return locate(gl, program, [...Object.keys(FRAME_UNIFORMS), ...extra]);
}

/**
 * Set the frame uniforms the program declares (program in use).
 * @param {WebGL2RenderingContext} gl @param {Record<string, WebGLUniformLocation | null>} locs
 * @param {import('../glsl/frameUniforms.js').FrameUniforms} u
 */
export function applyFrame(gl, locs, u) {
  applyUniforms(gl, locs, FRAME_UNIFORMS, u);
}
