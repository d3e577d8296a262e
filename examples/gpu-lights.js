// Lights that live on the GPU: a fountain of 4,096 sparks, each a point light, moved by a
// transform-feedback particle pass that writes the light store layout (LIGHT_FLOATS floats per
// light: position and range, colour times intensity and the point mark, then direction and the
// inner cone, unused for points). cl.useGpuLights({ buffer, count }) copies that buffer into the
// store on the GPU every update(): the CPU does no work per light, and nothing is read back.
import * as twgl from 'twgl.js';
import { LIGHT_FLOATS, POINT_MARK, createClusteredLighting } from 'webgl-clustered-lights';
import { DEPTH_FS, SCENE_VS, cityBlock, drawMesh, fullWindowCanvas, orbit, run, sceneFS } from './shared.js';

const COUNT = 4096;
const { canvas, gl } = fullWindowCanvas();
const cl = createClusteredLighting(gl, { maxLights: COUNT });

// A spark's path is a function of its seed and the time: launched from the centre every `life`
// seconds at its own phase, it flies a parabola and fades out. One vertex per spark; its three
// outputs are captured interleaved, which is exactly one light of the store layout.
const PARTICLES_VS = `#version 300 es
in vec4 aSeed; // launch direction angle, speed, phase in [0, 1), hue
uniform float uTime;
out vec4 oPosRange;
out vec4 oRadiance;
out vec4 oDirection;
void main() {
  float life = 3.0, age = fract(uTime / life + aSeed.z) * life;
  vec3 v = vec3(cos(aSeed.x) * 0.6, 1.0, sin(aSeed.x) * 0.6) * aSeed.y;
  vec3 p = vec3(0.0, 0.5, 0.0) + v * age + vec3(0.0, -4.9, 0.0) * age * age;
  p.y = abs(p.y); // sparks bounce off the floor
  vec3 colour = 0.5 + 0.5 * cos(6.2832 * (aSeed.w + vec3(0.0, 0.33, 0.67)));
  oPosRange = vec4(p, 2.5);
  oRadiance = vec4(colour * 1.5 * (1.0 - age / life), ${POINT_MARK.toFixed(1)});
  oDirection = vec4(0.0, -1.0, 0.0, ${POINT_MARK.toFixed(1)});
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}`;

/** @type {{program: twgl.ProgramInfo, seeds: twgl.BufferInfo, lights: WebGLBuffer, feedback: WebGLTransformFeedback}} */ let sparks;
let programInfo, block;
function createObjects() {
  programInfo = twgl.createProgramInfo(gl, [SCENE_VS, sceneFS(cl.glsl)]);
  block = twgl.createBufferInfoFromArrays(gl, cityBlock({ boxes: 4 })); // a plaza round the fountain
  const seeds = new Float32Array(4 * COUNT);
  for (let i = 0; i < COUNT; i++) seeds.set([Math.random() * 6.2832, 6 + 3 * Math.random(), Math.random(), Math.random()], 4 * i);
  const lights = /** @type {WebGLBuffer} */ (gl.createBuffer());
  gl.bindBuffer(gl.ARRAY_BUFFER, lights);
  gl.bufferData(gl.ARRAY_BUFFER, COUNT * LIGHT_FLOATS * 4, gl.DYNAMIC_COPY);
  gl.bindBuffer(gl.ARRAY_BUFFER, null);
  sparks = {
    program: twgl.createProgramInfo(gl, [PARTICLES_VS, DEPTH_FS], { transformFeedbackVaryings: ['oPosRange', 'oRadiance', 'oDirection'], transformFeedbackMode: gl.INTERLEAVED_ATTRIBS }),
    seeds: twgl.createBufferInfoFromArrays(gl, { aSeed: { numComponents: 4, data: seeds } }),
    lights, feedback: /** @type {WebGLTransformFeedback} */ (gl.createTransformFeedback()),
  };
  cl.useGpuLights({ buffer: lights, count: COUNT }); // a new buffer after a restore: hand it over again
}
createObjects();
cl.onRestored(createObjects);

/** Move every spark to time t: one draw of COUNT points, no fragment runs. @param {number} t */
function moveSparks(t) {
  gl.useProgram(sparks.program.program);
  twgl.setBuffersAndAttributes(gl, sparks.program, sparks.seeds);
  twgl.setUniforms(sparks.program, { uTime: t });
  gl.enable(gl.RASTERIZER_DISCARD);
  gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, sparks.feedback);
  gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, sparks.lights);
  gl.beginTransformFeedback(gl.POINTS);
  gl.drawArrays(gl.POINTS, 0, COUNT);
  gl.endTransformFeedback();
  gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, null); // the store copy reads the buffer: unbind it here
  gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, null);
  gl.disable(gl.RASTERIZER_DISCARD);
}

run(canvas, gl, (w, h, t) => {
  const cam = orbit(0.1 * t, w / h, { radius: 24, height: 10 });
  moveSparks(t);
  cl.resize(w, h);
  cl.update({ view: cam.view, projection: cam.projection }); // copies the sparks into the store, then culls them: all on the GPU
  drawMesh(gl, programInfo, block, cl, cam, { albedo: [0.6, 0.6, 0.6, 1], roughness: 0.4 });
});
