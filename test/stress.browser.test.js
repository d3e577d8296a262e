// Numerical stress: extreme depth ranges, reversed and infinite projections, the camera inside
// and around lights, tiny and huge lights, extreme viewports and fields of view, fragments on
// tile and slice boundaries. Every case: no NaN/Inf, clustered == brute force, zero false
// negatives against the reference, every fragment's cluster inside the grid, bounds finite.
import { describe, expect, test } from 'vitest';
import { mat4 } from 'gl-matrix';
import { createClusteredLighting } from '../src/index.js';
import { compareLists, referenceCull, sliceDepthRange, viewLights } from '../src/reference/index.js';
import { plazaLights, plazaMesh } from '../scenes/plaza.js';
import { addGround, addWall, emptyMesh } from '../scenes/geometry.js';
import { makeContext } from './helpers/gpu.js';
import { compareFloat, createHarness } from './helpers/harness.js';

const deg = Math.PI / 180;
const ring = (n, c, rad, y, range, extra = {}) => Array.from({ length: n }, (_, i) => ({
  position: [c[0] + rad * Math.cos(i * 2.4), y + 0.1 * (i % 5), c[2] + rad * Math.sin(i * 2.4)],
  range, color: [0.3 + 0.7 * ((i * 7) % 3) / 2, 0.5, 1 - 0.5 * (i % 2)], intensity: 2, ...extra,
}));

/** Reversed-Z infinite projection for clip control ZERO_TO_ONE: depth = near / d. */
function reversedInfinite(fovY, aspect, near) {
  const f = 1 / Math.tan(fovY / 2), m = new Float32Array(16);
  m[0] = f / aspect; m[5] = f; m[11] = -1; m[14] = near;
  return m;
}

// A wall facing the camera at view depth `d` (camera at the origin looking down -z).
const wallAt = (d, size = 40) => addWall(emptyMesh(), [0, 0, -d], size, size, [0, 0, 1]);

/** @type {{name: string, w: number, h: number, fovY?: number, near?: number, far?: number, infinite?: boolean, reversed?: boolean,
 *          eye?: number[], target?: number[], lights: any[], mesh?: any, opt?: any, fbo?: number[], lit?: boolean}[]} */
const CASES = [
  { name: 'near 1e-4, far 1e7 (ratio 1e11)', w: 64, h: 48, near: 1e-4, far: 1e7, lights: plazaLights(400) },
  { name: 'near 1e-6, far 1e5 (ratio 1e11), camera 2 mm above the ground', w: 64, h: 48, near: 1e-6, far: 1e5, eye: [0.3, 0.002, 12], target: [0, 0, 0], lights: plazaLights(400) },
  { name: 'infinite far projection, slicing far 150', w: 64, h: 48, infinite: true, far: 150, lights: plazaLights(400) },
  { name: 'reversed depth (EXT_clip_control), infinite far', w: 64, h: 48, reversed: true, far: 150, lights: plazaLights(400) },
  { name: 'camera inside a light volume', w: 64, h: 48, eye: [0, 1.5, 5], target: [0, 0, 0], lights: [...plazaLights(100), { position: [0.3, 1.4, 5.2], range: 6, intensity: 3 }] },
  // (the eye is kept off the ground mesh's vertices: a vertex at clip w = 0 breaks interpolation in SwiftShader)
  { name: 'light centred exactly on the near plane', w: 64, h: 48, near: 0.5, eye: [0.13, 1, 10.07], target: [0.13, 1, 0],
    lights: [{ position: [0.13, 1, 9.57], range: 4, intensity: 4 }, { position: [0.53, 0.6, 9.57], range: 1, intensity: 4 }] },
  { name: 'light just behind the camera reaching in front', w: 64, h: 48, eye: [0, 1, 10], target: [0, 0.5, 0],
    lights: [{ position: [0, 1.2, 10.6], range: 5, intensity: 4 }, { position: [0.5, 0.8, 10.05], range: 2.5, color: [1, 0.2, 0.2] }] },
  { name: 'radius 1e-4 (sub-pixel) and 1e5 (covers everything)', w: 64, h: 48, lit: true,
    lights: [...ring(30, [0, 0, 0], 8, 0.001, 1e-4), { position: [0, 30, 0], range: 1e5, intensity: 200 }] },
  { name: 'zero intensity', w: 48, h: 32, lit: false, lights: ring(40, [0, 0, 0], 10, 0.5, 4, { intensity: 0 }) },
  { name: 'spot cones of 0.5 and 179 degrees, one pointing straight at the camera', w: 64, h: 48, eye: [0, 3, 14], target: [0, 0, 0],
    lights: [
      { type: 'spot', position: [0, 4, 0], direction: [0, -1, 0], outerConeAngle: 0.25 * deg, innerConeAngle: 0.1 * deg, range: 8, intensity: 20 },
      { type: 'spot', position: [4, 1, 0], direction: [0, -1, 0.01], outerConeAngle: 89.5 * deg, innerConeAngle: 60 * deg, range: 6, intensity: 5 },
      { type: 'spot', position: [0, 2.5, 8], direction: [0, 0.5, 6].map((v, i, a) => v / Math.hypot(...a)), outerConeAngle: 20 * deg, range: 9, intensity: 5 },
      { type: 'spot', position: [-3, 0.4, 6], direction: [3, 2.6, 8], outerConeAngle: 0.25 * deg, range: 12, intensity: 50 },
    ] },
  { name: 'viewport 1x1', w: 1, h: 1, eye: [0, 2, 6], target: [0, 0, 0], lights: ring(20, [0, 0, 0], 2, 0.5, 4) },
  { name: 'very wide aspect 16:1', w: 256, h: 16, fovY: 20 * deg, lights: plazaLights(400) },
  { name: 'largest viewport the device allows for this grid (8192 wide strip)', w: 8192, h: 8192, fbo: [8192, 24], opt: { tileSize: 32, slices: 4, maxLights: 96 },
    eye: [0, 0.3, 30], target: [0, 0.3, 0], fovY: 90 * deg, lights: ring(96, [0, 0, 0], 25, 0.1, 5) },
  { name: 'vertical field of view 1 degree', w: 64, h: 48, fovY: 1 * deg, eye: [0, 12, 40], target: [3, 0, -5], lights: plazaLights(1000) },
  { name: 'vertical field of view 170 degrees', w: 64, h: 48, fovY: 170 * deg, eye: [0, 3, 0], target: [0, 2.9, -10], lights: plazaLights(1000) },
];

