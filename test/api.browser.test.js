// The module's contract with the application: no stalls, flat CPU cost, clean state, every
// object deleted, clear shader errors, GPU-resident lights.
import { describe, expect, test } from 'vitest';
import * as twgl from 'twgl.js';
import { LIGHT_FLOATS, LIGHTS_PER_ROW, ShaderError, StateError, createClusteredLighting } from '../src/index.js';
import { buildProgram } from '../gl/program.js';
import { STATS_EVERY, statsInterval } from '../passes/stats.js';
import { createTracker } from '../gl/tracker.js';
import { sources } from '../glsl/manifest.js';
import { plazaLights, plazaMesh } from '../scenes/plaza.js';
import { createSceneRenderer, forwardFragment } from '../scenes/renderer.js';
import { camera, compareImages, countingContext, makeContext, renderPixels } from './helpers/gpu.js';

const W = 64, H = 48;
const cam = camera({ eye: [0, 12, 40], target: [0, 0, 0], aspect: W / H });
const CAM = { view: cam.view, projection: cam.projection };
const cam2 = camera({ eye: [1, 12, 40], target: [0, 0, 0], aspect: W / H });
const CAM2 = { view: cam2.view, projection: cam2.projection };
/**
 * A context (counted when `counted`: the module then gets the counting wrapper) and a clustered
 * lighting with n plaza lights, resized and updated once. `raw` is the unwrapped context.
 */
function plazaSetup(n, options = {}, counted = false) {
  const { gl: raw } = makeContext(W, H);
  const w = counted ? countingContext(raw) : null;
  const cl = createClusteredLighting(w ? w.gl : raw, { maxLights: n, ...options });
  cl.setLights(plazaLights(n));
  cl.resize(W, H);
  cl.update(CAM);
  return { raw, w, cl };
}
const countedSetup = (n, options = {}) => plazaSetup(n, options, true);

/** A grid that does not adapt: no statistics are reduced and read back. */
const FIXED = { tileSize: 16, maxLightsPerCluster: 29 };

const SYNC_CALLS = ['readPixels', 'getBufferSubData', 'finish', 'clientWaitSync', 'getSyncParameter', 'getQueryParameter',
  'getError', 'getShaderParameter', 'checkFramebufferStatus', 'fenceSync', 'getShaderInfoLog', 'getProgramInfoLog'];

