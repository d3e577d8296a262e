// GPU cluster lists, read back, against the CPU reference culler's exact lists.
import { afterAll, describe, expect, test } from 'vitest';
import { createClusteredLighting } from '../src/index.js';
import { compareLists, makeGrid, referenceCull, viewLights } from '../src/reference/index.js';
import { clusterCoords, clusterSlices, plainTile } from '../src/reference/grid.js';
import { lightPartMask } from '../src/reference/bounds.js';
import { TILE_PARTS } from '../passes/layout.js';
import { OCCUPANCY_MIN_WORDS } from '../passes/occupancy.js';
import { plazaLights, plazaMesh } from '../scenes/plaza.js';
import { createSceneRenderer } from '../scenes/renderer.js';
import { camera, compareImages, makeContext, renderPixels } from './helpers/gpu.js';
import { randomScene } from './helpers/scenes.js';
import { mulberry32 } from '../scenes/random.js';

const SEEDS = Array.from({ length: 24 }, (_, i) => i + 1);

/**
 * Entries whose mask of the tile's parts is wrong: missing a part the exact sphere meets
 * (float64, no margin: a light lost there), or, for a light of the reference list, holding a part
 * that even a sphere grown by 2^-8 of (r + |c|) misses (a mask no tighter than the margins
 * allow; the few lights the GPU's margins add to a list may hold any part).
 */
function wrongParts(g, vl, got, ref) {
  const tile = plainTile(g), wrong = [];
  got.lists.forEach((list, c) => {
    const [tx, ty, j] = clusterCoords(g, c), { d0, d1 } = clusterSlices(g, tile, j);
    list.forEach((i, k) => {
      const exact = lightPartMask(g, tx, ty, TILE_PARTS, d0, d1, vl[i], 0);
      const loose = ref.lists[c].includes(i) ? lightPartMask(g, tx, ty, TILE_PARTS, d0 * (1 - 2 ** -12), d1 * (1 + 2 ** -12), vl[i], 2 ** -8) : (1 << (TILE_PARTS * TILE_PARTS)) - 1;
      const m = got.parts[c][k];
      if (((exact & ~m) || (m & ~loose)) && wrong.length < 5) wrong.push(`cluster ${c} light ${i}: mask ${m.toString(2)}, exact ${exact.toString(2)}, loose ${loose.toString(2)}`);
    });
  });
  return wrong;
}
const summary = [];

describe.each([
  { maskFormat: 'float', occupancy: true },
  { maskFormat: 'rgba8', occupancy: true },
  { maskFormat: 'rgba8', occupancy: false },
])('GPU lists equal the reference ($maskFormat, occupancy $occupancy)', (opt) => {
  test.each(SEEDS)('scene %i', async (seed) => {
    const s = randomScene(seed);
    const { gl } = makeContext(s.width, s.height);
    const cl = createClusteredLighting(gl, { maxLights: 512, tileSize: s.tileSize, slices: s.slices, maxLightsPerCluster: 126, ...opt, checkErrors: true });
    cl.setLights(s.lights);
    cl.resize(s.width, s.height);
    const cam = camera({ eye: s.eye, target: s.target, fovY: s.fovY, near: s.near, far: s.far, aspect: s.width / s.height });
    cl.update({ view: cam.view, projection: cam.projection });
    expect(gl.getError()).toBe(gl.NO_ERROR);
    const got = await cl.readClusters();
    // the grid the module used (near/far read from the float32 matrix), rebuilt independently
    const g = makeGrid({ width: s.width, height: s.height, tileSize: s.tileSize, slices: s.slices, near: got.grid.near, far: got.grid.far, projection: cam.projection });
    expect(g).toEqual(got.grid);
    const vl = viewLights(cam.view, cl.packedLights, s.lights.length);
    const ref = referenceCull(g, vl);
    const cmp = compareLists(ref, { ...got, capacity: cl.capacity });
    expect(wrongParts(g, vl, got, ref)).toEqual([]);
    summary.push({ ...opt, seed, lights: s.lights.length, clusters: cmp.clusters, refPairs: cmp.refPairs, extra: cmp.extraPairs, fp: cmp.falsePositiveRatio, cases: Object.keys(s.cases).join(',') });
    expect(cmp.examples).toEqual([]);
    expect(cmp.falseNegatives).toBe(0);
    expect(cmp.unordered).toBe(0);
    // The GPU's float32 margins may add a light at a boundary, never many.
    expect(cmp.falsePositiveRatio).toBeLessThan(1.02);
    expect(got.stats.overflowed).toBe(0);
    cl.dispose();
    expect(gl.getError()).toBe(gl.NO_ERROR);
  });
});

