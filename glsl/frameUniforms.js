// The per-frame uniforms every pass and the forward chunk share: their names and GL types, as
// declared in grid.glsl, masks.glsl, clustered.glsl and compact.vert. src/frame.js fills them
// once per update(); each program sets the ones it declares (gl/uniforms.js applyUniforms).

/** @type {Readonly<Record<string, 'i4' | 'f4' | 'm4'>>} */
export const FRAME_UNIFORMS = Object.freeze({
  clGrid: 'i4', clScreen: 'f4', clSlicing: 'f4', clProj: 'f4', clProjZ: 'f4', clView: 'm4',
  clCounts: 'i4', clMaskLayout: 'i4', clRecordLayout: 'i4', clDepthParams: 'f4',
});

/**
 * @typedef {{clGrid: Int32Array, clScreen: Float32Array, clSlicing: Float32Array, clProj: Float32Array, clProjZ: Float32Array,
 *            clView: Float32Array, clCounts: Int32Array, clMaskLayout: Int32Array, clRecordLayout: Int32Array,
 *            clDepthParams: Float32Array}} FrameUniforms
 */

/** @returns {FrameUniforms} */
export function emptyFrameUniforms() {
  return {
    clGrid: new Int32Array(4), clScreen: new Float32Array(4), clSlicing: new Float32Array(4),
    clProj: new Float32Array(4), clProjZ: new Float32Array(4), clView: new Float32Array(16), clCounts: new Int32Array(4),
    clMaskLayout: new Int32Array(4), clRecordLayout: new Int32Array(4), clDepthParams: new Float32Array(4),
  };
}
