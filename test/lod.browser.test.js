// Light level of detail (off by default): lights narrower than lodPixels on screen are skipped.
// The declared error: only pixels inside the footprint of a skipped light may change.
import { expect, test } from 'vitest';
import { createClusteredLighting } from '../src/index.js';
import { axisSlopeBounds, lightBounds, makeGrid, pixelOfSlopeX, pixelOfSlopeY, viewLights } from '../src/reference/index.js';
import { plazaLights, plazaMesh } from '../scenes/plaza.js';
import { createSceneRenderer } from '../scenes/renderer.js';
import { camera, makeContext, renderPixels } from './helpers/gpu.js';

const W = 96, H = 64;

test.each([1, 2, 4])('lodPixels %i: changed pixels lie only under skipped lights', async (lod) => {
  const { gl } = makeContext(W, H);
  const cam = camera({ eye: [0, 12, 40], target: [0, 0, 0], aspect: W / H });
  const lights = plazaLights(4096).map((l, i) => ({ ...l, range: 0.3 + (i % 7) * 0.2, intensity: 0.6 }));
  const cl = createClusteredLighting(gl, { maxLights: 4096, tileSize: 16, slices: 16, lodPixels: lod, checkErrors: true });
  cl.setLights(lights);
  cl.resize(W, H);
  cl.update({ view: cam.view, projection: cam.projection });
  const r = createSceneRenderer(gl, cl, plazaMesh());
  const withLod = renderPixels(gl, r, { viewProj: cam.viewProj, eye: cam.eye, mode: 0 });
  const brute = renderPixels(gl, r, { viewProj: cam.viewProj, eye: cam.eye, mode: 1 });
  const pairsLod = (await cl.readClusters()).stats.lightClusterPairs;
  cl.setLodPixels(0);
  cl.update({ view: cam.view, projection: cam.projection });
  const pairsAll = (await cl.readClusters()).stats.lightClusterPairs;
  // Footprints (pixel rectangles, 1 px of slack) of the lights the LOD skips, by the reference rules.
  const g0 = makeGrid({ width: W, height: H, tileSize: 16, slices: 16, near: 0.1, far: 200, projection: cam.projection });
  const gl0 = { ...g0, lodPixels: lod };
  const covered = new Uint8Array(W * H);
  let skipped = 0;
  for (const l of viewLights(cam.view, cl.packedLights, lights.length)) {
    if (!lightBounds(g0, l).visible || lightBounds(gl0, l).visible) continue;
    skipped++;
    const bx = axisSlopeBounds(l.cx, -l.cz, l.r * 1.01, 0.1), by = axisSlopeBounds(l.cy, -l.cz, l.r * 1.01, 0.1);
    const x0 = Math.floor(pixelOfSlopeX(g0, bx[0])) - 1, x1 = Math.ceil(pixelOfSlopeX(g0, bx[1])) + 1;
    const y0 = Math.floor(pixelOfSlopeY(g0, by[0])) - 1, y1 = Math.ceil(pixelOfSlopeY(g0, by[1])) + 1;
    for (let y = Math.max(0, y0); y <= Math.min(H - 1, y1); y++) for (let x = Math.max(0, x0); x <= Math.min(W - 1, x1); x++) covered[y * W + x] = 1;
  }
  let changed = 0, outside = 0, maxDiff = 0;
  for (let p = 0; p < W * H; p++) {
    const d = Math.max(...[0, 1, 2].map((c) => Math.abs(withLod[4 * p + c] - brute[4 * p + c])));
    if (d > 1) { changed++; maxDiff = Math.max(maxDiff, d); if (!covered[p]) outside++; }
  }
  console.log(`lodPixels ${lod}: ${skipped} of ${lights.length} lights skipped, light-cluster pairs ${pairsAll} -> ${pairsLod}, ` +
    `${changed} pixels changed (${(100 * changed / (W * H)).toFixed(2)} %, max ${maxDiff}/255), ${outside} outside skipped footprints`);
  expect(skipped).toBeGreaterThan(0);
  expect(pairsLod).toBeLessThan(pairsAll);
  expect(outside).toBe(0);
  expect(gl.getError()).toBe(gl.NO_ERROR);
  r.dispose(); cl.dispose();
});
