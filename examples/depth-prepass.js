// Depth-aware culling with a depth pre-pass: the opaque block is drawn depth-only first
// (cl.depthPrepass, into the module's own depth texture), update() reduces that depth to a
// range per tile on the GPU and culls every light whose volume misses it ('range': only opaque
// surfaces are shaded here). The forward program comes from cl.createForwardProgram: a variant
// without the spot code and the overflow walk whenever the frame needs neither.
import * as twgl from 'twgl.js';
import { createClusteredLighting } from 'webgl-clustered-lights';
import { DEPTH_FS, SCENE_VS, cityBlock, drawDepth, drawMesh, fullWindowCanvas, orbit, run, sceneFS } from './shared.js';

const { canvas, gl } = fullWindowCanvas();
const cl = createClusteredLighting(gl, { maxLights: 2048, depthCulling: 'range' });

cl.setLights(Array.from({ length: 2048 }, () => ({
  position: [Math.random() * 40 - 20, 0.3 + 2 * Math.random(), Math.random() * 40 - 20],
  color: [Math.random(), Math.random(), Math.random()], intensity: 2, range: 4,
})));

/** @type {ReturnType<typeof cl.createForwardProgram>} */ let forward;
let depthOnly, block;
function createObjects() {
  forward = cl.createForwardProgram(SCENE_VS, sceneFS('#include "clustered"'), { name: 'block' });
  depthOnly = twgl.createProgramInfo(gl, [SCENE_VS, DEPTH_FS]);
  block = twgl.createBufferInfoFromArrays(gl, cityBlock());
}
createObjects();
cl.onRestored(createObjects); // the forward variants and the depth program died with the context

run(canvas, gl, (w, h, t) => {
  const cam = orbit(0.05 * t, w / h, { radius: 26, height: 6 });
  cl.resize(w, h);
  // Your opaque geometry, depth only; your GL state is given back.
  const depth = cl.depthPrepass(() => drawDepth(gl, depthOnly, block, cam.viewProj));
  cl.update({ view: cam.view, projection: cam.projection, depth });
  drawMesh(gl, forward.programInfo, block, cl, cam); // .programInfo: the leanest variant for this frame
});