// Records longer than one compaction pass are made by a chain of passes (passes/compact.js), and
// a store without spots takes the compaction variant without the cone test: a dense scene whose
// clusters hold up to ~300 lights, in one instance, first point lights only, then with spots.
describe('a chain of compaction passes, with and without spots, equals the reference', () => {
  const W = 64, H = 48, TILE = 16, SLICES = 4;
  /** @param {number} seed @param {boolean} spots */
  function denseLights(seed, spots) {
    const r = mulberry32(seed);
    return Array.from({ length: 400 }, (_, i) => {
      const position = [12 * r() - 6, 6 * r() - 3, -4 - 20 * r()];
      const base = { position, color: [r(), r(), r()], intensity: 1 + r(), range: 3 + 9 * r() };
      if (!spots || i % 3) return base;
      const outer = (10 + 70 * r()) * Math.PI / 180;
      return { ...base, type: 'spot', direction: [r() - 0.5, r() - 0.5, r() - 0.5], outerConeAngle: outer, innerConeAngle: outer * 0.5 };
    });
  }
  test.each([
    { capacity: 300, note: 'no overflow: a chain of 11 passes' },
    { capacity: 57, note: 'overflow: the part that ends at the capacity counts on' },
  ])('capacity $capacity ($note)', async ({ capacity }) => {
    const { gl } = makeContext(W, H);
    const cl = createClusteredLighting(gl, { maxLights: 512, tileSize: TILE, slices: SLICES, maxLightsPerCluster: capacity, checkErrors: true });
    cl.resize(W, H);
    const cam = camera({ eye: [0, 0, 0], target: [0, 0, -1], fovY: 1.2, near: 0.1, far: 60, aspect: W / H });
    const maxSeen = [];
    // dense, dense with spots, sparse (no tile needs a second pass: the counts of the frame
    // before must not survive in the chain's state), dense again
    for (const [spots, n] of [[false, 400], [true, 400], [false, 12], [false, 400]]) {
      const lights = denseLights(7, spots).slice(0, n);
      cl.setLights(lights);
      cl.update({ view: cam.view, projection: cam.projection });
      expect(gl.getError()).toBe(gl.NO_ERROR);
      const got = await cl.readClusters();
      const g = makeGrid({ width: W, height: H, tileSize: TILE, slices: SLICES, near: got.grid.near, far: got.grid.far, projection: cam.projection });
      const ref = referenceCull(g, viewLights(cam.view, cl.packedLights, lights.length));
      const cmp = compareLists(ref, { ...got, capacity: cl.capacity });
      expect(cmp.examples).toEqual([]);
      expect(cmp.falseNegatives).toBe(0);
      expect(cmp.unordered).toBe(0);
      expect(cmp.falsePositiveRatio).toBeLessThan(1.02); // with spots, the cone test ran
      // the counts are the true ones, past the capacity too (the statistics grow the capacity from them)
      const most = Math.max(...ref.counts);
      expect(got.stats.maxPerCluster).toBeGreaterThanOrEqual(most);
      expect(got.stats.maxPerCluster).toBeLessThanOrEqual(Math.ceil(most * 1.02));
      if (capacity < most) expect(got.stats.overflowed).toBeGreaterThan(0);
      else expect(got.stats.overflowed).toBe(0);
      if (n === 400) maxSeen.push(most);
    }
    // dense enough that records span several passes of 28 entries (pass 0: 29)
    expect(Math.min(...maxSeen)).toBeGreaterThan(capacity < 100 ? capacity : 4 * 28);
    cl.dispose();
    expect(gl.getError()).toBe(gl.NO_ERROR);
  });
});

