import { describe, expect, test } from 'vitest';
import { createClusteredLighting } from '../src/index.js';
import { plazaLights, plazaMesh } from '../scenes/plaza.js';
import { createSceneRenderer } from '../scenes/renderer.js';
import { camera, compareImages, makeContext, renderPixels } from './helpers/gpu.js';

const W = 96, H = 64;

describe.each(['float', 'rgba8'])('clustered image equals brute force (%s masks)', (maskFormat) => {
  test.each([256, 4096, 65536])('%i lights', async (n) => {
    const { gl } = makeContext(W, H);
    const cl = createClusteredLighting(gl, { maxLights: n, tileSize: 16, slices: 16, maskFormat });
    // Plaza light positions, smaller ranges at high counts so that lists stay meaningful.
    cl.setLights(plazaLights(n, { range: n > 4096 ? 1.5 : 4 }));
    cl.resize(W, H);
    const cam = camera({ eye: [0, 12, 40], target: [0, 0, 0], aspect: W / H });
    const t0 = performance.now();
    cl.update({ view: cam.view, projection: cam.projection });
    expect(gl.getError()).toBe(gl.NO_ERROR);
    const r = createSceneRenderer(gl, cl, plazaMesh());
    const clustered = renderPixels(gl, r, { viewProj: cam.viewProj, eye: cam.eye, mode: 0 });
    const t1 = performance.now();
    const brute = renderPixels(gl, r, { viewProj: cam.viewProj, eye: cam.eye, mode: 1 });
    const t2 = performance.now();
    expect(gl.getError()).toBe(gl.NO_ERROR);
    const cmp = compareImages(clustered, brute);
    const stats = (await cl.readClusters()).stats;
    console.log(maskFormat, n, JSON.stringify(cmp), JSON.stringify(stats), `clustered ${(t1 - t0).toFixed(0)} ms brute ${(t2 - t1).toFixed(0)} ms`);
    expect(cmp.litFraction).toBeGreaterThan(0.2);
    expect(cmp.maxDiff).toBeLessThanOrEqual(1);
    expect(cmp.identicalFraction).toBeGreaterThanOrEqual(0.9999);
    r.dispose();
    cl.dispose();
    expect(gl.getError()).toBe(gl.NO_ERROR);
  });
});