describe('update()', () => {
  test('issues no readback or sync call (a fixed grid)', () => {
    const { gl: raw } = makeContext(W, H);
    const w = countingContext(raw);
    const cl = createClusteredLighting(w.gl, { maxLights: 1024, ...FIXED });
    cl.setLights(plazaLights(1024));
    cl.resize(W, H);
    // with an application program in use, as in a real frame
    const prog = twgl.createProgram(raw, ['#version 300 es\nvoid main(){gl_Position=vec4(0);}', '#version 300 es\nprecision highp float;out vec4 o;void main(){o=vec4(1);}']);
    raw.useProgram(prog);
    w.reset();
    cl.update(CAM);
    cl.update(CAM);
    const used = [...w.calls.keys()];
    expect(used.filter((n) => SYNC_CALLS.includes(n))).toEqual([]);
    // the one program query made is WebGL's own deletion flag (answered without the GPU), and
    // no getParameter asks for state that Chromium has to fetch from the GPU process
    for (const a of w.args.get('getProgramParameter') || []) expect(a[1]).toBe(raw.DELETE_STATUS);
    const costly = ['BLEND_SRC_RGB', 'BLEND_DST_RGB', 'BLEND_SRC_ALPHA', 'BLEND_DST_ALPHA', 'BLEND_EQUATION_RGB', 'BLEND_EQUATION_ALPHA',
      'COLOR_WRITEMASK', 'UNPACK_ROW_LENGTH', 'UNPACK_IMAGE_HEIGHT', 'PACK_ALIGNMENT', 'PACK_ROW_LENGTH', 'DEPTH_FUNC'].map((n) => raw[n]);
    for (const a of w.args.get('getParameter') || []) expect(costly).not.toContain(a[0]);
    expect(w.calls.get('isProgram') || 0).toBe(0);
    expect(used).toContain('drawArrays'); // it did run the passes
    expect(raw.getError()).toBe(raw.NO_ERROR);
    cl.dispose();
  });

  test('depthPrepass() issues no sync call either: no depth state read back, no isTexture', () => {
    const { raw, w, cl } = countedSetup(1024, FIXED);
    const r = createSceneRenderer(raw, cl, plazaMesh());
    cl.update({ ...CAM, depth: cl.depthPrepass(r.drawDepth(cam.viewProj)) }); // the first makes its depth texture
    w.reset();
    for (let f = 0; f < 2; f++) cl.update({ ...CAM, depth: cl.depthPrepass(r.drawDepth(cam.viewProj)) });
    const used = [...w.calls.keys()];
    expect(used.filter((n) => SYNC_CALLS.includes(n) || /^is(Texture|Framebuffer|Buffer|Program|Shader|Query|Sync)$/.test(n))).toEqual([]);
    // Chromium and Firefox answer these from the GPU process (0.13-0.32 ms each, measured)
    const costly = ['DEPTH_FUNC', 'DEPTH_CLEAR_VALUE', 'DEPTH_WRITEMASK', 'COLOR_WRITEMASK', 'BLEND_SRC_RGB'].map((n) => raw[n]);
    for (const a of w.args.get('getParameter') || []) expect(costly).not.toContain(a[0]);
    expect(raw.getError()).toBe(raw.NO_ERROR);
    r.dispose(); cl.dispose();
  });

  test('the adaptive grid only reads statistics back asynchronously: into a buffer, fenced, taken once signalled', async () => {
    const { raw, w, cl } = countedSetup(1024);
    w.reset(); // creation and the first frame build programs; the frames below must not
    /** @type {string[]} */ const seq = [];
    const wrap = (/** @type {string} */ name, /** @type {(...a: any[]) => any} */ check) => {
      const f = /** @type {any} */ (w.gl)[name];
      /** @type {any} */ (w.gl)[name] = (/** @type {any[]} */ ...a) => { check(a); const r = f(...a); seq.push(`${name}:${r}`); return r; };
    };
    wrap('readPixels', (a) => expect(typeof a[6]).toBe('number')); // an offset into the bound pack buffer: no copy back
    wrap('clientWaitSync', (a) => expect(a[2]).toBe(0)); // never waits
    wrap('getBufferSubData', () => expect(seq.at(-1)).toMatch(new RegExp(`clientWaitSync:(${raw.ALREADY_SIGNALED}|${raw.CONDITION_SATISFIED})`)));
    for (let f = 0; f < 120 && !cl.info.stats; f++) { // Chromium signals a fence tens of milliseconds late
      const c = camera({ eye: [f * 0.01, 12, 40], target: [0, 0, 0], aspect: W / H });
      cl.update({ view: c.view, projection: c.projection });
      await new Promise((r) => setTimeout(r, 20));
    }
    expect(cl.info.stats).not.toBeNull(); // statistics arrived, frames later
    const used = [...w.calls.keys()].filter((n) => SYNC_CALLS.includes(n)).sort();
    expect(used).toEqual(['clientWaitSync', 'fenceSync', 'getBufferSubData', 'readPixels']);
    // At most one readback every STATS_EVERY frames (taking it is a round trip to the GPU process,
    // passes/stats.js); fewer where a fence signals late.
    // The cadence stretches with the round trip's cost (statsInterval): each gap is at least the
    // one asked for by the statistics in hand when the readback that ends it started.
    /** @type {number[]} */ const started = [];
    /** @type {number[]} */ const asked = [];
    for (let f = 0; f < 400 && started.length < 3; f++) { // (a fence can take hundreds of ms to report here)
      const before = w.calls.get('readPixels') || 0;
      const c = camera({ eye: [1 + f * 0.01, 12, 40], target: [0, 0, 0], aspect: W / H });
      cl.update({ view: c.view, projection: c.projection });
      if ((w.calls.get('readPixels') || 0) > before) { started.push(f); asked.push(cl.info.stats.every); }
      await new Promise((r) => setTimeout(r, 20));
    }
    expect(started.length).toBeGreaterThanOrEqual(2);
    for (let k = 1; k < started.length; k++) {
      expect(started[k] - started[k - 1]).toBeGreaterThanOrEqual(STATS_EVERY);
      expect(started[k] - started[k - 1]).toBeGreaterThanOrEqual(asked[k]);
    }
    const { readbackMs, every } = cl.info.stats;
    console.log(`statistics readback: ${readbackMs.toFixed(2)} ms a round trip (smoothed), every ${every} frames`);
    expect(readbackMs).toBeGreaterThanOrEqual(0);
    expect(every).toBe(statsInterval(readbackMs));
    expect(raw.getError()).toBe(raw.NO_ERROR);
    cl.dispose();
  });

  test('a slow round trip spaces the readbacks out: the cadence follows its timed cost', async () => {
    const { raw, w, cl } = countedSetup(1024);
    // Every round trip made to take over 3 ms (a busy wait around the real call), as Firefox's
    // take at 65,536 lights: the readbacks must come at most every ~30 frames, not every 8th.
    const real = w.gl.getBufferSubData;
    /** @type {any} */ (w.gl).getBufferSubData = (/** @type {any[]} */ ...a) => {
      const t0 = performance.now();
      while (performance.now() - t0 < 3) { /* busy */ }
      return real(...a);
    };
    /** @type {number[]} */ const started = [];
    /** @type {number[]} */ const asked = [];
    for (let f = 0; f < 800 && started.length < 7; f++) {
      const before = w.calls.get('readPixels') || 0;
      const c = camera({ eye: [1 + f * 0.01, 12, 40], target: [0, 0, 0], aspect: W / H });
      cl.update({ view: c.view, projection: c.projection });
      if ((w.calls.get('readPixels') || 0) > before) { started.push(f); asked.push(cl.info.stats?.every ?? STATS_EVERY); }
      // 20 ms a frame, as in the test above, where the fence signals within 8 frames: the gaps
      // below are the cadence's, not the fence's (at 5 ms a frame the fence alone took 100+)
      await new Promise((r) => setTimeout(r, 20));
    }
    const gaps = started.slice(1).map((v, k) => v - started[k]);
    const { readbackMs, every } = cl.info.stats;
    console.log(`slow statistics readback: ${readbackMs.toFixed(2)} ms smoothed, gaps ${gaps.join(', ')} frames, every ${every}`);
    expect(started.length).toBe(7);
    gaps.forEach((g, k) => expect(g).toBeGreaterThanOrEqual(asked[k + 1]));
    expect(readbackMs).toBeGreaterThan(2); // the smoothed cost climbs towards the 3+ ms taken
    expect(every).toBeGreaterThanOrEqual(STATS_EVERY * 2.5); // at most ~0.1 ms a frame
    expect(gaps.at(-1)).toBeGreaterThanOrEqual(STATS_EVERY * 2.5);
    expect(gaps[0]).toBeLessThan(gaps.at(-1)); // it starts at every 8th frame and stretches
    expect(raw.getError()).toBe(raw.NO_ERROR);
    cl.dispose();
  });

  test('GL calls per frame do not grow with the light count when lights are unchanged', () => {
    const counts = {};
    for (const n of [1024, 16384, 65536]) {
      const { gl: raw } = makeContext(W, H);
      const w = countingContext(raw);
      // lightOrder 'given': slot = index, so the rows of the lights changed below are known
      // (the spatial order's uploads: test/lightOrder.test.js)
      const cl = createClusteredLighting(w.gl, { maxLights: n, maskFormat: 'rgba8', ...FIXED, lightOrder: 'given' });
      cl.setLights(plazaLights(n, { range: 0.5 }));
      cl.resize(W, H);
      cl.update(CAM); // uploads everything once
      w.reset();
      cl.update(CAM2); // the camera moved: every pass runs, no light is uploaded
      counts[n] = w.total();
      expect(w.calls.get('texSubImage2D') || 0).toBe(1); // the GPU-side copy of the bounds, no light upload
      expect(w.calls.get('drawArrays')).toBe(7); // bounds, 2 rasters, slice levels, 2 occupancy, 1 compaction pass (29 entries)
      // Changing 3 lights in one row uploads one span; in two rows, two.
      cl.setLight(5, { position: [1, 1, 1], range: 2 });
      cl.setLight(9, { position: [1, 1, 1], range: 2 });
      cl.setLight(LIGHTS_PER_ROW + 1, { position: [1, 1, 1], range: 2 });
      w.reset();
      cl.update(CAM2);
      expect(w.calls.get('texSubImage2D')).toBe(1 + 2);
      expect(raw.getError()).toBe(raw.NO_ERROR);
      cl.dispose();
    }
    expect(counts[16384]).toBe(counts[1024]);
    expect(counts[65536]).toBe(counts[1024]);
  });

  test('a longer compaction chain costs a few GL calls a pass: the passes share one program set-up', () => {
    // Dense scenes grow the record capacity ('auto'), and with it the chain of compaction passes
    // (one per 7 record layers with 8 draw buffers): its per-pass calls are CPU time per frame.
    /** @type {Record<number, {total: number, draws: number}>} */ const counts = {};
    for (const capacity of [29 + 28, 29 + 28 * 10]) { // chains of 2 and 11 passes (each ends with the count pass)
      const { gl: raw } = makeContext(W, H);
      const w = countingContext(raw);
      const cl = createClusteredLighting(w.gl, { maxLights: 1024, ...FIXED, maxLightsPerCluster: capacity });
      cl.setLights(plazaLights(1024, { range: 0.5 }));
      cl.resize(W, H);
      cl.update(CAM);
      w.reset();
      cl.update(CAM2);
      counts[capacity] = { total: w.total(), draws: w.calls.get('drawArrays') || 0 };
      expect(raw.getError()).toBe(raw.NO_ERROR);
      cl.dispose();
    }
    const [a, b] = Object.values(counts);
    const perPass = (b.total - a.total) / (b.draws - a.draws);
    console.log(`compaction chain: ${a.draws} -> ${b.draws} draws, ${a.total} -> ${b.total} GL calls: ${perPass.toFixed(1)} calls per added pass`);
    expect(b.draws - a.draws).toBeGreaterThanOrEqual(9);
    expect(perPass).toBeLessThanOrEqual(4); // bind the pass's framebuffer and state texture, its number, draw
  });

  test('nothing changed, nothing done: an unchanged frame makes no GL call at all', async () => {
    const { raw, w, cl } = countedSetup(1024);
    const first = await cl.readClusters();
    w.reset();
    for (let k = 0; k < 5; k++) { cl.resize(W, H); cl.update(CAM); }
    expect(w.total()).toBe(0);
    expect(cl.info.framesSkipped).toBe(5);
    expect((await cl.readClusters()).lists).toEqual(first.lists);
    // each kind of change runs the passes again
    const changes = { camera: () => {}, light: () => cl.setLight(3, { position: [0, 1, 0], range: 3 }), count: () => cl.setLightCount(1000),
      size: () => cl.resize(W + 1, H), cpuMode: () => cl.setCulling('cpu'), gpuMode: () => cl.setCulling('gpu') };
    for (const [what, change] of Object.entries(changes)) {
      cl.update(CAM); // settle on CAM
      change();
      w.reset();
      cl.update(what === 'camera' ? CAM2 : CAM);
      expect(w.calls.get('drawArrays') || w.calls.get('texSubImage2D') || w.calls.get('texSubImage3D') || 0, what).toBeGreaterThan(0);
    }
    expect(raw.getError()).toBe(raw.NO_ERROR);
    cl.dispose();
  });

  test.each(['bindings', 'all'])('preserveState %s: gives the application GL state back', (preserveState) => {
    const { gl } = makeContext(W, H);
    const cl = createClusteredLighting(gl, { maxLights: 64, checkErrors: true, preserveState });
    cl.setLights(plazaLights(64));
    const fb = gl.createFramebuffer(), tex = gl.createTexture(), vao = gl.createVertexArray(), buf = gl.createBuffer();
    const prog = twgl.createProgram(gl, ['#version 300 es\nvoid main(){gl_Position=vec4(0);}', '#version 300 es\nprecision highp float;out vec4 o;void main(){o=vec4(1);}']);
    const sampler = gl.createSampler();
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
    gl.viewport(1, 2, 3, 4);
    gl.enable(gl.DEPTH_TEST); gl.enable(gl.CULL_FACE); gl.enable(gl.BLEND); gl.enable(gl.SCISSOR_TEST);
    gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
    gl.blendEquation(gl.FUNC_SUBTRACT);
    gl.colorMask(true, false, true, false);
    gl.useProgram(prog);
    gl.bindVertexArray(vao);
    gl.bindBuffer(gl.ARRAY_BUFFER, buf);
    for (let u = 0; u < 8; u++) { gl.activeTexture(gl.TEXTURE0 + u); gl.bindTexture(gl.TEXTURE_2D, tex); }
    gl.bindSampler(2, sampler);
    gl.activeTexture(gl.TEXTURE3);
    gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, true);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    const read = () => ({
      fb: gl.getParameter(gl.FRAMEBUFFER_BINDING), vp: [...gl.getParameter(gl.VIEWPORT)], depth: gl.isEnabled(gl.DEPTH_TEST),
      cull: gl.isEnabled(gl.CULL_FACE), blend: gl.isEnabled(gl.BLEND), scissor: gl.isEnabled(gl.SCISSOR_TEST),
      src: gl.getParameter(gl.BLEND_SRC_RGB), eq: gl.getParameter(gl.BLEND_EQUATION_RGB), mask: [...gl.getParameter(gl.COLOR_WRITEMASK)],
      prog: gl.getParameter(gl.CURRENT_PROGRAM), vao: gl.getParameter(gl.VERTEX_ARRAY_BINDING), ab: gl.getParameter(gl.ARRAY_BUFFER_BINDING),
      unit: gl.getParameter(gl.ACTIVE_TEXTURE), flip: gl.getParameter(gl.UNPACK_FLIP_Y_WEBGL), align: gl.getParameter(gl.UNPACK_ALIGNMENT),
      rd: gl.isEnabled(gl.RASTERIZER_DISCARD), tf: gl.getParameter(gl.TRANSFORM_FEEDBACK_BINDING),
      textures: Array.from({ length: 8 }, (_, u) => { gl.activeTexture(gl.TEXTURE0 + u); const t = gl.getParameter(gl.TEXTURE_BINDING_2D); return t; }),
      sampler: gl.getParameter(gl.SAMPLER_BINDING),
    });
    gl.depthFunc(gl.LEQUAL);
    gl.clearDepth(0.25);
    gl.depthMask(false);
    const readDepth = () => [gl.getParameter(gl.DEPTH_FUNC), gl.getParameter(gl.DEPTH_CLEAR_VALUE), gl.getParameter(gl.DEPTH_WRITEMASK)];
    const before = read(), depthBefore = readDepth();
    gl.activeTexture(gl.TEXTURE3);
    cl.resize(W, H);
    cl.update(CAM);
    /** The state given back: all of it ('all'), or all but the three values that cost a GPU round trip to read, which come back as the GL defaults. @param {ReturnType<typeof read>} got */
    const expectGivenBack = (got) => {
      if (preserveState === 'bindings') {
        expect({ ...got, src: before.src, eq: before.eq, mask: before.mask }).toEqual(before);
        expect([got.src, got.eq, got.mask]).toEqual([gl.ONE, gl.FUNC_ADD, [true, true, true, true]]);
      } else expect(got).toEqual(before);
    };
    const after = read();
    expectGivenBack(after);
    expect(readDepth()).toEqual(depthBefore); // update() draws no depth
    // depthPrepass(): the same, and the depth state, also a round trip to read, is left as the
    // pre-pass drew with it ('bindings') or given back ('all')
    for (const reversed of [false, true]) {
      gl.colorMask(true, false, true, false); gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA); gl.blendEquation(gl.FUNC_SUBTRACT);
      gl.depthFunc(gl.LEQUAL); gl.clearDepth(0.25); gl.depthMask(false);
      gl.activeTexture(gl.TEXTURE3);
      const depth = cl.depthPrepass((g) => g.drawArrays(g.TRIANGLES, 0, 3), { reversed });
      cl.update({ ...CAM, depth });
      expectGivenBack(read());
      expect(readDepth()).toEqual(preserveState === 'all' ? depthBefore : reversed ? [gl.GREATER, 0, true] : [gl.LESS, 1, true]);
    }
    expect(after.textures.every((t) => t === tex)).toBe(true);
    expect(gl.getError()).toBe(gl.NO_ERROR);
    cl.dispose();
  });
});

