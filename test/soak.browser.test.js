// Soak: 2,000 frames of random churn (lights added, removed, moved, retyped, resized; the camera
// moving; the canvas resized), with a brute-force comparison and a reference-list check every
// 100 frames. Zero mismatches, a constant number of live GL objects, a bounded JS heap.
import { expect, test } from 'vitest';
import { StateError, createClusteredLighting } from '../src/index.js';
import { compareLists, referenceCull, viewLights } from '../src/reference/index.js';
import { mulberry32 } from '../scenes/random.js';
import { plazaMesh } from '../scenes/plaza.js';
import { createSceneRenderer } from '../scenes/renderer.js';
import { camera, compareImages, makeContext, renderPixels } from './helpers/gpu.js';

const FRAMES = 2000, EVERY = 100, MAX = 512;

test(`${FRAMES} frames of churn, brute-force checked every ${EVERY}`, async () => {
  const r = mulberry32(2024);
  const sizes = [[40, 30], [48, 24], [32, 32], [56, 40]];
  const { gl, canvas } = makeContext(40, 30);
  const cl = createClusteredLighting(gl, { maxLights: MAX, tileSize: 8, slices: 12, maxLightsPerCluster: 14, checkErrors: true });
  const randomLight = () => (r() < 0.3
    ? { type: 'spot', position: [80 * r() - 40, 0.3 + 4 * r(), 80 * r() - 40], direction: [r() - 0.5, -1, r() - 0.5], range: 1 + 8 * r(), color: [r(), r(), r()], intensity: 3 * r(), outerConeAngle: 0.1 + 1.4 * r(), innerConeAngle: 0.05 }
    : { position: [80 * r() - 40, 0.3 + 4 * r(), 80 * r() - 40], range: 0.5 + 7 * r(), color: [r(), r(), r()], intensity: 2 * r() });
  const lights = Array.from({ length: 200 }, randomLight);
  cl.setLights(lights);
  let renderer = createSceneRenderer(gl, cl, plazaMesh());
  let size = sizes[0], live = null, checks = 0, mismatches = 0, pairs = 0;
  const heap = [];
  for (let f = 1; f <= FRAMES; f++) {
    const k = r();
    if (k < 0.15 && lights.length < MAX - 8) { const add = Array.from({ length: 1 + Math.floor(r() * 8) }, randomLight); cl.setLights(add, lights.length); lights.push(...add); cl.setLightCount(lights.length); }
    else if (k < 0.3 && lights.length > 10) { lights.length -= 1 + Math.floor(r() * 8); cl.setLightCount(lights.length); }
    else if (k < 0.5) { const i = Math.floor(r() * lights.length); lights[i] = { ...lights[i], position: lights[i].position.map((v) => v + r() - 0.5) }; cl.setLight(i, lights[i]); }
    else if (k < 0.6) { const i = Math.floor(r() * lights.length); lights[i] = randomLight(); cl.setLight(i, lights[i]); } // retyped
    else if (k < 0.7) { const i = Math.floor(r() * lights.length); lights[i] = { ...lights[i], range: 0.2 + 10 * r() }; cl.setLight(i, lights[i]); }
    if (f % 250 === 0) { size = sizes[(f / 250) % sizes.length]; canvas.width = size[0]; canvas.height = size[1]; }
    cl.resize(size[0], size[1]);
    const a = f * 0.01;
    const cam = camera({ eye: [30 * Math.sin(a), 6 + 5 * Math.sin(a * 3), 30 * Math.cos(a)], target: [5 * Math.sin(a * 2), 0, 0], aspect: size[0] / size[1] });
    cl.update({ view: cam.view, projection: cam.projection });
    if (f % EVERY) continue;
    checks++;
    const clustered = renderPixels(gl, renderer, { viewProj: cam.viewProj, eye: cam.eye, mode: 0 });
    const brute = renderPixels(gl, renderer, { viewProj: cam.viewProj, eye: cam.eye, mode: 1 });
    const cmp = compareImages(clustered, brute);
    if (cmp.maxDiff > 1 || cmp.identicalFraction < 0.9999) mismatches++;
    const got = await cl.readClusters();
    const lists = compareLists(referenceCull(got.grid, viewLights(cam.view, cl.packedLights, lights.length)), { ...got, capacity: cl.capacity });
    expect(lists.falseNegatives, `frame ${f}`).toBe(0);
    pairs += lists.refPairs;
    if (live === null && f >= 2 * EVERY) live = cl.info.liveObjects;
    if (live !== null) expect(cl.info.liveObjects, `live GL objects at frame ${f}`).toBe(live);
    const mem = /** @type {any} */ (performance).memory;
    if (mem) heap.push(mem.usedJSHeapSize);
    expect(gl.getError()).toBe(gl.NO_ERROR);
  }
  console.log(`soak: ${FRAMES} frames, ${checks} brute-force checks, ${mismatches} mismatches, ${pairs} reference pairs checked, ` +
    `${live} live GL objects throughout, JS heap ${heap.length ? `${(heap[0] / 1e6).toFixed(1)} -> ${(heap[heap.length - 1] / 1e6).toFixed(1)} MB (max ${(Math.max(...heap) / 1e6).toFixed(1)})` : 'not measurable here'}`);
  expect(checks).toBe(FRAMES / EVERY);
  expect(mismatches).toBe(0);
  // Bounded: the heap at the end is not growing with the frame count (GC is not forced, so allow slack).
  if (heap.length > 4) expect(Math.max(...heap.slice(-5))).toBeLessThan(2 * heap[1] + 64e6);
  renderer.dispose();
  cl.dispose();
  // Disposed, the object answers nothing (api.browser.test.js counts that dispose() deletes every object it made).
  expect(() => cl.info).toThrow(StateError);
}, 600_000);
