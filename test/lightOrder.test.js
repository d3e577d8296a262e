// The light store's spatial order (src/lightOrder.js, src/lightStore.js): slots along a Z-order
// curve, the application's indices unchanged. The GPU side of it (lists mapped back to indices,
// the image equal to brute force) is what every list and image test checks with the defaults;
// here the CPU side: the permutation, when it is made again, and what is uploaded.
import { describe, expect, it } from 'vitest';
import { LIGHT_FLOATS, LIGHTS_PER_ROW } from '../passes/layout.js';
import { zOrder } from '../src/lightOrder.js';
import { createLightSide } from '../src/lightSide.js';
import { createLightSource } from '../src/lightSource.js';
import { createLightStore } from '../src/lightStore.js';
import { plazaLights } from '../scenes/plaza.js';

/** Enough of a WebGL2 context for upload(): counts the texSubImage2D calls. */
function uploadCounter() {
  const gl = { calls: 0, TEXTURE_2D: 0, RGBA: 0, FLOAT: 0, bindTexture() {}, texSubImage2D() { gl.calls++; } };
  return gl;
}
const store = (/** @type {number} */ n, /** @type {'spatial' | 'given'} */ order = 'spatial', gl = uploadCounter()) =>
  createLightStore(/** @type {any} */ (gl), /** @type {any} */ (null), n, order);
/** Is `o` a permutation of 0..n-1? @param {ArrayLike<number>} o @param {number} n */
const isPermutation = (o, n) => o.length === n && new Set(Array.from(o)).size === n && Array.from(o).every((i) => i >= 0 && i < n);

describe('zOrder', () => {
  it('is a permutation that puts neighbours in space near in order, ties in index order', () => {
    const lights = plazaLights(4096);
    const o = zOrder(lights.length, (i) => lights[i].position);
    expect(isPermutation(o, 4096)).toBe(true);
    const step = (/** @type {ArrayLike<number>} */ ord) => {
      let s = 0;
      for (let k = 1; k < ord.length; k++) { const a = lights[ord[k - 1]].position, b = lights[ord[k]].position; s += Math.hypot(a[0] - b[0], a[2] - b[2]); }
      return s / (ord.length - 1);
    };
    expect(step(Array.from({ length: 4096 }, (_, i) => i))).toBeGreaterThan(40); // the plaza's own order jumps across it
    expect(step(o)).toBeLessThan(4); // along the curve: ~1.6 m spacing
    // one cell: index order; no position (never set): the box's lowest cell
    expect(Array.from(zOrder(4, () => [1, 1, 1]))).toEqual([0, 1, 2, 3]);
    expect(Array.from(zOrder(4, (i) => [[10, 0, 0], [0, 0, 0], null, [10, 0, 0]][i]))).toEqual([1, 2, 0, 3]);
    expect(Array.from(zOrder(0, () => null))).toEqual([]);
  });
});