test('the active texture unit is found without the ACTIVE_TEXTURE query, past our units too, its binding given back', () => {
  // Firefox answers that one query in the GPU process (a synchronous round trip every frame):
  // update() and depthPrepass() find the unit with a probe texture of their own (gl/state.js).
  const { gl } = makeContext(W, H);
  const cl = createClusteredLighting(gl, { maxLights: 64, checkErrors: true });
  cl.setLights(plazaLights(64));
  cl.resize(W, H);
  const tex = gl.createTexture();
  const prog = twgl.createProgram(gl, ['#version 300 es\nvoid main(){gl_Position=vec4(0);}', '#version 300 es\nprecision highp float;out vec4 o;void main(){o=vec4(1);}']);
  gl.useProgram(prog); // the pre-pass's draw below needs one
  const get = gl.getParameter.bind(gl);
  let asked = 0;
  gl.getParameter = (/** @type {number} */ p) => { if (p === gl.ACTIVE_TEXTURE) asked++; return get(p); };
  const maxUnits = get(gl.MAX_COMBINED_TEXTURE_IMAGE_UNITS);
  for (const [unit, bound] of [[0, null], [3, tex], [9, null], [15, tex], [maxUnits - 1, tex]]) {
    gl.activeTexture(gl.TEXTURE0 + unit);
    gl.bindTexture(gl.TEXTURE_2D, bound);
    asked = 0;
    cl.update({ ...CAM, view: CAM.view.map((v, k) => (k === 12 ? v + unit * 1e-3 : v)) }); // a new view: the passes run
    const depth = cl.depthPrepass((g) => g.drawArrays(g.TRIANGLES, 0, 3));
    cl.update({ ...CAM, depth });
    expect([asked, get(gl.ACTIVE_TEXTURE) - gl.TEXTURE0, get(gl.TEXTURE_BINDING_2D)], `unit ${unit}`).toEqual([0, unit, bound]);
    gl.bindTexture(gl.TEXTURE_2D, null);
  }
  gl.getParameter = get;
  expect(gl.getError()).toBe(gl.NO_ERROR);
  cl.dispose();
  gl.deleteTexture(tex); gl.deleteProgram(prog);
});

