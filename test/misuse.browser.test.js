// Misuse that used to escape the input checks (issue 13, item 3): each call now gets a named
// error that says what to do, the application's own GPU timing survives gpuTimers, and the
// memory a viewport costs is capped by a documented, raisable budget. A rejected call changes
// nothing: the frame rendered after the rejections equals the one before.
import { describe, expect, test } from 'vitest';
import { ShaderError, StateError, createClusteredLighting } from '../src/index.js';
import { plazaLights, plazaMesh } from '../scenes/plaza.js';
import { createSceneRenderer } from '../scenes/renderer.js';
import { camera, compareImages, makeContext, plazaFrame, renderPixels } from './helpers/gpu.js';

const W = 48, H = 32;
const cam = camera({ eye: [0, 12, 40], target: [0, 0, 0], aspect: W / H });
const CAM = { view: cam.view, projection: cam.projection };
const VS = '#version 300 es\nin vec3 position;\nout vec3 vPos;\nvoid main() { vPos = position; gl_Position = vec4(position, 1.0); }\n';
const FS = (include) => `#version 300 es\nprecision highp float;\n${include}\nin vec3 vPos;\nout vec4 o;\n` +
  'void main() { o = vec4(clShade(ClSurface(vPos, vec3(0, 1, 0), vec3(0, 0, 1), vec3(1), 0.5, 0.0)), 1.0); }\n';

/** The error a call throws (or null). */
function thrown(call) {
  try { call(); } catch (e) { return e; }
  return null;
}

/** A clustered lighting with 64 plaza lights and its first frame, rendered. */
function setup(options = {}) {
  const { gl } = makeContext(W, H);
  const cl = createClusteredLighting(gl, { maxLights: 64, checkErrors: true, ...options });
  cl.setLights(plazaLights(64).map((l) => ({ ...l, range: 8 })));
  cl.resize(W, H);
  return { gl, cl };
}

test('setUniforms, bindUniforms and uniforms before the first update(): a StateError that says to call update() first', () => {
  const { gl, cl } = setup();
  const r = createSceneRenderer(gl, cl, plazaMesh()); // compiles with cl.glsl: no update() needed for that
  gl.useProgram(r.programInfo.program);
  for (const [what, call] of [['setUniforms', () => cl.setUniforms(r.programInfo)], ['bindUniforms', () => cl.bindUniforms(r.programInfo.program)],
    ['uniforms', () => cl.uniforms]]) {
    const err = thrown(call);
    expect(err, what).toBeInstanceOf(StateError);
    expect(err.message, what).toBe(`${what}: call update() first (it makes the lists and uniforms the chunk reads)`);
  }
  gl.useProgram(null);
  cl.update(CAM); // and then it works
  const px = renderPixels(gl, r, { viewProj: cam.viewProj, eye: cam.eye });
  expect(compareImages(px, px).litFraction).toBeGreaterThan(0.2);
  expect(gl.getError()).toBe(gl.NO_ERROR);
  r.dispose(); cl.dispose();
});

test('after dispose() every member but dispose() throws a StateError, getters and setters included', async () => {
  const { gl, cl } = setup();
  cl.update(CAM);
  cl.dispose();
  const members = Object.keys(cl).filter((k) => k !== 'dispose');
  expect(members.length).toBeGreaterThan(30);
  /** @type {string[]} */ const answered = [];
  for (const k of members) {
    const d = Object.getOwnPropertyDescriptor(cl, k);
    const asyncCall = typeof d.value === 'function' && d.value.constructor.name === 'AsyncFunction';
    if (asyncCall) {
      await expect(cl[k](), k).rejects.toThrow(StateError);
      continue;
    }
    const err = thrown(() => (typeof d.value === 'function' ? cl[k]() : cl[k]));
    if (!(err instanceof StateError)) answered.push(k);
    else expect(err.message).toBe('this clustered lighting was disposed; create a new one');
  }
  expect(answered).toEqual([]);
  expect(thrown(() => { cl.lightCount = 3; })).toBeInstanceOf(StateError);
  expect(() => cl.dispose()).not.toThrow(); // idempotent
  expect(gl.getError()).toBe(gl.NO_ERROR);
});

