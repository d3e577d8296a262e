// Depth-aware culling: the scene's depth (a pre-pass run by the module) gives every tile the
// depths its lists serve, and its clusters refine the slices over them, on the GPU. The image
// stays equal to brute force (opaque, and transparent surfaces in front, which the mask walk
// shades), the lists have no false negative against the reference with the same tiles, and they
// get shorter.
import { describe, expect, test } from 'vitest';
import { createClusteredLighting } from '../src/index.js';
import { compareLists, makeGrid, referenceCull, viewLights } from '../src/reference/index.js';
import { plazaLights, plazaMesh } from '../scenes/plaza.js';
import { addBox } from '../scenes/geometry.js';
import { createSceneRenderer } from '../scenes/renderer.js';
import { camera, compareImages, glassOverOpaque, makeContext, renderPixels } from './helpers/gpu.js';
import { createHarness } from './helpers/harness.js';

/** Mean lights the forward pass walks per fragment: each fragment's cluster count (overflow-free scenes). */
async function evaluatedPerFragment(gl, cl, mesh, cam) {
  const ids = createHarness(gl, cl, mesh, W, H).ids({ viewProj: cam.viewProj, eye: cam.eye, viewport: [W, H] });
  const { counts } = await cl.readClusters();
  let sum = 0, n = 0;
  for (let p = 0; p < W * H; p++) if (ids[4 * p + 3]) { sum += counts[ids[4 * p + 3] - 1]; n++; }
  return sum / n;
}

const W = 96, H = 64;


describe.each(['behind', 'range'])('depthCulling "%s"', (mode) => {
  test.each([
    ['plaza, 2,048 lights', [0, 12, 40], [0, 0, 0]],
    ['deep street view, 2,048 lights', [0.3, 1.6, 48], [0.3, 1.2, 0]],
  ])('%s: same image as brute force, no false negative, shorter lists', async (_, eye, target) => {
    const { gl } = makeContext(W, H);
    const cam = camera({ eye, target, aspect: W / H });
    const lights = plazaLights(2048);
    const mesh = plazaMesh();
    const make = (depthCulling) => {
      const cl = createClusteredLighting(gl, { maxLights: 2048, tileSize: 16, slices: 16, depthCulling, checkErrors: true });
      cl.setLights(lights);
      cl.resize(W, H);
      return cl;
    };
    const plain = make('off'), cl = make(mode);
    plain.update({ view: cam.view, projection: cam.projection });
    const r = createSceneRenderer(gl, cl, mesh), rp = createSceneRenderer(gl, plain, mesh);
    const depth = cl.depthPrepass(r.drawDepth(cam.viewProj));
    cl.update({ view: cam.view, projection: cam.projection, depth });
    const a = renderPixels(gl, r, { viewProj: cam.viewProj, eye: cam.eye, mode: 0 });
    const b = renderPixels(gl, r, { viewProj: cam.viewProj, eye: cam.eye, mode: 1 });
    const c = renderPixels(gl, rp, { viewProj: cam.viewProj, eye: cam.eye, mode: 0 });
    expect(compareImages(a, b).diffPixels).toBe(0);
    expect(compareImages(a, c).diffPixels).toBe(0);
    expect(compareImages(a, b).litFraction).toBeGreaterThan(0.2);
    // lists against the reference with the same depth rules, on the grid the GPU chose
    const got = await cl.readClusters(), db = await cl.readDepthBounds();
    const g = makeGrid({ width: W, height: H, tileSize: 16, slices: 16, near: got.grid.near, far: got.grid.far, projection: cam.projection });
    expect(g).toEqual(got.grid);
    const vl = viewLights(cam.view, cl.packedLights, lights.length);
    const ref = referenceCull(g, vl, db.tiles);
    const cmp = compareLists(ref, { ...got, capacity: cl.capacity });
    expect(cmp.examples).toEqual([]);
    expect(cmp.falseNegatives).toBe(0);
    const before = await evaluatedPerFragment(gl, plain, mesh, cam), after = await evaluatedPerFragment(gl, cl, mesh, cam);
    console.log(`depth ${mode}, ${_}: lights evaluated per fragment ${before.toFixed(2)} -> ${after.toFixed(2)} (${(after / before).toFixed(3)}x), ` +
      `light-cluster pairs ${(await plain.readClusters()).stats.lightClusterPairs} -> ${got.stats.lightClusterPairs}, ` +
      `false-positive ratio vs depth reference ${cmp.falsePositiveRatio.toFixed(4)}`);
    expect(after).toBeLessThan(before);
    expect(gl.getError()).toBe(gl.NO_ERROR);
    r.dispose(); rp.dispose(); cl.dispose(); plain.dispose();
  });
});