test('resize() after a frame that left our textures bound does not rebind deleted ones', () => {
  const { raw: gl, cl } = plazaSetup(256, { checkErrors: true });
  const r = createSceneRenderer(gl, cl, plazaMesh());
  renderPixels(gl, r, { viewProj: cam.viewProj, eye: cam.eye }); // twgl leaves the chunk's textures on units 0..5
  cl.resize(W + 8, H + 4); // reallocates (deletes) them
  expect(gl.getError()).toBe(gl.NO_ERROR);
  cl.update(CAM2);
  expect(gl.getError()).toBe(gl.NO_ERROR);
  r.dispose(); cl.dispose();
});

test('an application program deleted while current does not trip update()', () => {
  const { gl } = makeContext(W, H);
  const cl = createClusteredLighting(gl, { maxLights: 64, checkErrors: true });
  cl.setLights(plazaLights(64));
  cl.resize(W, H);
  const prog = twgl.createProgram(gl, ['#version 300 es\nvoid main(){gl_Position=vec4(0);}', '#version 300 es\nprecision highp float;out vec4 o;void main(){o=vec4(1);}']);
  gl.useProgram(prog);
  gl.deleteProgram(prog); // still current, flagged for deletion
  cl.update(CAM);
  cl.update(CAM);
  expect(gl.getError()).toBe(gl.NO_ERROR);
  expect(gl.getParameter(gl.CURRENT_PROGRAM)).toBeNull();
  cl.dispose();
});