// A fragment exactly on a slice boundary: a wall at the exact depth where slice 5 begins.
CASES.push({
  name: 'fragments exactly on a slice boundary and lights touching tile edges', w: 64, h: 64, eye: [0, 0, 0], target: [0, 0, -1],
  opt: { tileSize: 16, slices: 12 }, mesh: null, lights: [], lit: true,
});

describe('numerical stress', () => {
  test.each(CASES.map((c) => [c.name, c]))('%s', async (_, c) => {
    const fw = c.fbo ? c.fbo[0] : c.w, fh = c.fbo ? c.fbo[1] : c.h;
    const { gl } = makeContext(Math.min(fw, 64), Math.min(fh, 64));
    const opt = { maxLights: 1024, tileSize: 16, slices: 16, ...c.opt };
    const cl = createClusteredLighting(gl, { ...opt, checkErrors: true });
    const aspect = c.w / c.h, fovY = c.fovY ?? 60 * deg, near = c.near ?? 0.1, far = c.far ?? 200;
    const eye = c.eye ?? [0, 12, 40], target = c.target ?? [0, 0, 0];
    const view = mat4.lookAt(mat4.create(), eye, target, [0, 1, 0]);
    let projection = mat4.perspective(mat4.create(), fovY, aspect, near, c.infinite ? Infinity : far);
    if (c.reversed) projection = reversedInfinite(fovY, aspect, near);
    let lights = c.lights, mesh = c.mesh === undefined ? plazaMesh() : c.mesh;
    const camera = { view, projection, ...(c.infinite || c.reversed || c.near ? { near, far } : {}) };
    if (c.mesh === null) {
      // Wall at the first depth of slice 5 (computed from the grid the module will use), lights
      // whose spheres end exactly on tile edges (projected radius = whole tiles).
      cl.resize(c.w, c.h);
      cl.update({ view, projection });
      const d = sliceDepthRange((await cl.readClusters()).grid, 5)[0];
      mesh = addGround(wallAt(d), 1, -100, 1);
      const px = 2 * Math.tan(fovY / 2) * d / c.h; // metres per pixel on the wall
      lights = [0, 1, 2, 3].map((k) => ({ position: [(-16 + 16 * k) * px, (8 - 4 * k) * px, -d + 0.2 * d], range: 16 * px * (k + 1), intensity: 0.05 * d * d }));
    }
    cl.setLights(lights);
    cl.resize(c.w, c.h);
    cl.update(camera);
    const h = createHarness(gl, cl, mesh, fw, fh);
    const viewProj = mat4.multiply(mat4.create(), projection, view);
    const frame = { viewProj, eye, reversed: c.reversed, viewport: [c.w, c.h] };
    const a = h.color({ ...frame, mode: 0 }), b = h.color({ ...frame, mode: 1 });
    const cmp = compareFloat(a, b);
    expect(cmp.finite).toBe(true);
    expect(cmp.maxDiff).toBeLessThanOrEqual(1 / 255);
    expect(cmp.identicalFraction).toBeGreaterThanOrEqual(0.9999);
    if (c.lit === true || (c.lit === undefined && c.w * c.h > 1)) expect(cmp.litFraction).toBeGreaterThan(0);
    if (c.lit === false) expect(cmp.litFraction).toBe(0);
    // every fragment's cluster inside the grid
    const got = await cl.readClusters();
    const g = got.grid;
    const ids = h.ids(frame);
    let fragments = 0;
    for (let p = 0; p < fw * fh; p++) {
      if (!ids[4 * p + 3]) continue;
      fragments++;
      const [tx, ty, s, id] = ids.subarray(4 * p, 4 * p + 4);
      if (!(tx < g.tilesX && ty < g.tilesY && s < g.slices && id - 1 < g.clusterCount)) throw new Error(`pixel ${p}: cluster (${tx}, ${ty}, ${s}) outside ${g.tilesX}x${g.tilesY}x${g.slices}`);
    }
    expect(fragments).toBeGreaterThan(0);
    // lists against the reference, bounds finite
    const ref = referenceCull(g, viewLights(view, cl.packedLights, lights.length));
    const lists = compareLists(ref, { ...got, capacity: cl.capacity });
    expect(lists.examples).toEqual([]);
    expect(lists.falseNegatives).toBe(0);
    for (const b of await cl.readBounds()) if (b.visible) for (const v of [...b.sphere, ...b.rect, ...b.slices]) expect(Number.isFinite(v)).toBe(true);
    console.log(`${c.name}: grid ${g.tilesX}x${g.tilesY}x${g.slices}, ${fragments} fragments, lit ${(cmp.litFraction * 100).toFixed(1)} %, ` +
      `max |clustered - brute| ${cmp.maxDiff.toExponential(2)}, list false-positive ratio ${lists.falsePositiveRatio.toFixed(4)}`);
    expect(gl.getError()).toBe(gl.NO_ERROR);
    cl.dispose();
  });
});
