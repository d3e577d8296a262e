// The "cpu" culling mode (the classic approach, kept for comparison) and the per-pass GPU timers.
import { describe, expect, test } from 'vitest';
import { createClusteredLighting, StateError } from '../src/index.js';
import { compareLists, referenceCull, viewLights } from '../src/reference/index.js';
import { plazaLights, plazaMesh } from '../scenes/plaza.js';
import { createSceneRenderer } from '../scenes/renderer.js';
import { camera, compareImages, makeContext, renderPixels } from './helpers/gpu.js';

const W = 64, H = 48;

/**
 * Frames of the plaza view, the camera 1 mm further each, until `done()` (the statistics the grid
 * follows come back frames later) or 120 frames; then one frame of the fixed view, whose camera it returns.
 * @param {any} cl @param {number} aspect @param {() => boolean} done
 */
async function framesUntil(cl, aspect, done) {
  for (let f = 0; f < 120 && !done(); f++) {
    const c = camera({ eye: [f * 0.001, 12, 40], target: [0, 0, 0], aspect });
    cl.update({ view: c.view, projection: c.projection });
    await new Promise((r) => setTimeout(r, 20));
  }
  const c = camera({ eye: [0, 12.5, 40], target: [0, 0, 0], aspect });
  cl.update({ view: c.view, projection: c.projection });
  return c;
}

describe('culling "cpu"', () => {
  test.each([
    ['plaza 2048 lights', plazaLights(2048), camera({ eye: [0, 12, 40], target: [0, 0, 0], aspect: W / H })],
    ['600 lights in one cluster (overflow)', Array.from({ length: 600 }, (_, i) => ({
      position: [0.3 * Math.sqrt(i / 600) * Math.cos(i * 2.4), 0.3 + 0.002 * i, 20 + 0.3 * Math.sqrt(i / 600) * Math.sin(i * 2.4)],
      range: 6, color: [0.02, 0.02, 0.01] })), camera({ eye: [0, 4, 30], target: [0, 0, 20], aspect: W / H })],
    // at most 3 mask words in either format: no occupancy pass, the uploaded masks walked word by word
    ['90 lights in one cluster (overflow, no occupancy pass)', Array.from({ length: 90 }, (_, i) => ({
      position: [0.3 * Math.sqrt(i / 90) * Math.cos(i * 2.4), 0.3 + 0.01 * i, 20 + 0.3 * Math.sqrt(i / 90) * Math.sin(i * 2.4)],
      range: 6, color: [0.05, 0.05, 0.03] })), camera({ eye: [0, 4, 30], target: [0, 0, 20], aspect: W / H })],
  ])('%s: same records as the reference, same image as GPU culling and brute force', async (name, lights, cam) => {
    const { gl } = makeContext(W, H);
    const cl = createClusteredLighting(gl, { maxLights: 2048, tileSize: 16, slices: 16, maxLightsPerCluster: 30, checkErrors: true });
    cl.setLights(lights);
    cl.resize(W, H);
    const r = createSceneRenderer(gl, cl, plazaMesh());
    cl.update({ view: cam.view, projection: cam.projection });
    const gpuImage = renderPixels(gl, r, { viewProj: cam.viewProj, eye: cam.eye, mode: 0 });
    const brute = renderPixels(gl, r, { viewProj: cam.viewProj, eye: cam.eye, mode: 1 });
    cl.setCulling('cpu');
    cl.update({ view: cam.view, projection: cam.projection });
    const cpuImage = renderPixels(gl, r, { viewProj: cam.viewProj, eye: cam.eye, mode: 0 });
    const got = await cl.readClusters();
    const ref = referenceCull(got.grid, viewLights(cam.view, cl.packedLights, lights.length));
    const cmp = compareLists(ref, { ...got, capacity: cl.capacity });
    expect(cmp.falseNegatives).toBe(0);
    expect(cmp.extraPairs).toBe(0);
    if (name.includes('overflow')) expect(got.stats.overflowed).toBeGreaterThan(0); // the masks uploaded and walked
    expect(compareImages(cpuImage, gpuImage).diffPixels).toBe(0);
    expect(compareImages(cpuImage, brute).diffPixels).toBe(0);
    expect(compareImages(cpuImage, brute).litFraction).toBeGreaterThan(0.05);
    expect(gl.getError()).toBe(gl.NO_ERROR);
    r.dispose(); cl.dispose();
  });

  test('the automatic capacity follows the CPU lists too: no cluster overflows once it has grown', async () => {
    const { gl } = makeContext(W, H);
    const cl = createClusteredLighting(gl, { maxLights: 4096, tileSize: 16, culling: 'cpu', checkErrors: true });
    cl.setLights(plazaLights(4096));
    cl.resize(W, H);
    const start = cl.capacity;
    const c = await framesUntil(cl, W / H, () => cl.capacity !== start);
    const got = await cl.readClusters();
    console.log(`cpu culling, 4,096 plaza lights: capacity ${start} -> ${cl.capacity}, fullest cluster ${got.stats.maxPerCluster}, overflowed ${got.stats.overflowed}`);
    expect(cl.capacity).toBeGreaterThan(start);
    expect(got.stats.overflowed).toBe(0);
    expect(gl.getError()).toBe(gl.NO_ERROR);
    cl.dispose();
  });

  test('refuses GPU-resident lights, by name', () => {
    const { gl } = makeContext(8, 8);
    const cl = createClusteredLighting(gl, { maxLights: 8, culling: 'cpu' });
    expect(() => cl.useGpuLights({ buffer: gl.createBuffer(), count: 1 })).toThrow(StateError);
    expect(() => cl.setCulling(/** @type {any} */ ('fast'))).toThrow('culling="fast", must be one of "gpu", "cpu"');
    cl.dispose();
  });
});