describe('dispose()', () => {
  test('deletes every GL object the module created, once', async () => {
    const { raw, w, cl } = countedSetup(300);
    cl.resize(W + 17, H + 5); // reallocates the grid-sized targets
    cl.update(CAM);
    await cl.readClusters();
    const created = {}, deleted = {};
    for (const [k, v] of w.calls) {
      const m = /^(create|delete)(Texture|Buffer|Framebuffer|VertexArray|TransformFeedback|Program|Shader|Query)$/.exec(k);
      if (m) (m[1] === 'create' ? created : deleted)[m[2]] = v;
    }
    expect(Object.keys(created).length).toBeGreaterThan(4);
    const live = cl.info.liveObjects;
    expect(live).toBeGreaterThan(10);
    w.reset();
    cl.dispose();
    for (const [k, v] of w.calls) {
      const m = /^delete(\w+)$/.exec(k);
      if (m) deleted[m[1]] = (deleted[m[1]] || 0) + v;
    }
    expect(deleted).toEqual(created);
    w.reset();
    cl.dispose(); // idempotent
    expect(w.total()).toBe(0);
    expect(() => cl.update(CAM)).toThrow(StateError);
    expect(raw.getError()).toBe(raw.NO_ERROR);
  });
});

describe('shader failures', () => {
  test('name the pass and file and show the numbered source at the failing line', () => {
    const { gl } = makeContext(8, 8);
    const res = createTracker(gl);
    const broken = { ...sources, 'bad.vert': '#version 300 es\n#include "common"\nvoid main() {\n  gl_Position = vec4(undefinedThing);\n}\n' };
    let err;
    try { buildProgram(gl, res, { pass: 'myPass', vert: 'bad.vert', frag: 'discard.frag', sources: broken }); } catch (e) { err = e; }
    expect(err).toBeInstanceOf(ShaderError);
    expect(err.pass).toBe('myPass');
    expect(err.file).toBe('bad.vert');
    expect(err.message).toMatch(/myPass: vertex shader bad.vert failed to compile at bad.vert:4/);
    expect(err.message).toMatch(/>>\s+\d+ bad.vert:4\s+\|\s+gl_Position = vec4\(undefinedThing\);/);
    expect(res.live()).toBe(0); // nothing leaked
    expect(gl.getError()).toBe(gl.NO_ERROR);
  });
});