test('glass in front of the sky (pixels without geometry in the depth) is shaded right in every mode', () => {
  // A fragment behind its tile's depths is hidden only where its own pixel shows geometry: glass
  // seen against the sky lies beyond the tile's depths and is visible (a tile with such pixels
  // must walk the masks there, not take its last list).
  const cam = camera({ eye: [0, 0.5, 30], target: [0, 8, 20], aspect: W / H });
  for (const depthCulling of /** @type {const} */ (['auto', 'behind'])) {
    const { gl } = makeContext(W, H);
    const cl = createClusteredLighting(gl, { maxLights: 1024, tileSize: 16, slices: 16, depthCulling, checkErrors: true });
    cl.setLights(plazaLights(1024, { range: 5 }));
    cl.resize(W, H);
    // a thin post 2 m from the eye: its tiles' depths end there, the glass behind it is 4-8 m away
    const cmp = glassOverOpaque(gl, cl, addBox(plazaMesh(), [0.3, 3, 28], [0.15, 6, 0.15]), cam);
    console.log(`glass against the sky, depthCulling ${depthCulling}: ${cmp.diffPixels} px differ from brute force, lit ${(100 * cmp.litFraction).toFixed(1)} %`);
    expect(cmp.diffPixels).toBe(0);
    expect(cmp.litFraction).toBeGreaterThan(0.05);
    expect(gl.getError()).toBe(gl.NO_ERROR);
    cl.dispose();
  }
});

test('"behind" keeps transparent surfaces in front of the opaque depth right', () => {
  const { gl } = makeContext(W, H);
  const cam = camera({ eye: [0, 4, 30], target: [0, 1, 0], aspect: W / H });
  const cl = createClusteredLighting(gl, { maxLights: 1024, tileSize: 16, slices: 16, depthCulling: 'behind', checkErrors: true });
  cl.setLights(plazaLights(1024, { range: 5 }));
  cl.resize(W, H);
  const cmp = glassOverOpaque(gl, cl, plazaMesh(), cam);
  expect(cmp.diffPixels).toBe(0);
  expect(cmp.litFraction).toBeGreaterThan(0.2);
  expect(gl.getError()).toBe(gl.NO_ERROR);
  cl.dispose();
});

test('without a depth this frame, depth culling changes nothing', async () => {
  const { gl } = makeContext(W, H);
  const cam = camera({ eye: [0, 12, 40], target: [0, 0, 0], aspect: W / H });
  const lists = [];
  for (const depthCulling of ['off', 'range']) {
    const cl = createClusteredLighting(gl, { maxLights: 512, tileSize: 16, slices: 16, depthCulling, checkErrors: true });
    cl.setLights(plazaLights(512));
    cl.resize(W, H);
    cl.update({ view: cam.view, projection: cam.projection });
    lists.push((await cl.readClusters()).lists);
    if (depthCulling === 'off') expect(() => cl.update({ view: cam.view, projection: cam.projection, depth: { texture: gl.createTexture() } })).toThrow(/created with depthCulling "off"; create it with "auto" \(the default\), "range" or "behind"/);
    cl.dispose();
  }
  expect(lists[1]).toEqual(lists[0]);
  expect(gl.getError()).toBe(gl.NO_ERROR);
});
