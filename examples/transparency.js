// Transparent surfaces: glass panes drawn after the opaque block, sorted back to front and
// blended, shaded by the same chunk from the same cluster lists. Depth-aware culling 'behind'
// culls only lights behind the opaque depth, so the glass in front of it keeps every light it
// needs. update() leaves blendFunc(ONE, ZERO) and colorMask at their GL defaults (reading them
// back costs a GPU round trip in Chromium): set your blending after update(), every frame.
import * as twgl from 'twgl.js';
import { createClusteredLighting } from 'webgl-clustered-lights';
import { DEPTH_FS, SCENE_VS, addBox, cityBlock, drawDepth, drawMesh, fullWindowCanvas, orbit, run, sceneFS } from './shared.js';

const { canvas, gl } = fullWindowCanvas();
const cl = createClusteredLighting(gl, { maxLights: 1024, depthCulling: 'behind' });

cl.setLights(Array.from({ length: 1024 }, () => ({
  position: [Math.random() * 40 - 20, 0.3 + 3 * Math.random(), Math.random() * 40 - 20],
  color: [Math.random(), Math.random(), Math.random()], intensity: 2, range: 4,
})));

// Eight tinted panes of glass, 6 m wide and 4 m tall, standing on a ring across the block.
const panes = Array.from({ length: 8 }, (_, i) => {
  const a = (i / 8) * 2 * Math.PI;
  return { centre: [10 * Math.sin(a), 2, 10 * Math.cos(a)], size: i % 2 ? [6, 4, 0.1] : [0.1, 4, 6], tint: [0.6 + 0.05 * i, 0.9, 1 - 0.05 * i, 0.4] };
});

let programInfo, depthOnly, block, glass;
function createObjects() {
  programInfo = twgl.createProgramInfo(gl, [SCENE_VS, sceneFS(cl.glsl)]);
  depthOnly = twgl.createProgramInfo(gl, [SCENE_VS, DEPTH_FS]);
  block = twgl.createBufferInfoFromArrays(gl, cityBlock());
  glass = panes.map((p) => twgl.createBufferInfoFromArrays(gl, addBox({ position: [], normal: [] }, p.centre, p.size)));
}
createObjects();
cl.onRestored(createObjects);

run(canvas, gl, (w, h, t) => {
  const cam = orbit(0.05 * t, w / h, { radius: 28, height: 8 });
  cl.resize(w, h);
  // The opaque geometry only: glass must not hide what lies behind it.
  const depth = cl.depthPrepass(() => drawDepth(gl, depthOnly, block, cam.viewProj));
  cl.update({ view: cam.view, projection: cam.projection, depth });
  drawMesh(gl, programInfo, block, cl, cam);
  // Glass: blended, depth-tested against the opaque block but not written, farthest first.
  gl.enable(gl.BLEND);
  gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA); // after update(), which reset it
  gl.depthMask(false);
  const far = (/** @type {number[]} */ c) => -Math.hypot(c[0] - cam.eye[0], c[1] - cam.eye[1], c[2] - cam.eye[2]);
  for (const k of panes.map((_, i) => i).sort((a, b) => far(panes[a].centre) - far(panes[b].centre))) {
    drawMesh(gl, programInfo, glass[k], cl, cam, { albedo: panes[k].tint, roughness: 0.1 });
  }
  gl.depthMask(true);
  gl.disable(gl.BLEND);
});