describe('lights that live on the GPU', () => {
  test.each(['texture', 'buffer'])('a %s the application fills gives the same lists, with no light upload', async (kind) => {
    const n = 700; // two rows of the store, the second partial
    const { gl } = makeContext(W, H);
    const cpu = createClusteredLighting(gl, { maxLights: 1024, checkErrors: true });
    cpu.setLights(plazaLights(n));
    cpu.resize(W, H);
    cpu.update(CAM);
    const want = await cpu.readClusters();
    const packed = cpu.packedLights.slice(0, n * LIGHT_FLOATS);
    const rows = Math.ceil(n / LIGHTS_PER_ROW);
    const gpu = createClusteredLighting(gl, { maxLights: 1024, checkErrors: true });
    gpu.resize(W, H);
    let src;
    if (kind === 'texture') {
      const t = gl.createTexture();
      gl.bindTexture(gl.TEXTURE_2D, t);
      const full = new Float32Array(rows * LIGHTS_PER_ROW * LIGHT_FLOATS);
      full.set(packed);
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, 3 * LIGHTS_PER_ROW, rows, 0, gl.RGBA, gl.FLOAT, full);
      src = { texture: t, count: n };
    } else {
      const b = gl.createBuffer();
      gl.bindBuffer(gl.ARRAY_BUFFER, b);
      gl.bufferData(gl.ARRAY_BUFFER, packed, gl.STATIC_DRAW); // exactly n lights, no padding
      gl.bindBuffer(gl.ARRAY_BUFFER, null);
      src = { buffer: b, count: n };
    }
    gpu.useGpuLights(src);
    expect(gpu.lightCount).toBe(n);
    gpu.update(CAM);
    const got = await gpu.readClusters();
    expect(Array.from(got.counts)).toEqual(Array.from(want.counts));
    expect(got.lists).toEqual(want.lists);
    expect(gl.getError()).toBe(gl.NO_ERROR);
    cpu.dispose(); gpu.dispose();
  });
});

