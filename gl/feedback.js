// Transform feedback into one buffer, with the rasterizer off.

/**
 * A transform feedback object writing into one buffer of `bytes`.
 * @param {WebGL2RenderingContext} gl @param {import('./tracker.js').Tracker} tracker @param {number} bytes
 */
export function feedbackTarget(gl, tracker, bytes) {
  const buffer = tracker.buffer();
  gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, buffer);
  gl.bufferData(gl.TRANSFORM_FEEDBACK_BUFFER, bytes, gl.DYNAMIC_COPY);
  gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, null);
  return { buffer, tf: tracker.transformFeedback() };
}

/**
 * Run `draw` with transform feedback into `target.buffer`, rasterizer off. The buffer is
 * detached again afterwards: WebGL forbids a buffer on a TF binding and another binding at once.
 * @param {WebGL2RenderingContext} gl @param {{buffer: WebGLBuffer, tf: WebGLTransformFeedback}} target @param {() => void} draw
 */
export function withFeedback(gl, target, draw) {
  gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, target.tf);
  gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, target.buffer);
  gl.enable(gl.RASTERIZER_DISCARD);
  gl.beginTransformFeedback(gl.POINTS);
  draw();
  gl.endTransformFeedback();
  gl.disable(gl.RASTERIZER_DISCARD);
  gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, null);
  gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, null);
}
