// Bad input at the API: each call gets a named error stating the bad value and what is allowed,
// and a rejected call changes nothing (the frame rendered after all of them equals the one before).
import { expect, test } from 'vitest';
import { mat4 } from 'gl-matrix';
import { CapabilityError, StateError, createClusteredLighting } from '../src/index.js';
import { plazaLights, plazaMesh } from '../scenes/plaza.js';
import { createSceneRenderer } from '../scenes/renderer.js';
import { camera, compareImages, makeContext, renderPixels } from './helpers/gpu.js';

const W = 48, H = 32;
const cam = camera({ eye: [0, 12, 40], target: [0, 0, 0], aspect: W / H });
const CAM = { view: cam.view, projection: cam.projection };
const P = [0, 1, 0];

/** [description, call, error class, message pattern] */
const BAD = (cl, gl) => [
  ['NaN position', () => cl.setLight(3, { position: [NaN, 0, 0], range: 2 }), RangeError, /light 3.position\[0\]=NaN, must be a finite number/],
  ['Infinity intensity', () => cl.setLight(3, { position: P, range: 2, intensity: Infinity }), RangeError, /light 3.intensity=Infinity, must be a finite number >= 0$/],
  ['NaN colour', () => cl.setLight(3, { position: P, range: 2, color: [1, NaN, 1] }), RangeError, /light 3.color\[1\]=NaN/],
  ['NaN range', () => cl.setLight(3, { position: P, range: NaN }), RangeError, /light 3.range=NaN, must be a finite number > 0$/],
  ['NaN spot direction', () => cl.setLight(3, { type: 'spot', position: P, range: 2, direction: [0, NaN, 1] }), RangeError, /light 3.direction\[1\]=NaN/],
  ['NaN cone angle', () => cl.setLight(3, { type: 'spot', position: P, range: 2, outerConeAngle: NaN }), RangeError, /light 3.outerConeAngle=NaN/],
  ['negative range', () => cl.setLight(3, { position: P, range: -1 }), RangeError, /light 3.range=-1/],
  ['negative intensity', () => cl.setLight(3, { position: P, range: 1, intensity: -0.5 }), RangeError, /light 3.intensity=-0.5/],
  ['unknown light type', () => cl.setLight(3, { type: 'area', position: P, range: 1 }), RangeError, /light 3.type="area", must be one of "point", "spot"/],
  ['index out of range', () => cl.setLight(64, { position: P, range: 1 }), RangeError, /light index=64, must be an integer in 0..63/],
  ['negative index', () => cl.setLight(-1, { position: P, range: 1 }), RangeError, /light index=-1/],
  ['fractional index', () => cl.setLight(1.5, { position: P, range: 1 }), RangeError, /light index=1.5/],
  ['more lights than the capacity', () => cl.setLights(plazaLights(65)), RangeError, /index 64 is out of range, must be < maxLights=64/],
  ['light count above the capacity', () => cl.setLightCount(65), RangeError, /lightCount=65, must be an integer in 0..64/],
  ['one bad light in a batch writes none', () => cl.setLights([...plazaLights(10), { position: P, range: 0 }]), RangeError, /light 10.range=0/],
  ['typed position of length 2', () => cl.setLight(3, { position: new Float32Array(2), range: 1 }), TypeError, /light 3.position=Float32Array\(2\), must be an array of 3 finite numbers/],
  ['typed colour of length 4', () => cl.setLight(3, { position: P, range: 1, color: new Float64Array(4) }), TypeError, /light 3.color=Float64Array\(4\)/],
  ['view matrix of 15 numbers', () => cl.update({ view: new Float32Array(15), projection: cam.projection }), TypeError, /camera.view=Float32Array\(15\), must be an array of 16 finite numbers/],
  ['NaN in the projection', () => cl.update({ view: cam.view, projection: Object.assign(mat4.clone(cam.projection), { 5: NaN }) }), RangeError, /camera.projection\[5\]=NaN/],
  ['orthographic projection', () => cl.update({ view: cam.view, projection: mat4.ortho(mat4.create(), -1, 1, -1, 1, 0.1, 10) }), RangeError, /orthographic projections are not supported/],
  ['far before near', () => cl.update({ ...CAM, near: 5, far: 1 }), RangeError, /far=1, must be a finite number > 5$/],
  ['unknown light key', () => cl.setLight(3, { position: P, range: 1, rnage: 2 }), TypeError, /light 3: unknown option "rnage", allowed: type, position, color/],
  ['unknown camera key', () => cl.update({ ...CAM, fov: 1 }), TypeError, /update camera: unknown option "fov", allowed: view, projection, near, far/],
  ['zero-size viewport', () => cl.resize(0, 10), RangeError, /width=0, must be an integer in 1\.\.\d+/],
  ['grid over the memory budget', () => cl.resize(8192, 8192), RangeError, /^resize\(8192, 8192\): the GPU structures would take [\d.]+ MB \(262144 tiles of 16 px, 16 slices, \d+ lights per cluster; cluster records [\d.]+ MB, .*\), more than memoryBudgetMB=256; use a larger tileSize/],
  ['GPU light buffer too small', () => cl.useGpuLights({ buffer: smallBuffer(gl), count: 10 }), RangeError, /useGpuLights count=10 needs a buffer of 480 bytes \(48 per light\), this one has 96 \(2 lights\)/],
  ['GPU lights: texture and buffer', () => cl.useGpuLights({ buffer: smallBuffer(gl), texture: gl.createTexture(), count: 1 }), TypeError, /pass exactly one of texture or buffer/],
  ['GPU lights: count above capacity', () => cl.useGpuLights({ buffer: smallBuffer(gl), count: 65 }), RangeError, /useGpuLights count=65, must be an integer in 0..64/],
  ['bad culling mode', () => cl.setCulling('fast'), RangeError, /culling="fast", must be one of "gpu", "cpu"/],
  ['bad origin', () => cl.setOrigin([0, Infinity, 0]), RangeError, /origin\[1\]=Infinity/],
];

