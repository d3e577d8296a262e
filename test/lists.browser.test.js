// GPU cluster lists, read back, against the CPU reference culler's exact lists.
import { afterAll, describe, expect, test } from 'vitest';
import { createClusteredLighting } from '../src/index.js';
import { compareLists, makeGrid, referenceCull, viewLights } from '../src/reference/index.js';
import { camera, makeContext } from './helpers/gpu.js';
import { randomScene } from './helpers/scenes.js';

const SEEDS = Array.from({ length: 24 }, (_, i) => i + 1);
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
    const ref = referenceCull(g, viewLights(cam.view, cl.packedLights, s.lights.length));
    const cmp = compareLists(ref, { ...got, capacity: cl.capacity });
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

afterAll(() => {
  const pairs = summary.reduce((a, s) => a + s.refPairs, 0), extra = summary.reduce((a, s) => a + s.extra, 0);
  const exact = summary.filter((s) => s.extra === 0).length;
  console.log(`lists: ${summary.length} scene runs, ${pairs} reference light-cluster pairs, ${extra} extra on the GPU ` +
    `(false-positive ratio ${((pairs + extra) / pairs).toFixed(5)}), ${exact} runs identical, 0 false negatives`);
  const cases = new Set(summary.flatMap((s) => s.cases.split(',')));
  console.log('cases covered:', [...cases].sort().join(', '));
});