// A frame whose lights fill at most OCCUPANCY_MIN_WORDS mask words has no occupancy: the pass
// does not run and compaction, and the forward chunk's mask walk, take every word
// (passes/occupancy.js). One instance goes from few lights to many and back (the occupancy
// textures of the many must not be read for the few), each frame's lists against the reference
// and, with a capacity of 3 (clusters over it walk the masks), its image against brute force.
describe('few lights: no occupancy pass, the same lists and image', () => {
  const W = 96, H = 64, TILE = 16, SLICES = 16;
  // lights a mask word holds: 4 channels of 24 exact bits (float), of 8 (RGBA8) (glsl/masks.glsl)
  test.each([{ maskFormat: 'float', perWord: 96 }, { maskFormat: 'rgba8', perWord: 32 }])('$maskFormat masks', async ({ maskFormat, perWord }) => {
    const { gl } = makeContext(W, H);
    const few = OCCUPANCY_MIN_WORDS * perWord - 5, many = 4 * OCCUPANCY_MIN_WORDS * perWord;
    const cl = createClusteredLighting(gl, { maxLights: many, tileSize: TILE, slices: SLICES, maxLightsPerCluster: 3, maskFormat, checkErrors: true, gpuTimers: 'finish' });
    expect(cl.maskFormat).toBe(maskFormat);
    cl.resize(W, H);
    const cam = camera({ eye: [0, 12, 40], target: [0, 0, 0], aspect: W / H });
    const r = createSceneRenderer(gl, cl, plazaMesh());
    try {
      for (const n of [few, many, few]) {
        const lights = plazaLights(n, { range: 6 });
        cl.setLights(lights);
        cl.update({ view: cam.view, projection: cam.projection });
        expect(gl.getError()).toBe(gl.NO_ERROR);
        // the passes that ran (gl.finish() brackets): occupancy only for many lights
        // (the statistics pass runs in some frames only: passes/stats.js)
        expect(Object.keys(cl.gpuTimes).filter((k) => !['frame', 'total', 'stats'].includes(k)).sort())
          .toEqual(['compact', 'depthBounds', 'lightBounds', 'lightRaster', 'sliceLevels', 'upload', ...(n === few ? [] : ['occupancy'])].sort());
        const got = await cl.readClusters();
        const g = makeGrid({ width: W, height: H, tileSize: TILE, slices: SLICES, near: got.grid.near, far: got.grid.far, projection: cam.projection });
        const ref = referenceCull(g, viewLights(cam.view, cl.packedLights, n));
        const cmp = compareLists(ref, { ...got, capacity: cl.capacity });
        expect(cmp.examples).toEqual([]);
        expect(cmp.falseNegatives).toBe(0);
        expect(cmp.unordered).toBe(0);
        expect(got.stats.overflowed).toBeGreaterThan(0); // fragments there walk the masks
        const clustered = renderPixels(gl, r, { viewProj: cam.viewProj, eye: cam.eye, mode: 0 });
        const brute = renderPixels(gl, r, { viewProj: cam.viewProj, eye: cam.eye, mode: 1 });
        const img = compareImages(clustered, brute);
        console.log(`few lights (${maskFormat}, ${n}): ${JSON.stringify({ overflowed: got.stats.overflowed, ...img })}`);
        expect(img.litFraction).toBeGreaterThan(0.2);
        expect(img.maxDiff).toBeLessThanOrEqual(1);
        expect(img.identicalFraction).toBeGreaterThanOrEqual(0.9999);
        expect(gl.getError()).toBe(gl.NO_ERROR);
      }
    } finally {
      r.dispose();
      cl.dispose();
    }
    expect(gl.getError()).toBe(gl.NO_ERROR);
  });
});

