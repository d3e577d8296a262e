// Spot lights: 300 street lamps on a city block, each a glTF (KHR_lights_punctual) spot with
// inner and outer cone half-angles, swinging slowly. Only the lights that change are uploaded,
// here all of them every frame (300 x 48 bytes); the culling tests each cone against each
// cluster, so a lamp lights only what its cone reaches.
import * as twgl from 'twgl.js';
import { createClusteredLighting } from 'webgl-clustered-lights';
import { SCENE_VS, cityBlock, drawMesh, fullWindowCanvas, orbit, run, sceneFS } from './shared.js';

const { canvas, gl } = fullWindowCanvas();
const cl = createClusteredLighting(gl, { maxLights: 512 });

const lamps = Array.from({ length: 300 }, () => ({
  x: Math.random() * 40 - 20, z: Math.random() * 40 - 20, phase: Math.random() * 6.28,
  color: [0.6 + 0.4 * Math.random(), 0.5 + 0.3 * Math.random(), 0.3 * Math.random()],
}));
/** Every lamp at time t: 7 m up, aimed down and swinging by up to 30 degrees. @param {number} t */
const lampsAt = (t) => lamps.map((l) => ({
  type: /** @type {const} */ ('spot'), position: [l.x, 7, l.z], color: l.color, intensity: 60, range: 14,
  direction: [0.5 * Math.sin(0.7 * t + l.phase), -1, 0.5 * Math.cos(0.5 * t + l.phase)],
  innerConeAngle: 0.2, outerConeAngle: 0.4, // radians from the axis: full light inside 11 degrees, none beyond 23
}));

let programInfo, block;
function createObjects() {
  programInfo = twgl.createProgramInfo(gl, [SCENE_VS, sceneFS(cl.glsl)]);
  block = twgl.createBufferInfoFromArrays(gl, cityBlock());
}
createObjects();
cl.onRestored(createObjects); // the context came back: cl has rebuilt itself, rebuild yours

run(canvas, gl, (w, h, t) => {
  const cam = orbit(0.05 * t, w / h);
  cl.setLights(lampsAt(t));
  cl.resize(w, h);
  cl.update({ view: cam.view, projection: cam.projection });
  drawMesh(gl, programInfo, block, cl, cam, { albedo: [0.7, 0.7, 0.75, 1], roughness: 0.5 });
});
