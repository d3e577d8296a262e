// Context loss at the API (issue 13, item 1): while the context is lost every call that would
// reach the GPU is a no-op that throws nothing, whatever the lost canvas makes the application
// pass (a 0 x 0 size, a projection of aspect 0/0); the CPU side keeps working; onRestored
// listeners run once per restore, after the module has rebuilt itself, in the order added, and
// can be removed. The frame drawn in the first listener equals the frame before the loss.
import { expect, test } from 'vitest';
import { mat4 } from 'gl-matrix';
import { createClusteredLighting } from '../src/index.js';
import { plazaLights, plazaMesh } from '../scenes/plaza.js';
import { createSceneRenderer } from '../scenes/renderer.js';
import { camera, compareImages, makeContext, renderPixels } from './helpers/gpu.js';

const W = 64, H = 48;
const cam = camera({ eye: [0, 12, 40], target: [0, 0, 0], aspect: W / H });
const until = (target, name) => new Promise((r) => target.addEventListener(name, r, { once: true }));

test('while lost, GPU calls are no-ops that throw nothing; on restore the listeners run once, after the rebuild, in order', async () => {
  const { gl, canvas } = makeContext(W, H);
  const cl = createClusteredLighting(gl, { maxLights: 1024, depthCulling: 'behind', checkErrors: true });
  cl.setLights(plazaLights(1024));
  cl.resize(W, H);
  let r = createSceneRenderer(gl, cl, plazaMesh());
  const depth = cl.depthPrepass(r.drawDepth(cam.viewProj));
  cl.update({ view: cam.view, projection: cam.projection, depth });
  const before = renderPixels(gl, r, { viewProj: cam.viewProj, eye: cam.eye });
  const live = cl.info.liveObjects, grid = cl.info.grid;
  /** @type {string[]} */ const calls = [];
  /** @type {Uint8Array | null} */ let inListener = null;
  cl.onRestored(() => {
    const lostThen = cl.contextLost;
    r = createSceneRenderer(gl, cl, plazaMesh()); // the application's own objects, rebuilt
    const d = cl.depthPrepass(r.drawDepth(cam.viewProj));
    cl.update({ view: cam.view, projection: cam.projection, depth: d });
    inListener = renderPixels(gl, r, { viewProj: cam.viewProj, eye: cam.eye });
    calls.push(`first: lost=${lostThen} live=${cl.info.liveObjects === live}`); // every object of the module is back
  });
  const remove = cl.onRestored(() => calls.push('removed'));
  cl.onRestored(() => calls.push('third'));
  remove();
  expect(() => cl.onRestored(/** @type {any} */ ('later'))).toThrow('onRestored listener=string, must be a function');

  const ext = gl.getExtension('WEBGL_lose_context');
  const lost = until(canvas, 'webglcontextlost');
  ext.loseContext();
  await lost;
  expect(cl.contextLost).toBe(true);
  // What a frame loop computes from the lost canvas: a 0 x 0 size, a projection of aspect 0/0.
  const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
  expect([w, h]).toEqual([0, 0]);
  const nanProjection = mat4.perspective(mat4.create(), 1, w / h, 0.1, 100);
  const buffer = gl.createBuffer(); // null on a lost context
  for (const [what, call] of [
    ['resize(0, 0)', () => cl.resize(w, h)],
    ['resize(NaN, -1)', () => cl.resize(NaN, -1)],
    ['update, projection of aspect 0/0', () => cl.update({ view: cam.view, projection: nanProjection })],
    ['update', () => cl.update({ view: cam.view, projection: cam.projection, depth })],
    ['setUniforms', () => cl.setUniforms(r.programInfo)],
    ['bindUniforms', () => expect(cl.bindUniforms(r.programInfo.program, 2)).toBe(2 + cl.textureUniforms.length)],
    ['uniforms', () => cl.uniforms],
    ['depthPrepass', () => expect(cl.depthPrepass(() => { throw new Error('not called while lost'); })).toBeNull()],
    ['useGpuLights', () => cl.useGpuLights({ buffer, count: 10 })],
    ['createProgram', () => cl.createProgram('#version 300 es\nvoid main() {}', '#version 300 es\nprecision highp float;\n#include "clustered"\nout vec4 o;\nvoid main() { o = vec4(1.0); }')],
    ['setLights (CPU side)', () => cl.setLights(plazaLights(1024))],
    ['glsl, info, features', () => [cl.glsl, cl.info, cl.features]],
  ]) {
    expect(call, what).not.toThrow();
  }
  expect(() => cl.setLight(0, { position: [0, 0, 0], range: -1 })).toThrow(RangeError); // the CPU side still checks
  expect(calls).toEqual([]);

  await new Promise((r) => setTimeout(r, 0)); // restoring is allowed only once the loss event has been dispatched
  const restored = until(canvas, 'webglcontextrestored');
  ext.restoreContext();
  await restored;
  expect(calls).toEqual(['first: lost=false live=true', 'third']);
  expect(compareImages(inListener, before).diffPixels).toBe(0);
  expect(compareImages(inListener, before).litFraction).toBeGreaterThan(0.3);
  expect(cl.info.grid).toEqual(grid); // the size from before the loss, not the lost canvas's 0 x 0
  expect(gl.getError()).toBe(gl.NO_ERROR);
  r.dispose(); cl.dispose();
});
