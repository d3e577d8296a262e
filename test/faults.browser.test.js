// Faults: a device without float render targets or float blending, WebGL context loss and
// restore, and an application shader that fails to compile.
import { expect, test } from 'vitest';
import { CapabilityError, ShaderError, StateError, createClusteredLighting } from '../src/index.js';
import { plazaLights, plazaMesh } from '../scenes/plaza.js';
import { createSceneRenderer } from '../scenes/renderer.js';
import { camera, compareImages, makeContext, plazaFrame, renderPixels } from './helpers/gpu.js';

const W = 64, H = 48;
const cam = camera({ eye: [0, 12, 40], target: [0, 0, 0], aspect: W / H });
const CAM = { view: cam.view, projection: cam.projection };

/** The same context, with some extensions hidden from getExtension/getSupportedExtensions. */
function hiding(gl, names) {
  return new Proxy(gl, {
    get(target, prop) {
      if (prop === 'getExtension') return (n) => (names.includes(n) ? null : target.getExtension(n));
      if (prop === 'getSupportedExtensions') return () => target.getSupportedExtensions().filter((n) => !names.includes(n));
      const v = Reflect.get(target, prop, target);
      return typeof v === 'function' ? v.bind(target) : v;
    },
  });
}

test.each([['EXT_float_blend'], ['EXT_color_buffer_float'], ['EXT_color_buffer_float', 'EXT_float_blend']])(
  'without %s the masks fall back to RGBA8 with an identical image', (...hidden) => {
    const { gl } = makeContext(W, H);
    const normal = createClusteredLighting(gl, { maxLights: 4096, maskFormat: 'float', checkErrors: true });
    const degraded = createClusteredLighting(hiding(gl, hidden), { maxLights: 4096, checkErrors: true });
    expect(degraded.maskFormat).toBe('rgba8');
    expect(degraded.info.selfTest.float).toEqual({ ok: false, reason: 'EXT_color_buffer_float or EXT_float_blend is missing' });
    expect(() => createClusteredLighting(hiding(gl, hidden), { maskFormat: 'float' })).toThrow(CapabilityError);
    expect(() => createClusteredLighting(hiding(gl, hidden), { maskFormat: 'float' })).toThrow(/maskFormat="float": the mask self-test failed \(float: EXT_color_buffer_float or EXT_float_blend is missing\); use "rgba8" or "auto"/);
    const images = [normal, degraded].map((cl) => {
      cl.setLights(plazaLights(4096));
      cl.resize(W, H);
      cl.update(CAM);
      const r = createSceneRenderer(gl, cl, plazaMesh());
      const px = renderPixels(gl, r, { viewProj: cam.viewProj, eye: cam.eye });
      r.dispose();
      return px;
    });
    expect(compareImages(images[1], images[0]).diffPixels).toBe(0);
    expect(compareImages(images[1], images[0]).litFraction).toBeGreaterThan(0.3);
    expect(gl.getError()).toBe(gl.NO_ERROR);
    normal.dispose(); degraded.dispose();
  });

const once = (target, name) => new Promise((r) => target.addEventListener(name, r, { once: true }));

test('context loss and restore: every resource is rebuilt and the next frame equals the one before', async () => {
  const { gl, canvas } = makeContext(W, H);
  const cl = createClusteredLighting(gl, { maxLights: 1024, checkErrors: true });
  const first = plazaFrame(gl, cl, cam, W, H), before = first.before;
  let r = first.renderer;
  const liveBefore = cl.info.liveObjects;
  const ext = gl.getExtension('WEBGL_lose_context');
  const lost = once(canvas, 'webglcontextlost');
  ext.loseContext();
  await lost;
  await new Promise((r) => setTimeout(r, 0)); // restoring is allowed only once the loss event has been dispatched
  expect(cl.contextLost).toBe(true);
  expect(() => cl.update(CAM)).not.toThrow(); // a lost frame does nothing
  cl.setLight(0, cl.getLight(0)); // the CPU side keeps working
  await expect(cl.readClusters()).rejects.toThrow(StateError);
  const restored = once(canvas, 'webglcontextrestored');
  ext.restoreContext();
  await restored;
  expect(cl.contextLost).toBe(false);
  expect(cl.info.liveObjects).toBe(liveBefore);
  r = createSceneRenderer(gl, cl, plazaMesh()); // the application rebuilds its own program
  cl.update(CAM);
  const after = renderPixels(gl, r, { viewProj: cam.viewProj, eye: cam.eye });
  expect(compareImages(after, before).diffPixels).toBe(0);
  expect(compareImages(after, before).litFraction).toBeGreaterThan(0.3);
  expect((await cl.readClusters()).stats.lightClusterPairs).toBeGreaterThan(0);
  expect(gl.getError()).toBe(gl.NO_ERROR);
  r.dispose(); cl.dispose();
});

test('an application shader with a typo: the error names the program and file and marks the line', () => {
  const { gl } = makeContext(8, 8);
  const cl = createClusteredLighting(gl, { maxLights: 8 });
  const vs = '#version 300 es\nin vec3 position;\nout vec3 vPos;\nvoid main() { vPos = position; gl_Position = vec4(position, 1.0); }\n';
  const fs = '#version 300 es\nprecision highp float;\n#include "clustered"\nin vec3 vPos;\nout vec4 o;\nvoid main() {\n  ClSurface s = ClSurface(vPos, vec3(0, 1, 0), vec3(0, 0, 1), vec3(1), 0.5, 0.0);\n  o = vec4(clShade(s), 1.0) * brightnes;\n}\n';
  let err;
  try { cl.createProgram(vs, fs, { name: 'myForward' }); } catch (e) { err = e; }
  expect(err).toBeInstanceOf(ShaderError);
  expect(err.pass).toBe('myForward');
  expect(err.file).toBe('myForward.frag');
  expect(err.message).toMatch(/myForward: fragment shader myForward.frag failed to compile at myForward.frag:8: .*brightnes/);
  expect(err.message).toMatch(/>>\s+\d+ myForward.frag:8\s+\|\s+o = vec4\(clShade\(s\), 1.0\) \* brightnes;/);
  // a mistake that breaks the chunk itself is reported in the chunk's file
  let err2;
  try { cl.createProgram(vs, fs.replace('#include "clustered"', '#define clView 1.0\n#include "clustered"').replace(' * brightnes', '')); } catch (e) { err2 = e; }
  expect(err2).toBeInstanceOf(ShaderError);
  expect(['clustered', 'grid', 'lights', 'masks', 'brdf', 'common']).toContain(err2.file);
  // and the fixed shader links
  const ok = cl.createProgram(vs, fs.replace(' * brightnes', ''));
  expect(gl.getProgramParameter(ok, gl.LINK_STATUS)).toBe(true);
  expect(gl.getError()).toBe(gl.NO_ERROR);
  cl.dispose();
});
