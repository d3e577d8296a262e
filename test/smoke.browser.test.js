import { expect, test } from 'vitest';
import { mat4 } from 'gl-matrix';
import { createClusteredLighting } from '../src/index.js';
import { makeGrid, viewLights, referenceCull, compareLists } from '../src/reference/index.js';

test('smoke', async () => {
  const canvas = document.createElement('canvas');
  canvas.width = 64; canvas.height = 48;
  const gl = canvas.getContext('webgl2', { antialias: false });
  const cl = createClusteredLighting(gl, { maxLights: 256, tileSize: 16, slices: 8, maxLightsPerCluster: 126 });
  console.log(JSON.stringify(cl.info));
  const lights = [];
  for (let i = 0; i < 100; i++) lights.push({ position: [Math.sin(i) * 10, Math.cos(i * 1.3) * 3, -5 - (i % 20)], range: 1 + (i % 5), color: [1, 0.5, 0.2] });
  cl.setLights(lights);
  cl.resize(64, 48);
  const view = mat4.create();
  const proj = mat4.perspective(mat4.create(), Math.PI / 3, 64 / 48, 0.1, 100);
  cl.update({ view, projection: proj });
  expect(gl.getError()).toBe(gl.NO_ERROR);
  const r = await cl.readClusters();
  const g = makeGrid({ width: 64, height: 48, tileSize: 16, slices: 8, near: 0.1, far: 100, projection: proj });
  const ref = referenceCull(g, viewLights(view, cl.packedLights, 100));
  const cmp = compareLists(ref, { ...r, capacity: cl.capacity });
  console.log(JSON.stringify(r.stats), JSON.stringify(cmp));
  expect(cmp.falseNegatives).toBe(0);
  expect(gl.getError()).toBe(gl.NO_ERROR);
});