describe('gpuTimers and the application\'s own TIME_ELAPSED query', () => {
  test('update() inside the application\'s query steps aside: no GL error, the application\'s time arrives, that frame is not timed', async () => {
    const { gl, cl } = setup({ gpuTimers: true });
    const ext = gl.getExtension('EXT_disjoint_timer_query_webgl2');
    expect(ext, 'Chromium (SwiftShader) has EXT_disjoint_timer_query_webgl2').not.toBeNull();
    const mine = gl.createQuery();
    gl.beginQuery(ext.TIME_ELAPSED_EXT, mine);
    cl.update(CAM); // a first frame: every pass runs, inside the application's query
    gl.endQuery(ext.TIME_ELAPSED_EXT);
    expect(gl.getError()).toBe(gl.NO_ERROR);
    expect(cl.info.gpuTimersSkipped).toBe(1);
    const px = new Uint8Array(4);
    let ns = null;
    for (let f = 0; f < 100 && ns === null; f++) {
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
      await new Promise((r) => setTimeout(r, 10));
      if (gl.getQueryParameter(mine, gl.QUERY_RESULT_AVAILABLE)) ns = gl.getQueryParameter(mine, gl.QUERY_RESULT);
    }
    expect(ns, 'the application\'s query result').toBeGreaterThan(0);
    // outside a query the module times its passes again
    for (let f = 0; f < 60 && !cl.gpuTimes; f++) {
      const c = camera({ eye: [f * 0.01, 12, 40], target: [0, 0, 0], aspect: W / H });
      cl.update({ view: c.view, projection: c.projection });
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
      await new Promise((r) => setTimeout(r, 10));
    }
    expect(cl.gpuTimes?.total).toBeGreaterThan(0);
    expect(cl.info.gpuTimersSkipped).toBe(1);
    expect(gl.getError()).toBe(gl.NO_ERROR);
    gl.deleteQuery(mine);
    cl.dispose();
  });
});

describe('messages that agree with the rules', () => {
  test('range: Infinity is refused, and the message says that a finite range is needed', () => {
    const { gl, cl } = setup();
    const light3 = cl.getLight(3);
    const err = thrown(() => cl.setLight(3, { position: [0, 1, 0], range: Infinity }));
    expect(err).toBeInstanceOf(RangeError);
    expect(err.message).toBe('light 3.range=Infinity, must be a finite number > 0 (a light is culled by its range; rangeForIntensity(intensity, eps) gives one)');
    expect(thrown(() => cl.setLight(3, { position: [0, 1, 0], range: -2 })).message).toBe('light 3.range=-2, must be a finite number > 0');
    expect(thrown(() => cl.setLight(3, { position: [0, 1, 0], range: 1, intensity: -1 })).message).toBe('light 3.intensity=-1, must be a finite number >= 0');
    expect(cl.getLight(3)).toEqual(light3); // nothing was written
    expect(gl.getError()).toBe(gl.NO_ERROR);
    cl.dispose();
  });

  test('too many cluster records: the advice names what changes the record count, not maxLights, the mask format or the capacity', () => {
    for (const maskFormat of ['float', 'rgba8']) {
      const { gl, cl } = setup({ maskFormat, tileSize: 2, slices: 16 });
      const err = thrown(() => cl.resize(8192, 8192));
      expect(err).toBeInstanceOf(RangeError);
      expect(err.message).toBe('cluster records: 16777216 tiles need 65536 rows, more than MAX_TEXTURE_SIZE=8192; use a larger tileSize or fewer slices');
      expect(err.message).not.toMatch(/maxLights|mask|float|rgba8/);
      // and each named change does shrink it: fewer slices pack more tiles in a row, larger tiles make fewer
      for (const fix of [{ slices: 2 }, { tileSize: 8 }]) {
        const other = createClusteredLighting(gl, { maxLights: 64, maskFormat, tileSize: 2, slices: 16, ...fix }); // (the memory budget then refuses it)
        expect(thrown(() => other.resize(8192, 8192))?.message ?? 'fits').not.toMatch(/^cluster records/);
        other.dispose();
      }
      expect(gl.getError()).toBe(gl.NO_ERROR);
      cl.dispose();
    }
  });

  test('maxLightsPerCluster: the device-dependent bound is reported in info and in the message', async () => {
    const { gl } = makeContext(W, H);
    const layers = gl.getParameter(gl.MAX_ARRAY_TEXTURE_LAYERS);
    // a record is one texel in each layer of an array texture: 4 entries a layer, after a 3-entry header
    const bound = 4 * layers - 3;
    const probe = createClusteredLighting(gl, { maxLights: 8 });
    expect(probe.info.limits.maxLightsPerCluster).toBe(bound);
    expect(probe.info.limits.MAX_ARRAY_TEXTURE_LAYERS).toBe(layers);
    probe.dispose();
    console.log(`MAX_ARRAY_TEXTURE_LAYERS=${layers}: maxLightsPerCluster up to ${bound} here`);
    const err = thrown(() => createClusteredLighting(gl, { maxLights: 8, maxLightsPerCluster: bound + 1 }));
    expect(err).toBeInstanceOf(RangeError);
    expect(err.message).toBe(`maxLightsPerCluster=${bound + 1}, must be an integer in 1..${bound} or "auto" (this device: ` +
      `MAX_ARRAY_TEXTURE_LAYERS=${layers}; info.limits.maxLightsPerCluster)`);
    // the bound itself works: 200 lights in one cluster, all in its record
    const cl = createClusteredLighting(gl, { maxLights: 256, maxLightsPerCluster: bound, checkErrors: true });
    cl.setLights(Array.from({ length: 200 }, (_, i) => ({ position: [0.001 * i, 0, -10], range: 5 })));
    cl.resize(W, H);
    cl.update({ view: new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]), projection: cam.projection });
    const got = await cl.readClusters();
    expect(got.stats.maxPerCluster).toBe(200);
    if (bound >= 200) expect(got.stats.overflowed).toBe(0);
    else expect(got.stats.overflowed).toBeGreaterThan(0);
    expect(Math.max(...got.lists.map((l) => l.length))).toBe(Math.min(200, bound));
    expect(gl.getError()).toBe(gl.NO_ERROR);
    cl.dispose();
  });

  test('an unknown #include is a ShaderError naming the include and only the public one', () => {
    const { gl, cl } = setup();
    for (const name of ['grid', 'nope']) {
      for (const make of [(v, f) => cl.createProgram(v, f, { name: 'mine' }), (v, f) => cl.createForwardProgram(v, f, { name: 'mine' })]) {
        const err = thrown(() => make(VS, FS(`#include "${name}"`)));
        expect(err).toBeInstanceOf(ShaderError);
        expect(err.message).toBe(`mine: #include "${name}" in mine.frag:3 is not a source of this library; what you can include: "clustered" (the forward chunk)`);
        expect(err.file).toBe('mine.frag');
        expect(err.pass).toBe('mine');
        expect(err.message).not.toMatch(/brdf|masks|records|lights\.glsl/);
      }
    }
    const ok = cl.createProgram(VS, FS('#include "clustered"'));
    expect(gl.getProgramParameter(ok, gl.LINK_STATUS)).toBe(true);
    gl.deleteProgram(ok);
    expect(gl.getError()).toBe(gl.NO_ERROR);
    cl.dispose();
  });
});

