// GPU-resident lights: a transform feedback "particle" pass moves every light on the GPU and
// writes a buffer in the light store layout (LIGHT_FLOATS per light); cl.useGpuLights({ buffer })
// copies it into the store GPU-side. The frame loop then does no per-light CPU work at all:
// one uniform and one draw here, whatever the light count.

import * as twgl from 'twgl.js';
import { LIGHT_FLOATS } from 'webgl-clustered-lights';
import { MOTION_FLOATS, MOTION_GLSL } from './motion.js';
import DISCARD_FS from './glsl/discard.frag?raw';
import VS from './glsl/gpuLights.vert?raw';

const IN_FLOATS = LIGHT_FLOATS + MOTION_FLOATS; // per light: the packed light at t = 0, then its motion

/** @param {WebGL2RenderingContext} gl */
export function createGpuLights(gl) {
  const programInfo = twgl.createProgramInfo(gl, [VS.replace('//MOTION', MOTION_GLSL), DISCARD_FS], {
    transformFeedbackVaryings: ['o0', 'o1', 'o2'], transformFeedbackMode: gl.INTERLEAVED_ATTRIBS,
    errorCallback: (msg) => { throw new Error(`GPU lights shader (playground/glsl/gpuLights.vert): ${msg}`); },
  });
  const program = programInfo.program;
  const input = gl.createBuffer(), output = gl.createBuffer();
  const vao = gl.createVertexArray(), tf = gl.createTransformFeedback();
  gl.bindVertexArray(vao);
  gl.bindBuffer(gl.ARRAY_BUFFER, input);
  ['aPosRange', 'aColour', 'aDirInner', 'aMotion'].forEach((name, k) => {
    const loc = gl.getAttribLocation(program, name);
    gl.enableVertexAttribArray(loc);
    gl.vertexAttribPointer(loc, 4, gl.FLOAT, false, IN_FLOATS * 4, k * 16);
  });
  gl.bindVertexArray(null);
  gl.bindBuffer(gl.ARRAY_BUFFER, null);
  const uTime = gl.getUniformLocation(program, 'uTime');
  let count = 0;

  return {
    /** The buffer cl.useGpuLights reads (LIGHT_FLOATS per light). */
    get buffer() { return output; },
    get count() { return count; },

    /**
     * Upload the lights at t = 0 and their motion (done when the settings change, not per frame).
     * @param {import('./lights.js').LightSet} L
     */
    setLights(L) {
      count = L.count;
      const data = new Float32Array(Math.max(1, count) * IN_FLOATS);
      for (let i = 0; i < count; i++) {
        data.set(L.base.subarray(i * LIGHT_FLOATS, (i + 1) * LIGHT_FLOATS), i * IN_FLOATS);
        data.set(L.motion.subarray(i * MOTION_FLOATS, (i + 1) * MOTION_FLOATS), i * IN_FLOATS + LIGHT_FLOATS);
      }
      gl.bindBuffer(gl.ARRAY_BUFFER, input);
      gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
      gl.bindBuffer(gl.ARRAY_BUFFER, output);
      gl.bufferData(gl.ARRAY_BUFFER, Math.max(1, count) * 48, gl.DYNAMIC_COPY);
      gl.bindBuffer(gl.ARRAY_BUFFER, null);
    },

    /** Move every light to time t, on the GPU. @param {number} t */
    run(t) {
      if (!count) return;
      gl.useProgram(program);
      gl.uniform1f(uTime, t);
      gl.bindVertexArray(vao);
      gl.enable(gl.RASTERIZER_DISCARD);
      gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, tf);
      gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, output);
      gl.beginTransformFeedback(gl.POINTS);
      gl.drawArrays(gl.POINTS, 0, count);
      gl.endTransformFeedback();
      // Unbind: a buffer bound for transform feedback cannot be read by the store copy.
      gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, null);
      gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, null);
      gl.disable(gl.RASTERIZER_DISCARD);
      gl.bindVertexArray(null);
    },

    dispose() {
      gl.deleteProgram(program);
      gl.deleteBuffer(input); gl.deleteBuffer(output);
      gl.deleteVertexArray(vao); gl.deleteTransformFeedback(tf);
    },
  };
}