describe('overflow never drops a light', () => {
  test.each([30, 126])('a cluster with 600 lights (capacity %i) renders like brute force', async (capacity) => {
    const { gl } = makeContext(W, H);
    const cl = createClusteredLighting(gl, { maxLights: 1024, maxLightsPerCluster: capacity, checkErrors: true });
    const lights = [];
    for (let i = 0; i < 600; i++) {
      const a = i * 2.39996, rr = 0.3 * Math.sqrt(i / 600);
      lights.push({ position: [rr * Math.cos(a), 0.3 + 0.002 * i, 20 + rr * Math.sin(a)], range: 6, color: [0.02, 0.015 + (i % 7) * 0.002, 0.01], intensity: 1 });
    }
    cl.setLights(lights);
    cl.resize(W, H);
    const c = camera({ eye: [0, 4, 30], target: [0, 0, 20], aspect: W / H });
    cl.update({ view: c.view, projection: c.projection });
    const stats = (await cl.readClusters()).stats;
    expect(stats.maxPerCluster).toBeGreaterThanOrEqual(500);
    expect(stats.overflowed).toBeGreaterThan(0);
    const r = createSceneRenderer(gl, cl, plazaMesh());
    const a = renderPixels(gl, r, { viewProj: c.viewProj, eye: c.eye, mode: 0 });
    const b = renderPixels(gl, r, { viewProj: c.viewProj, eye: c.eye, mode: 1 });
    const cmp = compareImages(a, b);
    expect(cmp.litFraction).toBeGreaterThan(0.05);
    expect(cmp.maxDiff).toBeLessThanOrEqual(1);
    expect(cmp.identicalFraction).toBeGreaterThanOrEqual(0.9999);
    expect(gl.getError()).toBe(gl.NO_ERROR);
    r.dispose(); cl.dispose();
  });
});