function smallBuffer(gl) {
  const b = gl.createBuffer();
  gl.bindBuffer(gl.ARRAY_BUFFER, b);
  gl.bufferData(gl.ARRAY_BUFFER, 96, gl.STATIC_DRAW);
  gl.bindBuffer(gl.ARRAY_BUFFER, null);
  return b;
}

test('every bad call is named, and none of them changes what is rendered', async () => {
  const { gl } = makeContext(W, H);
  const cl = createClusteredLighting(gl, { maxLights: 64, tileSize: 16, slices: 16, checkErrors: true });
  cl.setLights(plazaLights(64).map((l, i) => ({ ...l, range: 8, intensity: 1 + (i % 3) })));
  cl.resize(W, H);
  cl.update(CAM);
  const r = createSceneRenderer(gl, cl, plazaMesh());
  const before = renderPixels(gl, r, { viewProj: cam.viewProj, eye: cam.eye });
  const listsBefore = await cl.readClusters();
  for (const [what, call, Cls, pattern] of BAD(cl, gl)) {
    let err = null;
    try { call(); } catch (e) { err = e; }
    expect(err, what).toBeInstanceOf(Cls);
    expect(err.message, what).toMatch(pattern);
  }
  expect(cl.lightCount).toBe(64);
  cl.update(CAM);
  const after = renderPixels(gl, r, { viewProj: cam.viewProj, eye: cam.eye });
  expect(compareImages(after, before).diffPixels).toBe(0);
  expect(compareImages(after, before).litFraction).toBeGreaterThan(0.2);
  expect((await cl.readClusters()).lists).toEqual(listsBefore.lists);
  expect(gl.getError()).toBe(gl.NO_ERROR);
  r.dispose();
  cl.dispose();
});

test('bad construction: options, limits, contexts', () => {
  const { gl, canvas } = makeContext(8, 8);
  const cases = [
    [() => createClusteredLighting(gl, { tileSz: 3 }), TypeError, /createClusteredLighting: unknown option "tileSz", allowed: maxLights, tileSize/],
    [() => createClusteredLighting(gl, { maxLights: 70000 }), RangeError, /maxLights=70000, must be an integer in 1..65536/],
    [() => createClusteredLighting(gl, { maxLightsPerCluster: 99999 }), RangeError, /maxLightsPerCluster=99999, must be an integer in 1..\d+ or "auto" \(this device: MAX_ARRAY_TEXTURE_LAYERS=\d+; info.limits.maxLightsPerCluster\)$/],
    [() => createClusteredLighting(gl, { slices: 0 }), RangeError, /slices=0, must be "auto" or an integer in 1\.\.1024/],
    [() => createClusteredLighting(gl, { maskFormat: 'r32f' }), RangeError, /maskFormat="r32f", must be one of "auto", "rgba8", "float"/],
    [() => createClusteredLighting(gl, { occupancy: 'yes' }), TypeError, /occupancy="yes", must be true or false/],
    [() => createClusteredLighting(gl, { lightOrder: 'morton' }), RangeError, /lightOrder="morton", must be one of "spatial", "given"/],
    [() => createClusteredLighting(document.createElement('canvas').getContext('webgl')), TypeError, /must be a WebGL2RenderingContext \(WebGL1 has no transform feedback/],
  ];
  for (const [call, Cls, pattern] of cases) {
    let err = null;
    try { call(); } catch (e) { err = e; }
    expect(err).toBeInstanceOf(Cls);
    expect(err.message).toMatch(pattern);
  }
  // a zero-size canvas, never resized: update() says what to do
  canvas.width = 0;
  const cl = createClusteredLighting(gl, { maxLights: 4 });
  console.log('zero-width canvas gives a drawing buffer of', gl.drawingBufferWidth, 'x', gl.drawingBufferHeight);
  if (gl.drawingBufferWidth === 0) expect(() => cl.update(CAM)).toThrow(/no resize\(\) yet and the drawing buffer is 0x8 \(a zero-size canvas\): call resize\(width, height\)/);
  expect(() => cl.resize(canvas.width, canvas.height)).toThrow(/width=0, must be an integer in 1\.\./);
  cl.dispose();
  expect(() => cl.setLight(0, { position: P, range: 1 })).toThrow(StateError);
  expect(CapabilityError).toBeTypeOf('function');
  expect(gl.getError()).toBe(gl.NO_ERROR);
});