describe('memory budget', () => {
  test('resize(8192, 8192) over the budget is refused by name, the old size stays, and the option raises the budget', () => {
    const { gl } = makeContext(W, H);
    // the defaults fit 8192 x 8192 (the automatic tile size grows with the viewport)
    const auto = createClusteredLighting(gl);
    auto.resize(8192, 8192);
    expect(auto.info.memory.total).toBeLessThanOrEqual(256 * 2 ** 20);
    console.log(`default options at 8192 x 8192: ${auto.info.grid.tileSize} px tiles, ${(auto.info.memory.total / 2 ** 20).toFixed(1)} MB`);
    auto.dispose();
    const cl = createClusteredLighting(gl, { tileSize: 16, checkErrors: true });
    const { renderer: r, before } = plazaFrame(gl, cl, cam, W, H);
    const grid = cl.info.grid, memory = cl.info.memory;
    expect(cl.info.memoryBudgetMB).toBe(256);
    const err = thrown(() => cl.resize(8192, 8192));
    expect(err).toBeInstanceOf(RangeError);
    expect(err.message).toMatch(/^resize\(8192, 8192\): the GPU structures would take (\d+\.\d) MB \(262144 tiles of 16 px, 64 slices, \d+ lights per cluster; cluster records (\d+\.\d) MB, tile masks (\d+\.\d) MB\), more than memoryBudgetMB=256; use a larger tileSize, fewer slices or a smaller maxLightsPerCluster, or create with a larger memoryBudgetMB \(info.memory lists every structure\)$/);
    console.log(`tileSize 16 at 8192 x 8192: ${err.message}`);
    expect(cl.info.grid).toEqual(grid);
    expect(cl.info.memory).toEqual(memory);
    cl.update(CAM);
    expect(compareImages(renderPixels(gl, r, { viewProj: cam.viewProj, eye: cam.eye }), before).diffPixels).toBe(0);
    r.dispose(); cl.dispose();
    // the budget is exact: info.memory.total of a size is what it is checked against
    const free = createClusteredLighting(gl, { memoryBudgetMB: Infinity });
    free.resize(256, 256);
    const total = free.info.memory.total;
    free.dispose();
    const under = createClusteredLighting(gl, { memoryBudgetMB: (total - 1) / 2 ** 20 });
    expect(thrown(() => under.resize(256, 256))).toBeInstanceOf(RangeError);
    expect(under.info.grid).toBeNull();
    under.dispose();
    const at = createClusteredLighting(gl, { memoryBudgetMB: total / 2 ** 20 });
    at.resize(256, 256);
    expect(at.info.memory.total).toBe(total);
    at.dispose();
    expect(thrown(() => createClusteredLighting(gl, { memoryBudgetMB: 0 })).message).toBe('memoryBudgetMB=0, must be a number > 0 (Infinity: no budget)');
    expect(gl.getError()).toBe(gl.NO_ERROR);
  });
});