afterAll(() => {
  const pairs = summary.reduce((a, s) => a + s.refPairs, 0), extra = summary.reduce((a, s) => a + s.extra, 0);
  const exact = summary.filter((s) => s.extra === 0).length;
  console.log(`lists: ${summary.length} scene runs, ${pairs} reference light-cluster pairs, ${extra} extra on the GPU ` +
    `(false-positive ratio ${((pairs + extra) / pairs).toFixed(5)}), ${exact} runs identical, 0 false negatives`);
  const cases = new Set(summary.flatMap((s) => s.cases.split(',')));
  console.log('cases covered:', [...cases].sort().join(', '));
});

// The GPU keeps the lights in spatial order (lightOrder 'spatial', the default: src/lightStore.js);
// readClusters() gives the lists in the application's indices. They must be those of the GPU kept
// in the application's order (lightOrder 'given'), entry for entry, parts masks included.
describe('lightOrder', () => {
  test.each([3, 7, 11])('spatial and given give the same lists in your indices (scene %i)', async (seed) => {
    const s = randomScene(seed);
    const { gl } = makeContext(s.width, s.height);
    const cam = camera({ eye: s.eye, target: s.target, fovY: s.fovY, near: s.near, far: s.far, aspect: s.width / s.height });
    const lists = {};
    for (const lightOrder of ['spatial', 'given']) {
      const cl = createClusteredLighting(gl, { maxLights: 512, tileSize: s.tileSize, slices: s.slices, maxLightsPerCluster: 126, lightOrder, checkErrors: true });
      cl.setLights(s.lights);
      cl.resize(s.width, s.height);
      cl.update({ view: cam.view, projection: cam.projection });
      const slots = Array.from(cl.lightSlots);
      if (lightOrder === 'given') expect(slots).toEqual(s.lights.map((_, i) => i));
      else expect(slots).not.toEqual(s.lights.map((_, i) => i)); // the scene's lights are not in spatial order
      const got = await cl.readClusters();
      lists[lightOrder] = { lists: got.lists, parts: got.parts, counts: Array.from(got.counts) };
      expect(got.lists.every((l) => l.every((v, k) => k === 0 || l[k - 1] < v))).toBe(true); // ascending in your indices
      cl.dispose();
      expect(gl.getError()).toBe(gl.NO_ERROR);
    }
    expect(lists.spatial.counts).toEqual(lists.given.counts);
    expect(lists.spatial.lists).toEqual(lists.given.lists);
    expect(lists.spatial.parts).toEqual(lists.given.parts);
  });

  test('readClusters() maps the lists of the frame it was called after, even if the order changes before it resolves', async () => {
    const s = randomScene(5), other = randomScene(6);
    const { gl } = makeContext(s.width, s.height);
    const cam = camera({ eye: s.eye, target: s.target, fovY: s.fovY, near: s.near, far: s.far, aspect: s.width / s.height });
    const cl = createClusteredLighting(gl, { maxLights: 512, tileSize: s.tileSize, slices: s.slices, maxLightsPerCluster: 126, checkErrors: true });
    cl.setLights(s.lights);
    cl.resize(s.width, s.height);
    cl.update({ view: cam.view, projection: cam.projection });
    const packed = cl.packedLights, slots = Array.from(cl.lightSlots);
    const reading = cl.readClusters(); // not awaited: the application goes on
    cl.setLights(other.lights.slice(0, s.lights.length)); // new lights, so a new order on the GPU
    cl.update({ view: cam.view, projection: cam.projection });
    expect(Array.from(cl.lightSlots)).not.toEqual(slots);
    const got = await reading;
    const g = makeGrid({ width: s.width, height: s.height, tileSize: s.tileSize, slices: s.slices, near: got.grid.near, far: got.grid.far, projection: cam.projection });
    const cmp = compareLists(referenceCull(g, viewLights(cam.view, packed, s.lights.length)), { ...got, capacity: cl.capacity });
    expect(cmp.examples).toEqual([]);
    expect(cmp.falseNegatives).toBe(0);
    cl.dispose();
    expect(gl.getError()).toBe(gl.NO_ERROR);
  });
});