describe('binding without twgl', () => {
  test.each(['auto', 'off'])('the chunk samples exactly the textures it names (depthCulling %s): no stray sampler on an application\'s unit', (depthCulling) => {
    const { raw: gl, cl } = plazaSetup(64, { depthCulling });
    const r = createSceneRenderer(gl, cl, plazaMesh());
    const p = r.programInfo.program;
    const samplers = [];
    for (let i = 0; i < gl.getProgramParameter(p, gl.ACTIVE_UNIFORMS); i++) {
      const u = gl.getActiveUniform(p, i);
      if (![gl.FLOAT, gl.FLOAT_VEC2, gl.FLOAT_VEC3, gl.FLOAT_VEC4, gl.INT, gl.INT_VEC4, gl.FLOAT_MAT4].includes(u.type)) samplers.push(u.name);
    }
    expect(samplers.sort()).toEqual([...cl.textureUniforms].sort());
    expect(gl.getError()).toBe(gl.NO_ERROR);
    r.dispose(); cl.dispose();
  });

  test('bindUniforms() on a raw WebGL2 program renders the same image as twgl.setUniforms', () => {
    const { raw: gl, cl } = plazaSetup(256, { checkErrors: true });
    const r = createSceneRenderer(gl, cl, plazaMesh());
    const viaTwgl = renderPixels(gl, r, { viewProj: cam.viewProj, eye: cam.eye });
    const raw = {
      draw(f) {
        const p = r.programInfo.program;
        gl.useProgram(p);
        twgl.setBuffersAndAttributes(gl, r.programInfo, r.vertexArrayInfo);
        const next = cl.bindUniforms(p, 2);
        expect(next).toBe(2 + cl.textureUniforms.length);
        gl.uniformMatrix4fv(gl.getUniformLocation(p, 'uViewProj'), false, f.viewProj);
        gl.uniform3fv(gl.getUniformLocation(p, 'uEye'), f.eye);
        gl.uniform3fv(gl.getUniformLocation(p, 'uAlbedo'), [0.8, 0.8, 0.8]);
        gl.uniform1f(gl.getUniformLocation(p, 'uRoughness'), 0.6);
        gl.uniform1f(gl.getUniformLocation(p, 'uMetallic'), 0);
        gl.uniform1f(gl.getUniformLocation(p, 'uExposure'), 1);
        gl.uniform1f(gl.getUniformLocation(p, 'uAlpha'), 1);
        gl.uniform1i(gl.getUniformLocation(p, 'uMode'), 0);
        twgl.drawBufferInfo(gl, r.vertexArrayInfo);
      },
    };
    const viaRaw = renderPixels(gl, raw, { viewProj: cam.viewProj, eye: cam.eye });
    expect(compareImages(viaRaw, viaTwgl).diffPixels).toBe(0);
    expect(compareImages(viaRaw, viaTwgl).litFraction).toBeGreaterThan(0.2);
    expect(forwardFragment(cl.glsl)).toContain('clShade(s)');
    expect(gl.getError()).toBe(gl.NO_ERROR);
    r.dispose(); cl.dispose();
  });
});