describe('gpuTimers', () => {
  test('per-pass GPU milliseconds arrive frames later without a wait (where the extension exists)', async () => {
    const { gl } = makeContext(W, H);
    const cl = createClusteredLighting(gl, { maxLights: 1024, gpuTimers: true, checkErrors: true });
    cl.setLights(plazaLights(1024));
    cl.resize(W, H);
    const cam = camera({ eye: [0, 12, 40], target: [0, 0, 0], aspect: W / H });
    const hasExt = !!gl.getExtension('EXT_disjoint_timer_query_webgl2');
    expect(cl.info.gpuTimers).toBe(hasExt);
    const px = new Uint8Array(4);
    for (let f = 0; f < 40 && !cl.gpuTimes; f++) {
      const c = camera({ eye: [f * 0.01, 12, 40], target: [0, 0, 0], aspect: W / H }); // a moving camera: every frame runs
      cl.update({ view: c.view, projection: c.projection });
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
      await new Promise((r) => setTimeout(r, 20));
    }
    if (!hasExt) { expect(cl.gpuTimes).toBeNull(); return; }
    const t = cl.gpuTimes;
    expect(t).not.toBeNull();
    for (const k of ['upload', 'lightBounds', 'lightRaster', 'sliceLevels', 'occupancy', 'compact', 'total']) {
      expect(typeof t[k]).toBe('number');
      expect(t[k]).toBeGreaterThanOrEqual(0);
    }
    const parts = Object.entries(t).filter(([k]) => k !== 'frame' && k !== 'total');
    expect(t.total).toBeCloseTo(parts.reduce((s, [, v]) => s + v, 0), 6);
    expect(gl.getError()).toBe(gl.NO_ERROR);
    cl.dispose();
  });
});

describe('the automatic grid', () => {
  test('the automatic tile size doubles while the lights are sparse and comes back when they are dense; the lists are exact on both grids', async () => {
    const w = 160, h = 90; // automatic tile 11 px, doubled 22
    const { gl } = makeContext(w, h);
    const cl = createClusteredLighting(gl, { maxLights: 4096, checkErrors: true });
    cl.resize(w, h);
    const sizes = [];
    for (const n of [32, 4096]) {
      const lights = plazaLights(n);
      cl.setLights(lights);
      const first = cl.info.grid.tileSize;
      const c = await framesUntil(cl, w / h, () => cl.info.grid.tileSize !== first);
      const got = await cl.readClusters();
      const cmp = compareLists(referenceCull(got.grid, viewLights(c.view, cl.packedLights, n)), { ...got, capacity: cl.capacity });
      expect(cmp.examples).toEqual([]);
      expect(cmp.falseNegatives).toBe(0); // (GPU lists may hold a few extra pairs: float32 tests err outwards)
      expect(cmp.unordered).toBe(0);
      sizes.push([cl.info.grid.tileSize, got.stats.meanPerNonEmpty, cl.info.grid.slices, got.grid.slices]);
    }
    console.log(`automatic tile size, ${w}x${h}: 32 plaza lights ${sizes[0][0]} px x ${sizes[0][2]} slices (${sizes[0][1].toFixed(1)} entries a non-empty cluster), 4,096: ${sizes[1][0]} px x ${sizes[1][2]} (${sizes[1][1].toFixed(1)})`);
    expect(sizes.map((v) => v[0])).toEqual([22, 11]);
    expect(sizes.map((v) => v[2])).toEqual([32, 64]); // the automatic slices halve with the doubled tiles
    expect(sizes.map((v) => v[3])).toEqual([32, 64]); // and the lists read back were made on that grid
    expect(gl.getError()).toBe(gl.NO_ERROR);
    cl.dispose();
  });
});