describe('light store order', () => {
  const lights = plazaLights(2048);
  it("setLights from 0 sorts; the packed lights in index order are those of lightOrder 'given'", () => {
    const a = store(4096), b = store(4096, 'given');
    a.replace(lights); b.replace(lights);
    expect(b.order).toBeNull();
    expect(isPermutation(/** @type {Int32Array} */ (a.order), 2048)).toBe(true);
    expect(a.count).toBe(2048);
    expect(a.packedInIndexOrder()).toEqual(b.packedInIndexOrder());
    expect(a.data).not.toEqual(b.data); // the GPU copy is in slot order
    // slot s holds light order[s]
    const o = /** @type {Int32Array} */ (a.order);
    for (const s of [0, 1, 777, 2047]) expect(a.data.subarray(s * LIGHT_FLOATS, (s + 1) * LIGHT_FLOATS)).toEqual(b.data.subarray(o[s] * LIGHT_FLOATS, (o[s] + 1) * LIGHT_FLOATS));
    expect(a.get(777)).toEqual(b.get(777)); // indices are the application's
  });

  it('a changed light keeps its slot: one span uploaded, the order unchanged', () => {
    const gl = uploadCounter(), a = store(4096, 'spatial', gl);
    a.replace(lights);
    a.upload();
    const order = a.order;
    gl.calls = 0;
    a.set(5, [{ position: [1, 1, 1], range: 2 }]);
    a.upload();
    expect(gl.calls).toBe(1);
    expect(a.order).toBe(order);
    const slot = /** @type {Int32Array} */ (order).indexOf(5);
    expect(a.data[slot * LIGHT_FLOATS]).toBe(1); // x of light 5, in its slot
    expect(a.packedInIndexOrder()[5 * LIGHT_FLOATS]).toBe(1);
  });

  it('a shrinking count sorts again: slots 0..n-1 hold exactly lights 0..n-1', () => {
    const a = store(4096);
    a.replace(lights);
    a.setCount(1000);
    const o = /** @type {Int32Array} */ (a.order);
    expect(isPermutation(o, 1000)).toBe(true);
    // lights past the count sit in the slot of their index, with their values
    const b = store(4096, 'given');
    b.replace(lights);
    expect(a.data.subarray(1500 * LIGHT_FLOATS, 1501 * LIGHT_FLOATS)).toEqual(b.data.subarray(1500 * LIGHT_FLOATS, 1501 * LIGHT_FLOATS));
    expect(a.packedInIndexOrder()).toEqual(b.packedInIndexOrder());
    a.setCount(0);
    expect(a.order).toBeNull();
    expect(a.data).toEqual(b.data); // back to slot = index
  });

  it('a count that grows by a quarter or less keeps the order; more sorts again', () => {
    const a = store(4096);
    a.replace(lights.slice(0, 1500));
    a.set(1500, lights.slice(1500));
    const o = a.order;
    a.setCount(2000); // 500 added: a quarter of 2000
    expect(a.order).toBe(o);
    a.setCount(1500);
    expect(a.order).toBe(o);
    a.setCount(2048); // 548 added: more than a quarter of 2048
    expect(a.order).not.toBe(o);
    expect(isPermutation(/** @type {Int32Array} */ (a.order), 2048)).toBe(true);
  });

  it('a rejected setLights changes nothing', () => {
    const a = store(4096);
    a.replace(lights);
    const o = a.order, data = a.data.slice();
    expect(() => a.replace([...lights.slice(0, 10), /** @type {any} */ ({ position: [0, 0], range: 1 })])).toThrow(/position/);
    expect(a.order).toBe(o);
    expect(a.count).toBe(2048);
    expect(a.data).toEqual(data);
  });

  it('lightOrder given: slot = index always', () => {
    const b = store(LIGHTS_PER_ROW * 2, 'given');
    b.replace(lights.slice(0, 600));
    b.setCount(10);
    expect(b.order).toBeNull();
  });

  it('the object: setLights sorts, lightSlots names the light in each GPU place, packedLights is in index order', () => {
    const st = store(4096), side = createLightSide(st, createLightSource(/** @type {any} */ (null), st, 4096),
      { maxLights: 4096, culling: () => 'gpu', alive: () => {}, lost: () => false });
    side.setLights(lights);
    const slots = side.lightSlots, packed = side.packedLights;
    expect(isPermutation(slots, 2048)).toBe(true);
    expect(Array.from(slots.subarray(0, 8))).not.toEqual([0, 1, 2, 3, 4, 5, 6, 7]);
    for (let s = 0; s < 2048; s += 97) expect(st.data.subarray(s * LIGHT_FLOATS, (s + 1) * LIGHT_FLOATS)).toEqual(packed.subarray(slots[s] * LIGHT_FLOATS, (slots[s] + 1) * LIGHT_FLOATS));
    side.setLightCount(100);
    expect(side.lightSlots).toHaveLength(100);
    expect(isPermutation(side.lightSlots, 100)).toBe(true);
  });
});
